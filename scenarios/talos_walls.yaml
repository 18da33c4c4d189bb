# A humanoid walk between walls as a user has it (issue "One default search"): Talos from its
# SRDF posture, not folded, into the paper's 0.7 m corridor.
name: talos_walls
description: >-
  Talos walks from its SRDF posture half_sitting (arms hanging, nothing folded or turned
  offline) into the 0.7 m x 1.8 m corridor of the paper's section 6.2 (walls x from -1 to 4)
  with the walk generator: feet 0.17 m apart, 0.2 m steps, the point between the feet from
  x = -1.5 (in front of the corridor) to x = 1.0; 29 stances. Its half_sitting shoulders are
  wider than the corridor, so the search must turn or fold the upper body at the entrance on
  its own. Default parameters. Measured (benchmarks.md, "One default search", seeds 1-10,
  T = 0.5 s, a loaded machine): the paper's strategy finds 68 of 290 postures (it stalls at the
  entrance), the hybrid default 218, the directed one 226; with 20,000 iterations per call and
  no T the hybrid finds 28 of 29 for seed 1.
robot: talos
start: {posture: half_sitting, base_position: [-1.5, 0.0, 1.02]}
environment:
  - {name: floor, type: halfspace}
  - {name: wall_left, type: box, position: [1.5, 0.45, 0.9], size: [5.0, 0.2, 1.8]}
  - {name: wall_right, type: box, position: [1.5, -0.45, 0.9], size: [5.0, 0.2, 1.8]}
stances:
  - walk:
      left: {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[-1.5, 0.0, 0.0], [1.0, 0.0, 0.0]]
      step_length: 0.2
      step_width: 0.17
      first: left
      include_start: true
parameters: {timeout: 0.5}
seed: 1
repetitions: 1
