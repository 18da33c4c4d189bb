# centauro_corridor_plan.yaml with the walls seen by the simulated noisy Lidar scan
# (data/corridor_lidar.ply: the walls' inner faces and the floor, 5 mm range noise, octree
# leaf 0.02 m) instead of boxes. The contacts stand on the floor plane (the half-space), cut
# to the same support regions; the planner and its limits are those of the box scenario.
name: centauro_corridor_cloud_plan
description: >-
  Lidar scan of the corridor instead of boxes.
  CENTAURO plans its way through the paper's corridor (section 6.2): from homing_balanced with
  its base at x = -2 (the front wheels 0.5 m before the entrance) until the wheels' centroid
  is past x = 4, rolling its four wheels (the default planner: each motion in sub-steps,
  each an NSPG call from the previous sub-step's posture; each axle's wheels narrow and widen
  as mirror images). The floor's support regions leave a 5 cm margin to the walls.
robot: centauro
start: {posture: homing_balanced, base_position: [-2.0, 0.0, 0.810849885]}
environment:
  - {name: floor, type: halfspace}
  - {name: scan, type: point_cloud, file: data/corridor_lidar.ply, resolution: 0.02}
planner:
  motion: roll
  contacts:
    - {frame: contact_1, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.25], max: [0.15, 0.02]}}
    - {frame: contact_2, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.02], max: [0.15, 0.25]}}
    - {frame: contact_3, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.25], max: [0.15, 0.02]}}
    - {frame: contact_4, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.02], max: [0.15, 0.25]}}
  supports:
    - {obstacle: floor, name: floor_before, region: {min: [-10, -10], max: [-1.05, 10]}}
    - {obstacle: floor, name: floor_corridor, region: {min: [-1.05, -0.3], max: [4.05, 0.3]}}
    - {obstacle: floor, name: floor_after, region: {min: [4.05, -10], max: [10, 10]}}
  mirror: [[contact_1, contact_2], [contact_3, contact_4]]   # the axles
  bounds: {min: [-2.5, -0.1], max: [4.6, 0.1]}
  heading: [-0.1, 0.1]
  range: 0.2
  max_calls: 3000
  time_limit: 60
goal: {of: contacts, min: [4.0, -0.2], max: [4.6, 0.2]}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
