# Domain I of the paper (scenarios/walled.yaml) started from two hypotheses: the robot knows it
# was left near one of two places, (3, 9) or (9, 3), with equal odds, and not which. The start
# belief is a mixture of two Gaussians, and each run's true start is drawn from it (from the run's
# own seed), so the runs start on either side and the planner must localize against a wall from
# a belief that is not one Gaussian. Everything else is walled's: its modes, walls, costs and
# planner settings (docs/scenario-format.md describes every field; docs/scenarios.md the problem).
version: 1
name: walled-two-starts
description: >-
  Domain I of Jain & Niekum (2018) from a two-component start belief, (3, 9) or (9, 3) with
  equal odds, the true start drawn from it per run
dimensions: {states: 2, inputs: 2, outputs: 2}

domain:
  lower: [-2, -2]
  upper: [15, 15]

modes:
  - name: free
    W: 15
  - name: wall_left
    W: [0.01, 15]
    region: {box: {lower: [-.inf, -.inf], upper: [-1.9, .inf]}}
  - name: wall_bottom
    W: [15, 0.01]
    region: {box: {lower: [-1.9, -.inf], upper: [.inf, -1.9]}}
  - name: goal
    W: 15
    region: {box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}

# The true plant is the planning model; its walls and the estimator's limits are the domain (the
# defaults, written out here to show the fields).
plant:
  kind: hybrid
  walls: {lower: [-2, -2], upper: [15, 15]}
estimator:
  limits: {lower: [-2, -2], upper: [15, 15]}
  region_mass: {method: exact}

start:
  belief:
    components:
      - {weight: 0.5, mean: [3, 9], covariance: 2}
      - {weight: 0.5, mean: [9, 3], covariance: 2}
    mode_probabilities: derived     # the mixture's masses in the regions (the default)
  true_state: drawn                 # per run, from the start belief inside the plant's walls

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
