# A witness of centauro_wheels_in_corridor.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: centauro
q: [-0.188118524, 0.000888905023, 0.0175479224, 6.87450081e-13, 7.7187201e-11, 8.55590838e-05, 0.999999996, 0.0117794282, -1.22389919, -1.20229812, 0.0216010657, 0.6, 0, -0.00494011868, 1.22385185, 1.19935357, -0.0244982864, -0.6, 0, 1.47420523, 0.937273707, 1.83708512, 0.899811413, -1.3, 0, -1.4752544, -0.942193, -1.83437439, -0.892181385, 1.3, 0, 0.0212504711, 0.341878421, 0.0464694242, 0.193568697, -2.28605252, 0.0319922139, -0.72842872, 0.353063117, -0.0517639487, -0.193689988, -2.24591026, -0.0993828127, -0.774876833, 0, 0]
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
