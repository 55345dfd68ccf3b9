# 5 blocks right beside the wall, with the seed's wall and shelf (docs/seed-report.md). Our own scene:
# it tests grasps and placements in tight clearance. The block centres stand at x = 0.075, 65 mm from the
# wall's face (x = 0.01), 35 mm between a block and the wall: about as close as a top-down grasp allows here.
# Measured with `puma-blocks solve` (seed 1), moving one stack nearer at a time: the grasp first exists at
# x = 0.072 for the stacks at y = 0.54 and 0.625 and at x = 0.070 for the one at y = 0.71 (none at 0.068);
# nearer, every IK branch meets the wall at every yaw (`puma-blocks plan` at x = 0.066: the wrist, link5,
# which reaches 55 mm across the tool axis, on the right-arm branch; forearm and wrist on the left-arm one).
# (The scene first had the blocks 5..20 mm from the wall, where no grasp exists.) The stacks are 85 mm apart
# in y so that the gripper's palm (reaching 55 mm along its long axis) and fingers (41 mm) have room.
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
    - {name: red,    position: [0.075, 0.54,  0.03]}
    - {name: green,  position: [0.075, 0.625, 0.03]}
    - {name: blue,   position: [0.075, 0.625, 0.09]}
    - {name: white,  position: [0.075, 0.71,  0.03]}
    - {name: yellow, position: [0.075, 0.71,  0.09]}
goal:
  tower: [white, blue, red, green, yellow]   # bottom to top
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
