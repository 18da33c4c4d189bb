# §6.2 of Rossini et al. 2021, through the planner: COMAN+ from its SRDF 'home' posture, facing
# forward, in front of the 0.7 m x 1.8 m corridor (walls from x = -1 to 4) to its far end. The
# default planner grows stances; each transition moves one foot: the single stance on the other foot,
# then the double stance with the moved foot placed (stable on the single stance), each an
# NSPG call from the previous posture. Nothing is folded offline.
name: coman_corridor_plan
description: >-
  COMAN+ plans its steps through the paper's corridor (section 6.2) from its SRDF home posture
  with its base at x = -2, facing forward, until its feet's centroid is past x = 4 (the default
  planner; one foot per transition, each stance an NSPG call from the previous posture). The floor's
  support regions keep the soles 5 cm from the walls.
robot: cogimon
start: {posture: home, base_position: [-2.0, 0.0, 0.958562088]}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [1.5, 0.45, 0.9], size: [5.0, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [1.5, -0.45, 0.9], size: [5.0, 0.2, 1.8]}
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
