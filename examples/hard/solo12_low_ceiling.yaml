# solo12 at 'standing' under a ceiling 8 cm below the top of its standing geometry: it must crouch.
# Made by bench_hard --make; a witness in solo12_low_ceiling.witness.yaml.
robot:
  name: solo12
  frames:
    FL_FOOT_ground: {parent: FL_FOOT, position: [-0.0114601001, -0.00200002052, -0.0111253851]}
    FR_FOOT_ground: {parent: FR_FOOT, position: [-0.0114801163, 0.00200000009, -0.0111448169]}
    HL_FOOT_ground: {parent: HL_FOOT, position: [0.0114801163, -0.00200000009, -0.0111448169]}
    HR_FOOT_ground: {parent: HR_FOOT, position: [0.0114601001, 0.00200002052, -0.0111253851]}
q: standing
stance:
  - {frame: FL_FOOT_ground, type: point, position: [0.194596534, 0.168514994, 0.00298301821], quaternion: [-0, -0, -0.0511938967, 0.998688733], friction: 0.5}
  - {frame: FR_FOOT_ground, type: point, position: [0.194596528, -0.168517799, 0.00298301821], quaternion: [0, 0, 0.0511938967, 0.998688733], friction: 0.5}
  - {frame: HL_FOOT_ground, type: point, position: [-0.194596528, 0.168517799, 0.00298301821], quaternion: [0, 0, 0.0511938967, 0.998688733], friction: 0.5}
  - {frame: HR_FOOT_ground, type: point, position: [-0.194596534, -0.168514994, 0.00298301821], quaternion: [-0, -0, -0.0511938967, 0.998688733], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, 0.00298301821]}
  - {name: ceiling, type: box, position: [-6.67870026e-09, 0, 0.236727182], size: [3, 3, 0.1]}
parameters: {timeout: 0.5, seed: 1}
