# A robot the paper did not plan for, through a doorway (issue 25): Talos from its SRDF posture
# 'half_sitting' (arms at its sides, as the SRDF has them), facing a 0.2 m thick wall with a
# doorway 0.8 m wide and 2.0 m high, to a goal 2 m ahead of the start.
# The default planner; each transition moves one foot: the single stance, then the double
# stance with the moved foot placed (stable on the single stance). Nothing is folded offline.
name: talos_doorway_plan
description: >-
  Talos plans its steps through a doorway 0.8 m wide in a 0.2 m wall (x from 0 to 0.2) from
  its SRDF half_sitting posture with its base at x = -1, facing forward, until its feet's
  centroid is past x = 1 (the default planner; one foot per transition). The floor's support
  regions keep the soles 5 cm from the wall and the door frame.
robot: talos
start: {posture: half_sitting, base_position: [-1.0, 0.0, 1.01927202]}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [0.1, 1.4, 1.1], size: [0.2, 2.0, 2.2]}
  - {name: wall_right, type: box, position: [0.1, -1.4, 1.1], size: [0.2, 2.0, 2.2]}
  - {name: lintel, type: box, position: [0.1, 0.0, 2.1], size: [0.2, 0.8, 0.2]}
planner:
  motion: step
  reach: [0.12, 0.04]
  contacts:
    - {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
  supports:
    - {obstacle: floor, name: floor_before, region: {min: [-10, -10], max: [-0.15, 10]}}
    - {obstacle: floor, name: floor_door, region: {min: [-0.15, -0.35], max: [0.35, 0.35]}}
    - {obstacle: floor, name: floor_after, region: {min: [0.35, -10], max: [10, 10]}}
  bounds: {min: [-1.5, -0.1], max: [1.6, 0.1]}
  range: 0.2
  min_contact_distance: 0.15
  max_calls: 3000
  time_limit: 60
goal: {of: contacts, min: [1.0, -0.2], max: [1.6, 0.2]}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
