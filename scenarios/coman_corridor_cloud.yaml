# §6.2 of Rossini et al. 2021: COMAN+ walks through the narrow corridor (0.7 m free width, 1.8 m high).
name: coman_corridor_cloud
description: >-
  The coman_corridor walk (53 stances, torso turned 67 deg, arms folded) with the walls given as
  the simulated noisy Lidar scan data/corridor_lidar.ply (walls and floor, 5 mm range noise,
  octree leaf 0.02 m), the floor half-space kept, T = 1 s, default parameters (the scan's floor
  exempt in the soles' support regions, docs/collision.md). Feasible by construction: every
  stance's posture was found by nspg run from the previous one and passed every check; measured
  over seeds 1-10: 100% of 530 calls with touch_tolerance 0.05 m; at the default parameters,
  seed 1 x 3 repetitions: 100% of 159 calls, t 0.010 s on average (2-core VM shared with other
  builds; 98.7% and 100% in earlier runs, the misses time-outs).
robot: cogimon
start: [-1.41235208, 0, 0.958562088, 0, 0, 0, 1,
         0, -0.363826, 0, 0.731245, -0.30742, 0,
         0, -0.363826, 0, 0.731245, -0.30742, 0,
         0, 1.1713131,
         1.603, 0.007266, -0.246779365, -2.3532509, -2.51021907, -1.562, -0.232656335,
         -0.393926039, -0.007266, -2.55, -2.45441906, 2.51373674, -1.542, 0.568392809]
environment:
  - {name: floor, type: halfspace}
  - {name: scan, type: point_cloud, file: data/corridor_lidar.ply, resolution: 0.02}
stances:
  - walk:
      left: {frame: l_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: r_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[-1.5, 0.0, 0.0], [3.5, 0.0, 0.0]]
      step_length: 0.2
      step_width: 0.2063
      first: left
      include_start: true
parameters: {dt: 0.005, reset_every: 10, timeout: 1}
seed: 1
repetitions: 1
