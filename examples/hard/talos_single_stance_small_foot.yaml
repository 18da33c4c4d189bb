# Talos at 'half_sitting' on its left sole alone, the sole 10 cm x 5 cm: the CoM must
# move 8.5 cm sideways over it. Made by bench_hard --make; a witness in talos_single_stance_small_foot.witness.yaml.
robot:
  name: talos
q: half_sitting
stance:
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.05, 0.025]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
parameters: {timeout: 0.5, seed: 1}
