# §6.2 of Rossini et al. 2021: Talos walks through the narrow corridor (0.7 m free width, 1.8 m high).
name: talos_corridor
description: >-
  Talos walks through the 0.7 m x 1.8 m corridor of the paper's section 6.2 (walls x from -1 to 4) with the walk generator: feet 0.17 m apart, 0.2 m steps, the point between the feet from x = -1.5 (in front of the corridor) to x = 3.5; 53 stances (double, single, double, ...; each double-stance posture is also checked stable on the single stance before it). Walking forward is possible only with the shoulders turned along the corridor: the start posture is the SRDF's half_sitting legs with torso_1_joint 1.309 rad (75 deg, its limit) and both arms folded in, found by minimising the upper body's width (a forward-kinematics optimisation over the URDF hulls) and checked collision-free and stable by nspg check; upper body |y| <= 0.23 m. Feasible by construction: every stance's posture was found by nspg run with T = 0.5 s from the previous one and passed every check, for seeds 1-10 (100% of the calls).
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
  - {name: wall_left, type: box, position: [1.5, 0.45, 0.9], size: [5.0, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [1.5, -0.45, 0.9], size: [5.0, 0.2, 1.8]}
stances:
  - walk:
      left: {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[-1.5, 0.0, 0.0], [3.5, 0.0, 0.0]]
      step_length: 0.2
      step_width: 0.17
      first: left
      include_start: true
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
