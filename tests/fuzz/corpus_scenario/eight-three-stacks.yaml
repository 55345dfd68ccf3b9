# 8 blocks in three stacks (3, 3, 2) on the seed's table, with the seed's wall and shelf
# (docs/seed-report.md). Our own scene, larger than the seed's.
# Every block is on the x > 0 side at least 4 cm from the wall's face and within about 0.72 m of the
# shoulder (the Puma's wrist reaches 0.86 m). The finished 8-block tower is 0.48 m tall, 0.31 m under the
# shelf: room for the gripper (its grasp point is 0.175 m below the flange).
name: eight-three-stacks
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
    # stack A at (0.30, 0.58), bottom to top
    - {name: red,    position: [0.30, 0.58, 0.03]}
    - {name: green,  position: [0.30, 0.58, 0.09]}
    - {name: blue,   position: [0.30, 0.58, 0.15]}
    # stack B at (0.18, 0.66)
    - {name: white,  position: [0.18, 0.66, 0.03]}
    - {name: yellow, position: [0.18, 0.66, 0.09]}
    - {name: red2,   position: [0.18, 0.66, 0.15]}
    # stack C at (0.10, 0.56)
    - {name: green2, position: [0.10, 0.56, 0.03]}
    - {name: blue2,  position: [0.10, 0.56, 0.09]}
goal:
  tower: [green, white, blue2, red, yellow, green2, blue, red2]   # bottom to top
  at: [-0.25, 0.62]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
