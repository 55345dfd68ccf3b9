# The seed report's configuration 3 ("two stacks"), 5 blocks, both obstacles present.
# Numbers from docs/seed-report.md: column at (0.25, 0.6) bottom to top green, blue, white; column at
# (0.15, 0.6) bottom to top yellow, red. The goal is the seed's desired output for 5 blocks, bottom to top
# green, yellow, white, red, blue (the original's "BRWAG", read top to bottom).
name: seed-5-two-stacks
robot:
  urdf: puma560/puma560.urdf
  base: [0.0, 0.0, 0.371]
  start_deg: [0, 90, -90, 0, 0, 0]      # qr, arm upright
table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}
obstacles:
  - {name: wall,  box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}
  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}
blocks:
  radius: 0.03
  height: 0.06
  items:
    - {name: green,  position: [0.25, 0.6, 0.03]}
    - {name: blue,   position: [0.25, 0.6, 0.09]}
    - {name: white,  position: [0.25, 0.6, 0.15]}
    - {name: yellow, position: [0.15, 0.6, 0.03]}
    - {name: red,    position: [0.15, 0.6, 0.09]}
goal:
  tower: [green, yellow, white, red, blue]   # bottom to top
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
