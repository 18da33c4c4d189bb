# §6.2 of Rossini et al. 2021: CENTAURO rolls its four wheels through the narrow corridor
# (0.7 m of free width between y = -0.35 and 0.35, 1.8 m high, x from -1 to 4).
name: centauro_corridor_cloud
description: >-
  CENTAURO rolls through the 0.7 m x 1.8 m corridor of the paper's section 6.2, the walls given as
  a simulated noisy Lidar scan (data/corridor_lidar.ply, made by scripts/make_lidar_corridor.py:
  walls and floor, 5 mm range noise; octree leaf 0.02 m) instead of boxes, the floor half-space
  kept. Its base goes from x = -1.0 (front wheels just inside the corridor) to x = 2.8 in 0.1 m
  steps: 39 stances, the same four wheel contacts (contact_1..4, friction 0.7) moving along x. The
  start is the narrowed posture of examples/centauro_corridor.yaml with its left arm mirrored from
  the right one (legs turned in, arms raised in; collision-free by nspg check), moved to x = -1.0;
  the wheel positions are that posture's contact_1..4 points. Feasible by construction: every
  stance's posture was found by nspg (T = 0.5 s, from the previous one) and passed every check;
  measured over seeds 1-10: 99.7% of 390 calls (one stance of one seed timed out), with
  touch_tolerance 0.05 m; at the default parameters (the scan's floor exempt in the wheels'
  support regions, docs/collision.md), seed 1 x 3 repetitions: 100% of 117 calls, t 3.3 ms
  on average (2-core VM shared with other builds).
robot: centauro
start: [-0.995669381, 0.000374506619, 0.789184759, -0.000242358078, 0.00287933164, -1.25837704e-05, 0.999995825,
         0.199809948, -1.36900157, -1.33898936, -0.0306465387, -0.1, 0,
         -0.199932914, 1.37055113, 1.3401686, -0.0301226534, 0.1, 0,
         -0.200218513, 1.29109114, 1.71134829, 0.429577025, 0.18, 0,
         0.200196409, -1.29047961, -1.71077057, -0.429729657, -0.18, 0,
         0,
         -2.16, 0.3, 1.82, -0.31, 0.0500815, -0.781461,
         -2.16, -0.3, -1.82, -0.31, -0.0500815, -0.781461,
         0, 0]
environment:
  - {name: floor, type: halfspace}
  - {name: scan, type: point_cloud, file: data/corridor_lidar.ply, resolution: 0.02}
stances:
  - roll:
      contacts:
        - {frame: contact_1, type: point, position: [0.587282, 0.156011, 0.0], friction: 0.7}
        - {frame: contact_2, type: point, position: [0.563342, -0.160863, 0.0], friction: 0.7}
        - {frame: contact_3, type: point, position: [-0.475921, 0.178585, 0.0], friction: 0.7}
        - {frame: contact_4, type: point, position: [-0.475921, -0.178585, 0.0], friction: 0.7}
      path: [[-1.0, 0.0, 0.0], [2.8, 0.0, 0.0]]
      step_length: 0.1
      include_start: true
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
