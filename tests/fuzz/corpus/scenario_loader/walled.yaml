# Domain I of Jain & Niekum (CoRL 2018), section 5.1 and appendix B.1: 2-D navigation with walls
# at x = -2 and y = -2. Units are the paper's (state and control in the same length unit, one
# step per period). docs/scenarios.md says how the walls are modeled and why; every field is
# described in docs/scenario-format.md.
version: 1
name: walled
description: >-
  Domain I of Jain & Niekum (2018): 2-D navigation with walls at x = -2 and y = -2 and
  observation noise of variance 15
dimensions: {states: 2, inputs: 2, outputs: 2}

# The walls: the true plant's state is clamped into this box after every step, the estimator
# knows it as hard limits and the planner keeps its knot means inside it.
domain:
  lower: [-2, -2]
  upper: [15, 15]

# Every mode moves freely (x+ = x + u: A, B default to I) and is observed directly (C = I), with
# no process noise (the paper's V = 0). In contact, the coordinate across the wall is read
# precisely (variance 0.01); the contact band is 0.1 thick, so a belief pinned at a wall lies
# inside the wall's region rather than on its boundary.
modes:
  - name: free          # no region: the default mode, wherever no other region holds
    W: 15
  - name: wall_left     # x <= -1.9 (the corner belongs to it, as in the paper's case split)
    W: [0.01, 15]
    region: {box: {lower: [-.inf, -.inf], upper: [-1.9, .inf]}}
  - name: wall_bottom   # x >= -1.9, y <= -1.9
    W: [15, 0.01]
    region: {box: {lower: [-1.9, -.inf], upper: [.inf, -1.9]}}
  - name: goal          # the goal's neighbourhood
    W: 15
    region: {box: {lower: [-0.2, -0.2], upper: [0.2, 0.2]}}

# The true plant is the planning model (stopped by the walls of `domain`).
plant: {kind: hybrid}

start:
  belief: {mean: [5, 5], covariance: 11.5}
  true_state: [3.5, 2.0]

goal:
  point: [0, 0]
  mode: goal
  radius: 0.2           # the termination test: belief mean within 0.2 of the goal ...
  max_covariance: 1     # ... and largest covariance eigenvalue below 1
  tolerance: 0.2        # success also needs the true state within 0.2 of the goal
  max_steps: 200

planner:
  Q: 0.5
  R: 10
  Q_T: 1e4
  Lambda: 1e7
  horizon: 20
  segments: 5
  replan_threshold: 1   # the paper's delta

# Legs of 12 steps in 3 segments: the direct planner's 4 steps per segment, long enough to cross
# the domain from the start to a wall and from a wall to the goal. Algorithm 1's confidence is
# that of a belief with the termination test's covariance, ties toward the goal (the defaults).
hierarchical:
  leg_horizon: 12
  leg_segments: 3
