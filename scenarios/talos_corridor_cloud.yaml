# §6.2 of Rossini et al. 2021: Talos walks through the narrow corridor (0.7 m free width, 1.8 m high).
name: talos_corridor_cloud
description: >-
  The talos_corridor walk (53 stances, torso turned 75 deg, arms folded) with the walls given as
  the simulated noisy Lidar scan data/corridor_lidar.ply (walls and floor, 5 mm range noise,
  octree leaf 0.02 m), the floor half-space kept, T = 1 s, default parameters (the scan's floor
  exempt in the soles' support regions, docs/collision.md). Feasible by
  construction: every stance's posture was found by nspg run from the previous one and passed
  every check (each stance in at least 9 of 10 seeds); measured over seeds 1-10: 99.2% of 530
  calls (4 calls timed out near the noisy walls) with touch_tolerance 0.05 m; at the default
  parameters, seed 1 x 3 repetitions: 97.5% of 159 calls (4 time-outs), t 0.059 s on average
  (2-core VM shared with other builds; 95.6% and 96.2% in earlier runs; there the same run with
  touch_tolerance 0.05 m and the former rule gave 51.6%).
robot: talos
start: [-1.49115305, 0.000182755911, 1.01927202, 0, 0, 0, 1,
         0, 0, -0.411354, 0.859395, -0.448041, -0.001708,
         0, 0, -0.411354, 0.859395, -0.448041, -0.001708,
         1.308996939, 0.006761,
         0.523598776, 0.201018464, 1.19552945, -0.739633749, 2.14463801, -0.860365986, 0.478832385, 0,
         0.0422115701, -0.679214588, 0.368924196, -0.610316246, -1.58386301, -1.3962634, -0.698131701, 0,
         0, 0]
environment:
  - {name: floor, type: halfspace}
  - {name: scan, type: point_cloud, file: data/corridor_lidar.ply, resolution: 0.02}
stances:
  - walk:
      left: {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[-1.5, 0.0, 0.0], [3.5, 0.0, 0.0]]
      step_length: 0.2
      step_width: 0.17
      first: left
      include_start: true
parameters: {dt: 0.005, reset_every: 10, timeout: 1}
seed: 1
repetitions: 1
