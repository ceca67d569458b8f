# A cart on a rail, the true plant of examples/own_plant (plant kind `rail`, rail_plant.h). The
# planners and the estimator believe the cart moves by the command, with process noise 0.01; the
# true cart moves by 0.95 of it, and not at all below 0.02. It is seen with noise of variance 4
# everywhere but at the bumper (x <= 0.3), where it reads its position precisely; the goal is to
# stop at x = 5 knowing it to 0.05. The hierarchical planner touches the bumper first (seed 1: 4
# of 4 runs succeed); the direct planner heads for the goal and does not localize (0 of 4).
name: rail
description: a cart on a rail, localized at a bumper before it stops at x = 5 (examples/own_plant)
dimensions: {states: 1, inputs: 1, outputs: 1}
domain: {lower: [0], upper: [10]}
controls: {lower: [-1.5], upper: [1.5]}
modes:
  - name: free                # no region: the default mode
    V: 0.01
    W: 4
  - name: bumper
    V: 0.01
    W: 0.0001
    region: {box: {upper: [0.3]}}
  - name: goal
    V: 0.01
    W: 4
    region: {box: {lower: [4.8], upper: [5.2]}}
plant:
  kind: rail
  motor_gain: 0.95
  deadband: 0.02
start:
  belief: {mean: [6], covariance: 4}
  true_state: [7]
goal:
  point: [5]
  mode: goal
  radius: 0.2
  max_covariance: 0.05
  tolerance: 0.3
  max_steps: 60
planner:
  Q: 0.5
  R: 1
  horizon: 12
  segments: 4
hierarchical:
  leg_horizon: 8
  leg_segments: 2
