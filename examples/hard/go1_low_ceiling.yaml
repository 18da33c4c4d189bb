# go1 at 'standing' under a ceiling 8 cm below the top of its standing geometry: it must crouch.
# Made by bench_hard --make; a witness in go1_low_ceiling.witness.yaml.
robot:
  name: go1
  frames:
    FL_foot_ground: {parent: FL_foot, position: [-0.0173782407, 0, -0.00989933086]}
    FR_foot_ground: {parent: FR_foot, position: [-0.0173782407, 0, -0.00989933086]}
    RL_foot_ground: {parent: RL_foot, position: [-0.0173782407, 0, -0.00989933086]}
    RR_foot_ground: {parent: RR_foot, position: [-0.0173782407, 0, -0.00989933086]}
q: standing
stance:
  - {frame: FL_foot_ground, type: point, position: [0.220381416, 0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: FR_foot_ground, type: point, position: [0.220381416, -0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: RL_foot_ground, type: point, position: [-0.155818584, 0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: RR_foot_ground, type: point, position: [-0.155818584, -0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.0138264028]}
  - {name: ceiling, type: box, position: [-0.0368704307, 0, 0.287], size: [3, 3, 0.1]}
parameters: {timeout: 0.5, seed: 1}
