# A witness of talos_low_shelf.yaml (found by the directed, seed 1 search, 20,000 iterations): `nspg check` passes it.
robot:
  name: talos
q: [-0.0310663547, -0.0249835923, 0.920644618, 0.0136157676, -0.0193340773, -0.000698865981, 0.999720119, 0.000697682313, 0.00475905047, -0.643510897, 1.37647769, -0.694280519, -0.0319830367, 0.000691854715, 0.00491386343, -0.65325567, 1.39714593, -0.70520395, -0.0321379582, 0, 0.006761, 0.25847, 0.173046, -0.0002, -0.525366, 0, 0, 0.1, 0, -0.25847, -0.173046, 0.0002, -0.525366, 0, 0, 0.1, 0, 0, 0]
stance:
  - {frame: right_sole_link, type: surface, position: [-0.00884695289, -0.0851827559, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
  - {frame: left_sole_link, type: surface, position: [-0.00884695289, 0.0848172441, -2.0229567e-06], quaternion: [0, 0, 0, 1], friction: 0.5, half_size: [0.092101492, 0.0552851409]}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.000399787878]}
  - {name: shelf, type: box, position: [0.0055025106, -0.000359977397, 1.61828431], size: [1.2, 1.2, 0.05]}
parameters: {timeout: 0.5, seed: 1}
