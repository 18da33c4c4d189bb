# CENTAURO on its four wheels on flat ground (z = 0). The contact points are where
# homing_balanced puts the frames contact_1..4 (they hang on the ankles, 0.268 m below,
# and don't spin with the wheels), so a projection only has to lift the base by 0.79 m.
#   build/nspg project examples/centauro_wheels.yaml
#   build/nspg check examples/centauro_wheels.yaml
robot: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
  - {frame: contact_3, type: point, position: [-0.217, 0.355, 0.0], friction: 0.7}
  - {frame: contact_4, type: point, position: [-0.217, -0.355, 0.0], friction: 0.7}
