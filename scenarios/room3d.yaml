# A 3-D room [-2, 10]^3 with contact sensors on the floor (z = -2) and on one wall (x = -2): the
# walled domain lifted to three dimensions. In contact the coordinate across the surface is read
# precisely (variance 0.01); elsewhere every coordinate is read with variance 10. The third
# coordinate, y, is never read precisely: only filtering reduces it. The goal mode's region is a
# column along y around the goal (the termination test is still the 3-D goal radius): a finite
# 3-D box would put its Gaussian mass on Genz's lattice integral, which made one direct plan take
# minutes (docs/scenarios.md).
version: 1
name: room3d
description: >-
  3-D room [-2, 10]^3 with contact sensing on the floor and one wall; observation noise of
  variance 10
dimensions: {states: 3, inputs: 3, outputs: 3}

domain:
  lower: [-2, -2, -2]
  upper: [10, 10, 10]

modes:
  - name: free
    W: 10
  - name: wall          # x <= -1.9 (the edge with the floor belongs to it)
    W: [0.01, 10, 10]
    region: {box: {lower: [-.inf, -.inf, -.inf], upper: [-1.9, .inf, .inf]}}
  - name: floor         # x >= -1.9, z <= -1.9
    W: [10, 10, 0.01]
    region: {box: {lower: [-1.9, -.inf, -.inf], upper: [.inf, .inf, -1.9]}}
  - name: goal          # a column around the goal along y: |x|, |z| <= 0.3, any y
    W: 10
    region: {box: {lower: [-0.3, -.inf, -0.3], upper: [0.3, .inf, 0.3]}}

plant: {kind: hybrid}

start:
  belief: {mean: [4, 4, 4], covariance: 8}
  true_state: [3, 2.5, 5]

goal:
  point: [0, 0, 0]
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
