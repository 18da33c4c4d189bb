# Section 6.1 of Rossini et al. 2021: COMAN+ climbs three steps (the last two banked) on 18 stances.

name: coman_stairs
description: >-
  COMAN+ climbs a stair of three steps on 18 stances (section 6.1 of the paper): step 1 is a flat
  box (x 0.22-0.50, top z = 0.15), steps 2 and 3 (x 0.50-0.78 and 0.78-1.06, tile top centres at z =
  0.30 and 0.45) are one tile per foot, every tile rotated +0.25 rad about x, each tile centred at
  its step's height, so the two tiles of a step lie on parallel planes 5 cm apart (chosen for COMAN+
  because its ankle roll is limited to +-0.262 rad: opposite banking left the IK at both ankle-roll
  limits), so the soles of a double stance are never co-planar; tread 0.28 m, rise 0.15 m, feet at
  |y| = 0.103 m, sole contacts (surface, 0.2 x 0.1 m, mu 0.8) on the tiles' top faces with the
  tiles' orientation. Step-to gait: double stance on the floor, then single stance, double stance on
  the next step, each stance one contact more or less than the one before. Both hands are added
  after the left foot reaches step 2 and stay for the single stances on the banked tiles; the left
  hand re-grasps further up before the last single stance and the right hand lets go at the end (18
  stances from a hands-free start make an odd number of hand changes, so the last stance keeps one
  hand). Hand contacts: point contacts (mu 0.8) at l_ball_tip/r_ball_tip, the centre of the ball
  hand's face, pressing on the top of small hand-hold blocks (6 x 6 x 4 cm boxes hold_left_1,
  hold_right_1, hold_left_2, their top face normal to the tip frame's z); the ball's hull reaches 9
  mm beyond the tip frame, an overlap exempt as the contact link; the default touch_tolerance (1 cm)
  is kept. The holds float (their mounts are not modelled). Derivation (scripts/derive_stairs.py):
  the start posture is the SRDF's home legs with both arms solved (URDF kinematics, least squares)
  to a pre-grasp pose with the ball face down, checked feasible and stable by nspg check; each hold
  is placed 5 cm under the ball tip of the posture nspg run found (seed 1) for the stance before,
  with that frame's orientation, and the re-grasp hold where the first one would be after the
  pelvis's displacement, oriented by nspg project onto that stance; so every stance was built from a
  posture that passed every check. Measured with nspg run --repetitions 10 --seed 1 (T = 0.5 s): 180
  of 180 postures found (10 of 10 sequences complete); total time of the 18 postures, median over
  the 10 runs, 0.040 s; slowest call 0.046 s.
robot: cogimon
start: [0.057389856, -0.0, 0.961561468, 0.0, -0.007269835, -0.0, 0.999973574, -0.000177269, -0.373743039, 2.785e-06, 0.716722609, -0.328439772, 0.000178304, 0.000177269, -0.373743039, -2.785e-06, 0.716722609, -0.328439772, -0.000178304, 0.0, 0.0, 0.973204901, 1.04948112, -0.052003851, -2.392078753, 0.586308911, 1.154046549, 0.0, 0.973206238, -1.049464523, 0.051994143, -2.392078754, -0.586310604, 1.154056556, 0.0]
environment:
  - {name: floor, type: halfspace}
  - {name: step1, type: box, position: [0.36, 0.0, 0.075], quaternion: [0.0, 0.0, 0.0, 1.0], size: [0.28, 0.8, 0.15]}
  - {name: step2_left, type: box, position: [0.64, 0.155666, 0.081995], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.45]}
  - {name: step2_right, type: box, position: [0.64, -0.044334, 0.081995], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.45]}
  - {name: step3_left, type: box, position: [0.92, 0.174221, 0.159326], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.6]}
  - {name: step3_right, type: box, position: [0.92, -0.025779, 0.159326], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.6]}
  - {name: hold_left_1, type: box, position: [0.488813, 0.174758, 1.099079], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], size: [0.06, 0.06, 0.04]}
  - {name: hold_right_1, type: box, position: [0.526586, -0.414772, 0.991159], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], size: [0.06, 0.06, 0.04]}
  - {name: hold_left_2, type: box, position: [0.628846, 0.164556, 1.170431], quaternion: [0.113066496, -0.01897084, -0.49105726, 0.863550139], size: [0.06, 0.06, 0.04]}
stances:
  # 1: double stance on the floor
  - - {frame: l_sole, type: surface, position: [0.0, 0.103, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.0, -0.103, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 2: single stance on the right foot (left lifted)
  - - {frame: r_sole, type: surface, position: [0.0, -0.103, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 3: left foot on step 1 (flat)
  - - {frame: l_sole, type: surface, position: [0.36, 0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.0, -0.103, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 4: single stance on the left foot
  - - {frame: l_sole, type: surface, position: [0.36, 0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 5: both feet on step 1
  - - {frame: l_sole, type: surface, position: [0.36, 0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.36, -0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 6: single stance on the right foot
  - - {frame: r_sole, type: surface, position: [0.36, -0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 7: left foot on the left tile of step 2 (banked)
  - - {frame: l_sole, type: surface, position: [0.64, 0.103, 0.300766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.36, -0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 8: left hand on hold_left_1
  - - {frame: l_sole, type: surface, position: [0.64, 0.103, 0.300766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.36, -0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
  # 9: right hand on hold_right_1
  - - {frame: l_sole, type: surface, position: [0.64, 0.103, 0.300766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.36, -0.103, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 10: single stance on the left tile of step 2, both hands
  - - {frame: l_sole, type: surface, position: [0.64, 0.103, 0.300766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 11: right foot on the right tile of step 2
  - - {frame: l_sole, type: surface, position: [0.64, 0.103, 0.300766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.64, -0.103, 0.299234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 12: single stance on the right tile of step 2, both hands
  - - {frame: r_sole, type: surface, position: [0.64, -0.103, 0.299234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 13: left foot on the left tile of step 3
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.64, -0.103, 0.299234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.485399, 0.170353, 1.118287], quaternion: [0.140449148, -0.008958165, -0.555496662, 0.819522572], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 14: left hand released
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.64, -0.103, 0.299234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 15: left hand on hold_left_2 (re-grasp further up)
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.64, -0.103, 0.299234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.62597, 0.161023, 1.189905], quaternion: [0.113066496, -0.01897084, -0.49105726, 0.863550139], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 16: single stance on the left tile of step 3, both hands
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.62597, 0.161023, 1.189905], quaternion: [0.113066496, -0.01897084, -0.49105726, 0.863550139], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 17: right foot on the right tile of step 3
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.92, -0.103, 0.449234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.62597, 0.161023, 1.189905], quaternion: [0.113066496, -0.01897084, -0.49105726, 0.863550139], friction: 0.8}
    - {frame: r_ball_tip, type: point, position: [0.523936, -0.417462, 1.010799], quaternion: [0.022569696, -0.092110448, 0.522304747, 0.847469188], friction: 0.8}
  # 18: right hand released: both feet on step 3, left hand
  - - {frame: l_sole, type: surface, position: [0.92, 0.103, 0.450766], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: r_sole, type: surface, position: [0.92, -0.103, 0.449234], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: l_ball_tip, type: point, position: [0.62597, 0.161023, 1.189905], quaternion: [0.113066496, -0.01897084, -0.49105726, 0.863550139], friction: 0.8}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
