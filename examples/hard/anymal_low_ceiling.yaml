# anymal at 'standing' under a ceiling 8 cm below the top of its standing geometry: it must crouch.
# Made by bench_hard --make; a witness in anymal_low_ceiling.witness.yaml.
robot:
  name: anymal
  frames:
    LF_FOOT_ground: {parent: LF_FOOT, position: [-0.00911535893, 0.00309483592, -0.00621747736]}
    LH_FOOT_ground: {parent: LH_FOOT, position: [0.00911535893, 0.00309483592, -0.00621747736]}
    RF_FOOT_ground: {parent: RF_FOOT, position: [-0.00911535893, -0.00309483592, -0.00621747736]}
    RH_FOOT_ground: {parent: RH_FOOT, position: [0.00911535893, -0.00309483592, -0.00621747736]}
q: standing
stance:
  - {frame: LF_FOOT_ground, type: point, position: [0.363044249, 0.200790016, -0.00889725925], quaternion: [0, 0, 0.0154355284, 0.999880865], friction: 0.5}
  - {frame: LH_FOOT_ground, type: point, position: [-0.363044249, 0.200790016, -0.00889725925], quaternion: [-0, -0, -0.0154355284, 0.999880865], friction: 0.5}
  - {frame: RF_FOOT_ground, type: point, position: [0.363044249, -0.200790016, -0.00889725925], quaternion: [-0, -0, -0.0154355284, 0.999880865], friction: 0.5}
  - {frame: RH_FOOT_ground, type: point, position: [-0.363044249, -0.200790016, -0.00889725925], quaternion: [0, 0, 0.0154355284, 0.999880865], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.00889725925]}
  - {name: ceiling, type: box, position: [0, 0, 0.6492], size: [3, 3, 0.1]}
parameters: {timeout: 0.5, seed: 1}
