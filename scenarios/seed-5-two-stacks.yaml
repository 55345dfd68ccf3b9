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
# Benchmark queries (joint-space, radians; closed-form IK of tool-down poses, `puma-blocks ik X Y Z 3.141592653589793
# 0 0 --frame tool`, base frame = world - (0, 0, 0.371)). Each plans with rrtconnect in all of seeds 1..10.
#   across-wall:      tool 0.2 m above the taller stack's top, over (0.20, 0.60, 0.38), to 0.2 m above the
#                     destination (-0.25, 0.62, 0.20): round the near end of the wall, under the shelf;
#                     right-up-noflip at both ends (30..250 ms in seeds 1..10).
#   across-wall-left: the same two poses on the left-up-flip branch (20..220 ms).
#   over-blocks:      a short move above the stacks, (0.25, 0.60, 0.30) to (0.15, 0.60, 0.30), right-up-noflip.
queries:
  - name: across-wall
    from: [1.4885796944900416, 1.0258568953567977, -2.992576076461869,
           -1.0900549154787195e-17, -1.1748734724847218, -1.6530129590997518]
    to: [2.1804650203628055, 0.7233810002841337, -2.957338379593006,
         8.898261941965431e-17, -0.9076352742809211, -0.9611276332269874]
  - name: across-wall-left
    from: [-2.132080803283326, 2.1157357582329954, -0.05506074443175802,
           0.0, 1.0809176397885558, 1.0095118503064668]
    to: [-1.4138967248714347, 2.4182116533056597, -0.0902984413006211,
         0.0, 0.8136794415847549, 1.727695928718358]
  - name: over-blocks
    from: [1.4089524430359766, 0.8985877395220159, -2.9940300341135098,
           -2.280036500456253e-17, -1.0461503589982994, -1.7326402105538166]
    to: [1.5708796609964002, 0.9609519896199779, -3.101347914100985,
         1.211885827365374e-20, -1.001196729108786, -1.5707129925933931]
planning: {planner: rrtconnect, time_limit: 5.0, seed: 1}
