# insertion.yaml with the paper's process noise N(0, I), with which the model itself cannot
# localize to the insertion's tolerance (docs/insertion.md, "Process noise"). Domain II of Jain &
# Niekum (CoRL 2018), section 5.2 and appendix B.2: a landing gear, held by a compliant robot hand,
# localized against the edges of a toy airplane's wing and then inserted into a hole in it.
# Bullet simulates the contact (plant kind `insertion`); the planners and the
# estimator use the paper's four-mode model in the wing's plane. Units: cm, one step per 0.5 s.
# docs/insertion.md says why each choice; every field is described in docs/scenario-format.md.
version: 1
name: insertion-paper-noise
description: >-
  Domain II of Jain & Niekum (2018): a landing gear localized against the edges of a wing, then
  inserted into its hole; Bullet simulates the contact; the paper's process noise N(0, I)
dimensions: {states: 2, inputs: 2, outputs: 4}

# The tip's (x, y): its axis cannot pass the edge faces x = 4.5 and y = -14 (the gear is 0.5 wide),
# so the estimator's hard limits and the planner's knot means stay in x <= 4.25, y >= -13.75.
domain:
  lower: [-10, -13.75]
  upper: [4.25, 6]
controls: {lower: [-2, -2], upper: [2, 2]}   # at most 2 cm per axis and step

# The paper's modes: x+ = x + B u + v, B removing the motion into a touched edge; process noise
# N(0, I), the paper's (insertion.yaml has N(0, 0.01 I)). The observation is
# z = (x, y, contact_x, contact_y): the position with the paper's noise 2, and the wrist sensor's
# contact indicators (1 when the edge face x = 4.5, resp. y = -14, pushes) read with variance
# 0.01; across a touched edge the coordinate is read with variance 0.0025.
modes:
  - name: free                       # no region: the default mode
    C: [[1, 0], [0, 1], [0, 0], [0, 0]]
    V: 1
    W: [2, 2, 0.01, 0.01]
  - name: edge_x
    B: [0, 1]
    C: [[1, 0], [0, 1], [0, 0], [0, 0]]
    d: [0, 0, 1, 0]
    V: 1
    W: [0.0025, 2, 0.01, 0.01]
    region: {box: {lower: [4, -13.5], upper: [4.5, .inf]}}
  - name: edge_y
    B: [1, 0]
    C: [[1, 0], [0, 1], [0, 0], [0, 0]]
    d: [0, 0, 0, 1]
    V: 1
    W: [2, 0.0025, 0.01, 0.01]
    region: {box: {lower: [-.inf, -14], upper: [4, -13]}}
  - name: corner
    B: 0
    C: [[1, 0], [0, 1], [0, 0], [0, 0]]
    d: [0, 0, 1, 1]
    V: 1
    W: [0.0025, 0.0025, 0.01, 0.01]
    region: {box: {lower: [4, -14], upper: [4.5, -13.5]}}

plant:
  kind: insertion                    # the Bullet scene, its defaults (docs/insertion.md)

# The estimator lets the gear move in every mode: the paper's edge modes are wrong when the
# command pulls away from the edge, and the indicators and the limits tell the edges.
estimator:
  modes: {edge_x: {B: 1}, edge_y: {B: 1}, corner: {B: 1}}

start:
  belief: {mean: [0, -4], covariance: 2}   # one observation's worth
  true_state: [1, -5]

goal:
  point: [4.25, -13.75]              # the corner: both edge faces touched
  mode: corner
  radius: 0.2
  max_covariance: 0.01               # sigma 1 mm, half the hole's clearance
  tolerance: 0.2                     # the hole's clearance
  max_steps: 60                      # of the localization; the insertion adds its own

planner:
  Q: 0.5
  R: 0.1
  Q_T: 5000
  Lambda: 1e7
  horizon: 12
  segments: 4
  replan_threshold: 1

hierarchical:
  leg_horizon: 6
  leg_segments: 2
