# A witness of anymal_low_ceiling.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: anymal
  frames:
    LF_FOOT_ground: {parent: LF_FOOT, position: [-0.00911535893, 0.00309483592, -0.00621747736]}
    LH_FOOT_ground: {parent: LH_FOOT, position: [0.00911535893, 0.00309483592, -0.00621747736]}
    RF_FOOT_ground: {parent: RF_FOOT, position: [-0.00911535893, -0.00309483592, -0.00621747736]}
    RH_FOOT_ground: {parent: RH_FOOT, position: [0.00911535893, -0.00309483592, -0.00621747736]}
q: [-0.0070255925, -0.00805215093, 0.397882904, 0.00371709996, 0.00054874661, 4.90933142e-05, 0.99999294, -0.107677129, 0.939851907, -1.42014244, -0.107289849, -0.977702129, 1.42021582, 0.133790862, 0.955352723, -1.44461873, 0.133692513, -0.993588922, 1.44483626]
stance:
  - {frame: LF_FOOT_ground, type: point, position: [0.363044249, 0.200790016, -0.00889725925], quaternion: [0, 0, 0.0154355284, 0.999880865], friction: 0.5}
  - {frame: LH_FOOT_ground, type: point, position: [-0.363044249, 0.200790016, -0.00889725925], quaternion: [-0, -0, -0.0154355284, 0.999880865], friction: 0.5}
  - {frame: RF_FOOT_ground, type: point, position: [0.363044249, -0.200790016, -0.00889725925], quaternion: [-0, -0, -0.0154355284, 0.999880865], friction: 0.5}
  - {frame: RH_FOOT_ground, type: point, position: [-0.363044249, -0.200790016, -0.00889725925], quaternion: [0, 0, 0.0154355284, 0.999880865], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.00889725925]}
  - {name: ceiling, type: box, position: [0, 0, 0.6492], size: [3, 3, 0.1]}
parameters: {timeout: 0.5, seed: 1}
