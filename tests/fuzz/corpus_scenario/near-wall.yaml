# 5 blocks right beside the wall (centres at x = 0.08..0.09: 40 to 50 mm between a block and the wall's
# face at x = 0.01; closer than 40 mm no top-down grasp exists, since the forearm, 9 cm wide, runs along the
# wall's face when the wrist is straight above the block), with the seed's wall and shelf (docs/seed-report.md). Our
# own scene: it tests grasps and placements in tight clearance. The gripper's fingers reach 42 mm from the tool axis,
# so a block here can only be grasped with the fingers along y, and the stacks are 85 mm apart in y to leave them room.
name: near-wall
robot:
  urdf: puma560/puma560.urdf
  base: [0.0, 0.0, 0.371]
table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}
obstacles:
  - {name: wall,  box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}
  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}
blocks:
  radius: 0.03
  height: 0.06
  items:
    - {name: red,    position: [0.08,  0.54,  0.03]}   # 40 mm from the wall
    - {name: green,  position: [0.085, 0.625, 0.03]}   # 45 mm
    - {name: blue,   position: [0.085, 0.625, 0.09]}
    - {name: white,  position: [0.09,  0.71,  0.03]}   # 50 mm
    - {name: yellow, position: [0.09,  0.71,  0.09]}
goal:
  tower: [white, blue, red, green, yellow]   # bottom to top
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
