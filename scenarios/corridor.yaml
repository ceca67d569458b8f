# A corridor 12 long and 3 wide with a diagonal floor marking across its top-left corner: beyond
# the line y - x = 2.5 a floor sensor reads y - x precisely. The bottom wall (y = 0) has a contact
# sensor as in walled.yaml; the other walls stop the robot but tell it nothing. Localizing fully
# needs both: the wall gives y, the marking then gives x. The marking is an off-axis region (a
# half-space), its mode observes another combination of the state (C is not I), and the motion
# has a little process noise.
version: 1
name: corridor
description: >-
  2-D corridor [0, 12] x [0, 3] with a diagonal floor marking (a half-space) and a contact
  sensor on the bottom wall; process noise 0.01
dimensions: {states: 2, inputs: 2, outputs: 2}

domain:
  lower: [0, 0]
  upper: [12, 3]

controls:
  lower: [-1.5, -1.5]
  upper: [1.5, 1.5]

modes:
  - name: free
    V: 0.01
    W: 15
  - name: wall_bottom   # y <= 0.1: the bumper reads y precisely
    V: 0.01
    W: [15, 0.01]
    region: {box: {lower: [-.inf, -.inf], upper: [.inf, 0.1]}}
  - name: marking       # y - x >= 2.5 (x - y <= -2.5): reads y - x precisely, and y
    C: [[-1, 1], [0, 1]]
    V: 0.01
    W: [0.01, 15]
    region:
      half_spaces:
        - {a: [1, -1], b: -2.5}
  - name: goal
    V: 0.01
    W: 15
    region: {box: {lower: [9.8, 1.3], upper: [10.2, 1.7]}}

plant: {kind: hybrid}

start:
  belief: {mean: [3, 1.5], covariance: [4, 1]}
  true_state: [2.0, 2.2]

goal:
  point: [10, 1.5]
  mode: goal
  radius: 0.2
  max_covariance: 1
  tolerance: 0.3
  max_steps: 200

planner:
  Q: 0.5
  R: 10
  Q_T: 1e4
  Lambda: 1e4           # walled's 1e7 made the direct planner park at the bottom wall: with
                        # process noise, leaving the wall's precise band costs covariance
  horizon: 20
  segments: 5
  replan_threshold: 1

hierarchical:
  leg_horizon: 12
  leg_segments: 3
