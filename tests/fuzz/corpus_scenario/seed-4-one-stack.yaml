# The seed report's configuration 2 ("one stack"), 4 blocks, with both obstacles.
# Numbers from docs/seed-report.md: one column at (0.25, 0.6), bottom to top green, blue, white, red.
# The seed did not state the desired output for this scene; the goal below (the column reversed) is our choice.
name: seed-4-one-stack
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
    - {name: green, position: [0.25, 0.6, 0.03]}
    - {name: blue,  position: [0.25, 0.6, 0.09]}
    - {name: white, position: [0.25, 0.6, 0.15]}
    - {name: red,   position: [0.25, 0.6, 0.21]}
goal:
  tower: [red, white, blue, green]      # bottom to top (not from the seed, see above)
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
