# §6.2 of Rossini et al. 2021: COMAN+ walks through the narrow corridor (0.7 m free width, 1.8 m high).
name: coman_corridor
description: >-
  COMAN+ walks through the 0.7 m x 1.8 m corridor of the paper's section 6.2 (walls x from -1 to 4) with the walk generator: feet 0.2063 m apart, 0.2 m steps, the point between the feet from x = -1.5 (in front of the corridor) to x = 3.5; 53 stances (double, single, double, ...; each double-stance posture is also checked stable on the single stance before it). Walking forward is possible only with the shoulders turned along the corridor: the start posture is the SRDF's home legs with WaistYaw 1.171 rad (67 deg) and both arms folded (elbows bent, several arm joints at their limits), found by minimising the upper body's width (a forward-kinematics optimisation over the URDF hulls) and checked collision-free and stable by nspg check; upper body |y| <= 0.23 m. Feasible by construction: every stance's posture was found by nspg run with T = 0.5 s from the previous one and passed every check, for seeds 1-20 (100% of 1060 calls; the slowest call took 0.4997 s, so T = 0.5 s is tight).
robot: cogimon
start: [-1.41235208, 0, 0.958562088, 0, 0, 0, 1,
         0, -0.363826, 0, 0.731245, -0.30742, 0,
         0, -0.363826, 0, 0.731245, -0.30742, 0,
         0, 1.1713131,
         1.603, 0.007266, -0.246779365, -2.3532509, -2.51021907, -1.562, -0.232656335,
         -0.393926039, -0.007266, -2.55, -2.45441906, 2.51373674, -1.542, 0.568392809]
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [1.5, 0.45, 0.9], size: [5.0, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [1.5, -0.45, 0.9], size: [5.0, 0.2, 1.8]}
stances:
  - walk:
      left: {frame: l_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: r_sole, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[-1.5, 0.0, 0.0], [3.5, 0.0, 0.0]]
      step_length: 0.2
      step_width: 0.2063
      first: left
      include_start: true
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
