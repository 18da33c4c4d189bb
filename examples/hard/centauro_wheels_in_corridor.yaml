# CENTAURO from its SRDF posture 'homing_balanced' with its wheels placed inside the
# paper's 0.7 m corridor (|y| <= 0.22 m): its legs and arms start deep in the walls.
# Made by bench_hard --make; a witness in centauro_wheels_in_corridor.witness.yaml.
robot:
  name: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [0.34942093, 0.22, -0.810849844], quaternion: [-0, -0, -1.92648675e-12, 1], friction: 0.5, upright: true}
  - {frame: contact_2, type: point, position: [0.34942093, -0.22, -0.810849844], quaternion: [0, 0, 2.06160089e-12, 1], friction: 0.5, upright: true}
  - {frame: contact_4, type: point, position: [-0.349421229, -0.22, -0.810849855], quaternion: [-0, -0, -1.18924315e-12, 1], friction: 0.5, upright: true}
  - {frame: contact_3, type: point, position: [-0.349421229, 0.22, -0.810849855], quaternion: [0, 0, 1.05410125e-12, 1], friction: 0.5, upright: true}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.810849885]}
  - {name: wall_left, type: box, position: [0, 0.45, 0.9], size: [4, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [0, -0.45, 0.9], size: [4, 0.2, 1.8]}
parameters: {timeout: 0.5, seed: 1}
