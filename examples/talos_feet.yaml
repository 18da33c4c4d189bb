# Talos standing on both feet (surface contacts, 0.2 m x 0.1 m soles) on flat ground,
# the left foot 2 cm forward of half_sitting's.
#   build/nspg project examples/talos_feet.yaml
robot: talos
q: half_sitting
stance:
  - frame: left_sole_link
    type: surface
    position: [0.011, 0.085, 0.0]
    quaternion: [0, 0, 0, 1]
    friction: 0.8
    half_size: [0.1, 0.05]
  - frame: right_sole_link
    type: surface
    position: [-0.009, -0.085, 0.0]
    quaternion: [0, 0, 0, 1]
    friction: 0.8
    half_size: [0.1, 0.05]
