# Talos at 'half_sitting' beside a wall whose face cuts its left arm (the arm 3 cm into it).
# Made by bench_hard --make; a witness in talos_arm_through_wall.witness.yaml.
robot:
  name: talos
q: half_sitting
stance:
  - {frame: right_sole_link, type: surface, position: [-0.00884695289, -0.0851827559, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
  - {name: wall, type: box, position: [0, 0.622310846, 1], size: [2, 0.2, 2]}
parameters: {timeout: 0.5, seed: 1}
