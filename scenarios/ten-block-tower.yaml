# Ten blocks in two stacks of the seed's table, to one tower under the shelf (the top block's centre 0.57 m up, the
# shelf's underside 0.79 m): the ninth and tenth go on from the side, since no top-down placement fits under the
# shelf. Figure 4's two-stack scene for ten blocks.
name: ten-block-tower
robot: {urdf: puma560/puma560.urdf, base: [0.0, 0.0, 0.371], start_deg: [0, 90, -90, 0, 0, 0]}
table: {center: [0.0, 0.7, -0.01], size: [1.0, 0.4, 0.02]}
obstacles:
  - {name: wall, box: {center: [0.0, 0.7, 0.6], size: [0.02, 0.4, 1.2]}}
  - {name: shelf, box: {center: [0.0, 0.7, 0.8], size: [1.0, 0.4, 0.02]}}
blocks:
  radius: 0.03
  height: 0.06
  items:
    - {name: a1, position: [0.2500, 0.6000, 0.0300]}
    - {name: a2, position: [0.2500, 0.6000, 0.0900]}
    - {name: a3, position: [0.2500, 0.6000, 0.1500]}
    - {name: a4, position: [0.2500, 0.6000, 0.2100]}
    - {name: a5, position: [0.2500, 0.6000, 0.2700]}
    - {name: b1, position: [0.1500, 0.6000, 0.0300]}
    - {name: b2, position: [0.1500, 0.6000, 0.0900]}
    - {name: b3, position: [0.1500, 0.6000, 0.1500]}
    - {name: b4, position: [0.1500, 0.6000, 0.2100]}
    - {name: b5, position: [0.1500, 0.6000, 0.2700]}
goal: {tower: [a1, b1, a2, b2, a3, b3, a4, b4, a5, b5], at: [-0.25, 0.62]}
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
