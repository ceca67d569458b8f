# Domain I as in walled.yaml, with the paper's wall dynamics in the planner's and estimator's
# model: in contact with a wall the robot moves only along it (the B matrices of section 5.1).
# The true plant still moves freely and is stopped by the walls, so this model is wrong when
# pulling away from a wall (docs/scenarios.md has the measurements).
version: 1
name: walled-constrained
description: >-
  Domain I of Jain & Niekum (2018): 2-D navigation with walls at x = -2 and y = -2 and
  observation noise of variance 15; the planner uses the paper's wall dynamics
dimensions: {states: 2, inputs: 2, outputs: 2}

domain:
  lower: [-2, -2]
  upper: [15, 15]

modes:
  - name: free
    W: 15
  - name: wall_left
    B: [0, 1]           # diag(0, 1): no motion across the left wall
    W: [0.01, 15]
    region: {box: {lower: [-.inf, -.inf], upper: [-1.9, .inf]}}
  - name: wall_bottom
    B: [1, 0]           # diag(1, 0): no motion across the bottom wall
    W: [15, 0.01]
    region: {box: {lower: [-1.9, -.inf], upper: [.inf, -1.9]}}
  - name: goal
    W: 15
    region: {box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}

# The true plant differs from the planning model: it moves freely in contact too.
plant:
  kind: hybrid
  modes:
    wall_left: {B: 1}
    wall_bottom: {B: 1}

start:
  belief: {mean: [5, 5], covariance: 11.5}
  true_state: [3.5, 2.0]

goal:
  point: [0, 0]
  mode: goal
  radius: 0.2
  max_covariance: 1
  tolerance: 0.2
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
