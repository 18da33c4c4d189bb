# A witness of go1_low_ceiling.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: go1
  frames:
    FL_foot_ground: {parent: FL_foot, position: [-0.0173782407, 0, -0.00989933086]}
    FR_foot_ground: {parent: FR_foot, position: [-0.0173782407, 0, -0.00989933086]}
    RL_foot_ground: {parent: RL_foot, position: [-0.0173782407, 0, -0.00989933086]}
    RR_foot_ground: {parent: RR_foot, position: [-0.0173782407, 0, -0.00989933086]}
q: [-0.00479686874, -0.00430223486, 0.176946858, 0.00702171306, -0.00471163498, -0.00077628143, 0.999963946, 0.0099576505, 0.969030186, -2.27584516, 0.0103166086, 0.976667795, -2.3016324, 0.00722659244, 0.976198206, -2.29490723, 0.00752015413, 0.982776286, -2.31833696]
stance:
  - {frame: FL_foot_ground, type: point, position: [0.220381416, 0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: FR_foot_ground, type: point, position: [0.220381416, -0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: RL_foot_ground, type: point, position: [-0.155818584, 0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
  - {frame: RR_foot_ground, type: point, position: [-0.155818584, -0.12675, -0.0138264028], quaternion: [0, 0, 0, 1], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.0138264028]}
  - {name: ceiling, type: box, position: [-0.0368704307, 0, 0.287], size: [3, 3, 0.1]}
parameters: {timeout: 0.5, seed: 1}
