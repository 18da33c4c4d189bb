# The authors' setting of §6.2 (their planner code, ADVRHumanoids/cartesio_planning, and their
# scan): CENTAURO from its SRDF posture 'homing_nominal' (example-robot-data's name for their
# 'home') in front of a 0.7 m x 1.8 m corridor only 1.05 m long (x from 0 to 1.05) behind a
# front panel (a wall across x = -0.1..0 with the corridor as its opening), to a goal 3 m ahead
# of the start. The default planner; each axle's wheels narrow and widen as mirror images.
name: centauro_corridor_short_plan
description: >-
  CENTAURO plans through a short corridor behind a front panel (the authors' setting of
  section 6.2): from homing_nominal with its base at x = -1 until the wheels' centroid is past
  x = 2, rolling its four wheels (the default planner). The floor's support regions leave a
  5 cm margin to the walls and the panel.
robot: centauro
start: {posture: homing_nominal, base_position: [-1.0, 0.0, 0.810849885]}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [0.525, 0.45, 0.9], size: [1.05, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [0.525, -0.45, 0.9], size: [1.05, 0.2, 1.8]}
  - {name: panel_left, type: box, position: [-0.05, 1.175, 0.9], size: [0.1, 1.65, 1.8]}
  - {name: panel_right, type: box, position: [-0.05, -1.175, 0.9], size: [0.1, 1.65, 1.8]}
planner:
  motion: roll
  contacts:
    - {frame: contact_1, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.25], max: [0.15, 0.02]}}
    - {frame: contact_2, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.02], max: [0.15, 0.25]}}
    - {frame: contact_3, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.25], max: [0.15, 0.02]}}
    - {frame: contact_4, type: point, friction: 0.7, upright: true, reach: {min: [-0.15, -0.02], max: [0.15, 0.25]}}
  supports:
    - {obstacle: floor, name: floor_before, region: {min: [-10, -10], max: [-0.15, 10]}}
    - {obstacle: floor, name: floor_corridor, region: {min: [-0.15, -0.3], max: [1.1, 0.3]}}
    - {obstacle: floor, name: floor_after, region: {min: [1.1, -10], max: [10, 10]}}
  mirror: [[contact_1, contact_2], [contact_3, contact_4]]   # the axles
  bounds: {min: [-1.5, -0.1], max: [2.6, 0.1]}
  heading: [-0.1, 0.1]
  range: 0.2
  max_calls: 3000
  time_limit: 60
goal: {of: contacts, min: [2.0, -0.2], max: [2.6, 0.2]}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
