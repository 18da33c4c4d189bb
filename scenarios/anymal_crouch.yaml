# ANYmal crawls under a ceiling that steps down (issue 27): from its own SRDF posture and its own
# foot frames (ball feet), into a passage 4 cm lower than its standing height, then one 12 cm lower.
name: anymal_crouch
description: >-
  ANYmal (example-robot-data's anymal_b_simple) crawls one foot at a time (the crawl generator:
  LH, LF, RH, RF; 0.15 m strides) along x from -0.8 m to 1.8 m, the point between its feet on a
  level floor. Its standing posture ('standing', the SRDF's first state) reaches 0.688 m above
  the floor; a ceiling 4 cm lower (0.648 m) covers x from 0 to 1 m and one 12 cm lower (0.568 m)
  from 1 m on, so that it must crouch, its shanks tilting, on balls that roll with them. The
  start is the SRDF posture with the base lifted 8.9 mm (its balls' lowest points on the floor),
  the contacts the robot's own foot frames (LF_FOOT, ...: frames inside their 31 mm foot spheres,
  ball feet) where that posture puts them; default parameters. Nothing here was tuned to pass:
  docs/benchmarks.md reports what the run does.
robot: anymal
start: {posture: standing, base_position: [-0.8, 0.0, 0.00889725925]}
environment:
  - {name: floor, type: halfspace}
  - {name: ceiling_high, type: box, position: [0.5, 0.0, 0.698], size: [1.0, 2.0, 0.1]}
  - {name: ceiling_low, type: box, position: [2.0, 0.0, 0.618], size: [2.0, 2.0, 0.1]}
stances:
  - crawl:
      contacts:
        - {frame: LH_FOOT, type: point, position: [-0.363044, 0.200790, 0.0], friction: 0.5}
        - {frame: LF_FOOT, type: point, position: [0.363044, 0.200790, 0.0], friction: 0.5}
        - {frame: RH_FOOT, type: point, position: [-0.363044, -0.200790, 0.0], friction: 0.5}
        - {frame: RF_FOOT, type: point, position: [0.363044, -0.200790, 0.0], friction: 0.5}
      path: [[-0.8, 0.0, 0.0], [1.8, 0.0, 0.0]]
      step_length: 0.15
      include_start: true
parameters: {timeout: 0.5}
seed: 1
repetitions: 1
