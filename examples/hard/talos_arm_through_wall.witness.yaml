# A witness of talos_arm_through_wall.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: talos
q: [-0.0101297448, -0.00610505639, 1.0188029, -0.000369124877, -0.00569269138, -8.69979574e-06, 0.999983728, -9.20634252e-05, 0.0102958028, -0.412675009, 0.863154739, -0.439093739, -0.0095579357, -9.20504812e-05, 0.010293953, -0.412286742, 0.862296036, -0.438623304, -0.00955608589, 0, 0.006761, 0.254253936, 0.159440134, -0.00472106064, -0.526272708, -0.000360283946, -0.00288053222, 0.100448265, 0, -0.25847, -0.173046, 0.0002, -0.525366, 0, 0, 0.1, 0, 0, 0]
stance:
  - {frame: right_sole_link, type: surface, position: [-0.00884695289, -0.0851827559, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
  - {name: wall, type: box, position: [0, 0.622310846, 1], size: [2, 0.2, 2]}
parameters: {timeout: 0.5, seed: 1}
