# A witness of talos_single_stance_small_foot.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: talos
q: [0.020770781, 0.123309567, 0.792361893, 0.0151743089, 0.00282717199, -0.0888428057, 0.995926053, 0.176943329, -0.341507573, -0.752244604, 1.8056935, -1.05656384, 0.310776807, -0.039350105, -0.5236, -1.17976034, 1.53863648, -0.373925181, 0.101881137, 0, 0.006761, 0.25847, 0.173046, -0.0002, -0.525366, 0, 0, 0.1, 0, -0.25847, -0.173046, 0.0002, -0.525366, 0, 0, 0.1, 0, 0, 0]
stance:
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.05, 0.025]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
parameters: {timeout: 0.5, seed: 1}
