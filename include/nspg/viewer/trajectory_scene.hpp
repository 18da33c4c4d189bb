#pragma once
/// \file viewer/trajectory_scene.hpp
/// A run's trajectory (run_trajectory.hpp) as the viewer plays it: its samples thinned out to
/// a rate and a budget of steps, every keyframe and each piece's ends kept, and the robot's
/// placements at each kept sample (the page interpolates between them).

#include <cstddef>
#include <vector>

#include "nspg/run/run_trajectory.hpp"
#include "nspg/viewer/scene_export.hpp"

namespace nspg::viewer {

struct TrajectorySceneOptions {
  double max_rate = 25.0;        ///< Hz: kept samples per second of trajectory, at most
  std::size_t max_steps = 1500;  ///< kept samples in all (the keyframes and ends are kept anyway)
  SceneOptions scene;            ///< frames and triangle budget (`substeps` unused)
};

/// A kept sample: trajectory.pieces[piece].trajectory.{times, q}[sample].
struct TrajectoryStep {
  int piece = 0;
  std::size_t sample = 0;
  double time = 0;  ///< s
};

/// The samples kept, in time order: in each piece its first and last sample and every
/// keyframe's, and between two of these samples spread evenly at a common rate, the lower of
/// `max_rate` and what keeps the total within `max_steps`. Throws nspg::Error for a rate ≤ 0 or
/// a keyframe that is not a sample of its piece.
std::vector<TrajectoryStep> decimateTrajectory(const RunTrajectory& trajectory, double max_rate,
                                               std::size_t max_steps);

struct TrajectoryScene {
  /// One step per kept sample, unconnected: robot.steps[i] = {i, 0}, robot.keyframe_steps[i] = i.
  RobotScene robot;
  std::vector<TrajectoryStep> steps;
  /// [piece][keyframe]: the keyframe's index in `steps`.
  std::vector<std::vector<int>> keyframe_steps;
};

/// The robot's geometry and its placements at the kept samples of `trajectory`.
TrajectoryScene exportTrajectoryScene(const Robot& robot, const RunTrajectory& trajectory,
                                      const TrajectorySceneOptions& options = {});

}  // namespace nspg::viewer
