# 4 blocks (one stack of two, two alone) on the seed's table with no obstacles: a small scene for quick
# tests. Our own scene; table and robot placement as in docs/seed-report.md.
name: no-obstacles-4
robot:
  urdf: puma560/puma560.urdf
  base: [0.0, 0.0, 0.371]
table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}
blocks:
  radius: 0.03
  height: 0.06
  items:
    - {name: red,   position: [0.25, 0.60, 0.03]}
    - {name: green, position: [0.25, 0.60, 0.09]}
    - {name: blue,  position: [0.15, 0.66, 0.03]}
    - {name: white, position: [0.35, 0.55, 0.03]}
goal:
  tower: [red, white, blue, green]   # bottom to top: red is under green, so green must move first
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
