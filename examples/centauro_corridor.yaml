# CENTAURO in the paper's corridor (0.7 m wide, 1.8 m high): legs turned to point forward
# and back, arms raised in, but the left shoulder rolled out so that the left hand is 4 cm
# into the left wall. The NSPG moves that arm, and only it, back between the walls.
#   build/nspg check examples/centauro_corridor.yaml       # why q is rejected
#   build/nspg generate examples/centauro_corridor.yaml    # a feasible posture near q
robot: centauro
q: [0.00433189, 0.000374439, 0.789185, -0.000242411, 0.00287973, -1.28477e-05, 0.999996,
    0.19981, -1.369, -1.33899, -0.0306461, -0.1, 0,
    -0.199933, 1.37055, 1.34017, -0.0301236, 0.1, 0,
    -0.20022, 1.29109, 1.71135, 0.429576, 0.18, 0,
    0.200198, -1.29048, -1.71077, -0.42973, -0.18, 0,
    3.56617e-13,
    -2.16, 0.55, 1.82, -0.31, 0.0500815, -0.781461,
    -2.16, -0.3, -1.82, -0.31, -0.0500815, -0.781461,
    0, 0]
stance:
  - {frame: contact_1, type: point, position: [0.587282, 0.156011, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.563342, -0.160863, 0.0], friction: 0.7}
  - {frame: contact_3, type: point, position: [-0.475921, 0.178585, 0.0], friction: 0.7}
  - {frame: contact_4, type: point, position: [-0.475921, -0.178585, 0.0], friction: 0.7}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [0.1, 0.45, 0.9], size: [4.0, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [0.1, -0.45, 0.9], size: [4.0, 0.2, 1.8]}
parameters:
  timeout: 0.5
  seed: 1
