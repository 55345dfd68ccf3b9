# The seed report's configuration 1 ("all separate"), 3 blocks, with both obstacles.
# Numbers from docs/seed-report.md (the original experiment's environment files): table top at z = 0,
# Puma 560 shoulder (DH frame 0) at (0, 0, 0.371), wall at x = 0, shelf at z = 0.8, destination (-0.25, 0.62).
# Goal: the report's Figure 1 example, top red, middle green, base blue.
# The seed's example x positions are 0.25, 0.15, 0.05; at x = 0.05 (1 cm from the wall's face) no top-down
# grasp exists: with the wrist centre 0.175 m straight above the block, the forearm (9 cm wide) runs along the
# wall's face and hits it for every yaw and IK branch (measured: the first collision-free grasps appear at
# x = 0.08). So the blocks stand at x = 0.25, 0.165, 0.08, keeping the seed's even spacing.
name: seed-3-scattered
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
    - {name: red,   position: [0.25, 0.6, 0.03]}
    - {name: green, position: [0.165, 0.6, 0.03]}
    - {name: blue,  position: [0.08, 0.6, 0.03]}   # 4 cm from the wall's face (x = 0.01)
goal:
  tower: [blue, green, red]             # bottom to top
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
