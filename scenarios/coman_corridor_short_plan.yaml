# The authors' setting of §6.2 (their planner code, ADVRHumanoids/cartesio_planning, and their
# scan): COMAN+ from its SRDF 'home' posture, facing forward, in front of a 0.7 m x 1.8 m
# corridor only 1.05 m long (x from 0 to 1.05) behind a front panel (a wall across x = -0.1..0
# with the corridor as its opening), to a goal 3 m ahead of the start. The default planner;
# each transition moves one foot: the single stance, then the double stance with it placed.
name: coman_corridor_short_plan
description: >-
  COMAN+ plans its steps through a short corridor behind a front panel (the authors' setting
  of section 6.2): from its SRDF home posture with its base at x = -1, facing forward, until
  its feet's centroid is past x = 2 (the default planner; one foot per transition). The
  floor's support regions keep the soles 5 cm from the walls and the panel.
robot: cogimon
start: {posture: home, base_position: [-1.0, 0.0, 0.958562088]}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [0.525, 0.45, 0.9], size: [1.05, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [0.525, -0.45, 0.9], size: [1.05, 0.2, 1.8]}
  - {name: panel_left, type: box, position: [-0.05, 1.175, 0.9], size: [0.1, 1.65, 1.8]}
  - {name: panel_right, type: box, position: [-0.05, -1.175, 0.9], size: [0.1, 1.65, 1.8]}
planner:
  motion: step
  reach: [0.12, 0.04]
  contacts:
    - {frame: l_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
  supports:
    - {obstacle: floor, name: floor_before, region: {min: [-10, -10], max: [-0.25, 10]}}
    - {obstacle: floor, name: floor_corridor, region: {min: [-0.25, -0.25], max: [1.2, 0.25]}}
    - {obstacle: floor, name: floor_after, region: {min: [1.2, -10], max: [10, 10]}}
  bounds: {min: [-1.5, -0.1], max: [2.6, 0.1]}
  range: 0.2
  min_contact_distance: 0.15
  max_calls: 3000
  time_limit: 60
goal: {of: contacts, min: [2.0, -0.2], max: [2.6, 0.2]}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
