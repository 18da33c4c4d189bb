# coman_corridor_plan.yaml with the walls seen by the simulated noisy Lidar scan
# (data/corridor_lidar.ply: the walls' inner faces and the floor, 5 mm range noise, octree
# leaf 0.02 m) instead of boxes. The contacts stand on the floor plane (the half-space), cut
# to the same support regions; the planner and its limits are those of the box scenario.
name: coman_corridor_cloud_plan
description: >-
  Lidar scan of the corridor instead of boxes.
  COMAN+ plans its steps through the paper's corridor (section 6.2) from its SRDF home posture
  with its base at x = -2, facing forward, until its feet's centroid is past x = 4 (the default
  planner; one foot per transition, each stance an NSPG call from the previous posture). The floor's
  support regions keep the soles 5 cm from the walls.
robot: cogimon
start: {posture: home, base_position: [-2.0, 0.0, 0.958562088]}
environment:
  - {name: floor, type: halfspace}
  - {name: scan, type: point_cloud, file: data/corridor_lidar.ply, resolution: 0.02}
planner:
  motion: step
  reach: [0.12, 0.04]
  contacts:
    - {frame: l_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
  supports:
    - {obstacle: floor, name: floor_before, region: {min: [-10, -10], max: [-1.15, 10]}}
    - {obstacle: floor, name: floor_corridor, region: {min: [-1.15, -0.25], max: [4.15, 0.25]}}
    - {obstacle: floor, name: floor_after, region: {min: [4.15, -10], max: [10, 10]}}
  bounds: {min: [-2.5, -0.1], max: [4.6, 0.1]}
  range: 0.2
  min_contact_distance: 0.15
  max_calls: 3000
  time_limit: 60
goal: {of: contacts, min: [4.0, -0.2], max: [4.6, 0.2]}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
