# Section 6.1 of Rossini et al. 2021: Talos climbs three steps (the last two banked) on 18 stances.

name: talos_stairs
description: >-
  Talos climbs a stair of three steps on 18 stances (section 6.1 of the paper): step 1 is a flat box
  (x 0.22-0.50, top z = 0.15), steps 2 and 3 (x 0.50-0.78 and 0.78-1.06, tile top centres at z =
  0.30 and 0.45) are one tile per foot, each banked 0.25 rad about x as a ridge (left tiles rotated
  -0.25 rad, right ones +0.25 rad, each sole's normal leaning outwards), so the soles of a double
  stance are never co-planar; tread 0.28 m, rise 0.15 m, feet at |y| = 0.090 m, sole contacts
  (surface, 0.2 x 0.1 m, mu 0.8) on the tiles' top faces with the tiles' orientation. Step-to gait:
  double stance on the floor, then single stance, double stance on the next step, each stance one
  contact more or less than the one before. Both hands are added after the left foot reaches step 2
  and stay for the single stances on the banked tiles; the left hand re-grasps further up before the
  last single stance and the right hand lets go at the end (18 stances from a hands-free start make
  an odd number of hand changes, so the last stance keeps one hand). Hand contacts: point contacts
  (mu 0.8) at gripper_left/right_fingertip_3_link (the open gripper's single finger) on the top face
  of small hand-hold bars (boxes 10 x 4 x 2.5 cm: hold_left_1, hold_right_1, hold_left_2) that lie
  between the single finger and the two opposite fingers, so no other gripper link touches them; the
  fingertip frame sits 5 mm inside its hull, so the fingertip (and the adjacent
  gripper_*_inner_single_link, within 1 cm of the contact point) overlap the bar by up to 5 mm,
  exempt as touching links; the default touch_tolerance (1 cm) is kept. The holds float (their
  mounts are not modelled). Derivation (scripts/derive_stairs.py): the start posture is
  half_sitting's legs with both arms solved (URDF kinematics, least squares) to a pre-grasp pose
  with the single finger on top, checked feasible and stable by nspg check; each hold is placed 8 cm
  ahead of the fingertip frame (along the fingers) of the posture nspg run found (seed 1) for the
  stance before, with that frame's orientation, and the re-grasp hold where the first one would be
  after the pelvis's displacement, oriented by nspg project onto that stance; so every stance was
  built from a posture that passed every check. Measured with nspg run --repetitions 10 --seed 1 (T
  = 0.5 s): 180 of 180 postures found (10 of 10 sequences complete); total time of the 18 postures,
  median over the 10 runs, 0.031 s; slowest call 0.034 s.
robot: talos
start: [0.008890677, -0.000709863, 1.019257301, 0.000202021, 2.5991e-05, -1e-09, 0.999999979, 4.46e-07, 0.008329332, -0.4112205, 0.859090136, -0.447921619, -0.008733374, -3.64e-07, -0.007265814, -0.411464902, 0.85962515, -0.448212231, 0.006861773, 0.0, 0.006761, 0.328348181, 0.569733914, -0.654937748, -1.155964372, -0.979791567, 0.701397148, -0.661778783, 0.0, -0.331372278, -0.567607791, 0.656216964, -1.160218149, 0.985731348, -0.697796405, -0.658110189, 0.0, 0.0, 0.0]
environment:
  - {name: floor, type: halfspace}
  - {name: step1, type: box, position: [0.36, 0.0, 0.075], quaternion: [0.0, 0.0, 0.0, 1.0], size: [0.28, 0.8, 0.15]}
  - {name: step2_left, type: box, position: [0.64, 0.044334, 0.081995], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.45]}
  - {name: step2_right, type: box, position: [0.64, -0.044334, 0.081995], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.45]}
  - {name: step3_left, type: box, position: [0.92, 0.025779, 0.159326], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.6]}
  - {name: step3_right, type: box, position: [0.92, -0.025779, 0.159326], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], size: [0.28, 0.2, 0.6]}
  - {name: hold_left_1, type: box, position: [0.649569, 0.170395, 1.210205], quaternion: [-0.622842625, -0.391551427, 0.193640519, 0.64904383], size: [0.1, 0.04, 0.025]}
  - {name: hold_right_1, type: box, position: [0.677441, -0.332868, 1.116202], quaternion: [-0.36071743, -0.702075695, 0.536729391, 0.298151329], size: [0.1, 0.04, 0.025]}
  - {name: hold_left_2, type: box, position: [0.803596, 0.148004, 1.292605], quaternion: [-0.645657652, -0.329606507, 0.168144416, 0.667991918], size: [0.1, 0.04, 0.025]}
