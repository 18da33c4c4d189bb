# Talos at 'half_sitting' with its head and shoulders 10 cm inside a shelf board above
# it: it must crouch under it. Made by bench_hard --make; a witness in talos_low_shelf.witness.yaml.
robot:
  name: talos
q: half_sitting
stance:
  - {frame: right_sole_link, type: surface, position: [-0.00884695289, -0.0851827559, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
  - {name: shelf, type: box, position: [0.0055025106, -0.000359977397, 1.61828431], size: [1.2, 1.2, 0.05]}
parameters: {timeout: 0.5, seed: 1}
