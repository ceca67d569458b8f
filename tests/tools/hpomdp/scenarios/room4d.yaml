# room3d lifted to four dimensions: a room [-2, 10]^4 with contact sensors on the floor (the last
# coordinate at -2) and on one wall (the first at -2), the goal column around the origin. Four
# states and four inputs are the most a scenario file may have (scenario/scenario_limits.h); this
# file is the test that a file at the limit passes `check` and plans (check_plans_test).
version: 1
name: room4d
dimensions: {states: 4, inputs: 4, outputs: 4}
domain:
  lower: [-2, -2, -2, -2]
  upper: [10, 10, 10, 10]
modes:
  - name: free
    W: 10
  - name: wall
    W: [0.01, 10, 10, 10]
    region: {box: {lower: [-.inf, -.inf, -.inf, -.inf], upper: [-1.9, .inf, .inf, .inf]}}
  - name: floor
    W: [10, 10, 10, 0.01]
    region: {box: {lower: [-1.9, -.inf, -.inf, -.inf], upper: [.inf, .inf, .inf, -1.9]}}
  - name: goal
    W: 10
    region: {box: {lower: [-0.3, -.inf, -.inf, -0.3], upper: [0.3, .inf, .inf, 0.3]}}
plant: {kind: hybrid}
start:
  belief: {mean: [4, 4, 4, 4], covariance: 8}
  true_state: [3, 2.5, 2.5, 5]
goal:
  point: [0, 0, 0, 0]
  mode: goal
  radius: 0.3
  max_covariance: 1
  tolerance: 0.3
  max_steps: 200
planner:
  Q: 0.5
  R: 10
  Q_T: 1e4
  Lambda: 1e7
  horizon: 20
  segments: 5
  replan_threshold: 1
hierarchical:
  leg_horizon: 12
  leg_segments: 3