stances:
  # 1: double stance on the floor
  - - {frame: left_sole_link, type: surface, position: [0.0, 0.09, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.0, -0.09, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 2: single stance on the right foot (left lifted)
  - - {frame: right_sole_link, type: surface, position: [0.0, -0.09, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 3: left foot on step 1 (flat)
  - - {frame: left_sole_link, type: surface, position: [0.36, 0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.0, -0.09, 0.0], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 4: single stance on the left foot
  - - {frame: left_sole_link, type: surface, position: [0.36, 0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 5: both feet on step 1
  - - {frame: left_sole_link, type: surface, position: [0.36, 0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.36, -0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 6: single stance on the right foot
  - - {frame: right_sole_link, type: surface, position: [0.36, -0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 7: left foot on the left tile of step 2 (banked)
  - - {frame: left_sole_link, type: surface, position: [0.64, 0.09, 0.302553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.36, -0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
  # 8: left hand on hold_left_1
  - - {frame: left_sole_link, type: surface, position: [0.64, 0.09, 0.302553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.36, -0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
  # 9: right hand on hold_right_1
  - - {frame: left_sole_link, type: surface, position: [0.64, 0.09, 0.302553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.36, -0.09, 0.15], quaternion: [0.0, 0.0, 0.0, 1.0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 10: single stance on the left tile of step 2, both hands
  - - {frame: left_sole_link, type: surface, position: [0.64, 0.09, 0.302553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 11: right foot on the right tile of step 2
  - - {frame: left_sole_link, type: surface, position: [0.64, 0.09, 0.302553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.64, -0.09, 0.302553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 12: single stance on the right tile of step 2, both hands
  - - {frame: right_sole_link, type: surface, position: [0.64, -0.09, 0.302553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 13: left foot on the left tile of step 3
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.64, -0.09, 0.302553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.648675, 0.178304, 1.190384], quaternion: [0.343347255, 0.928539201, 0.112056057, 0.085854852], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 14: left hand released
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.64, -0.09, 0.302553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 15: left hand on hold_left_2 (re-grasp further up)
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.64, -0.09, 0.302553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.802684, 0.155836, 1.272753], quaternion: [0.407949323, 0.905700246, 0.091898179, 0.069563912], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 16: single stance on the left tile of step 3, both hands
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.802684, 0.155836, 1.272753], quaternion: [0.407949323, 0.905700246, 0.091898179, 0.069563912], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 17: right foot on the right tile of step 3
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.92, -0.09, 0.452553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.802684, 0.155836, 1.272753], quaternion: [0.407949323, 0.905700246, 0.091898179, 0.069563912], friction: 0.8}
    - {frame: gripper_right_fingertip_3_link, type: point, position: [0.675126, -0.333635, 1.094981], quaternion: [-0.289968163, 0.948836923, 0.051390101, 0.113956202], friction: 0.8}
  # 18: right hand released: both feet on step 3, left hand
  - - {frame: left_sole_link, type: surface, position: [0.92, 0.09, 0.452553], quaternion: [-0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0.92, -0.09, 0.452553], quaternion: [0.124674733, 0.0, 0.0, 0.992197667], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: gripper_left_fingertip_3_link, type: point, position: [0.802684, 0.155836, 1.272753], quaternion: [0.407949323, 0.905700246, 0.091898179, 0.069563912], friction: 0.8}
parameters: {dt: 0.005, reset_every: 10, timeout: 0.5}
seed: 1
repetitions: 1
