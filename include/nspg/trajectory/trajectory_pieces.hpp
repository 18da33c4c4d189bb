#pragma once
/// \file trajectory/trajectory_pieces.hpp
/// A trajectory in pieces, as a run gives it (run/run_trajectory.hpp makes it): where a stance
/// has no posture the trajectory splits, a piece ending at the last posture before it and the
/// next starting at the next found posture, its clock continuing.

#include <string>
#include <utility>
#include <vector>

#include "nspg/trajectory/trajectory.hpp"

namespace nspg {

/// A posture the trajectory passes through, and when.
struct TrajectoryKeyframe {
  double time = 0;    ///< s
  long posture = -1;  ///< index in RunResult::postures; −1: the start posture
  int waypoint = -1;  ///< index in the transition's waypoints into `posture`; −1: the posture
};

struct TrajectoryPiece {
  Trajectory trajectory;  ///< times continue from the previous piece's end
  std::vector<TrajectoryKeyframe> keyframes;
  /// [t0, t1] of the transitions found infeasible (kept in the trajectory, marked), s.
  std::vector<std::pair<double, double>> infeasible;
};

struct RunTrajectory {
  int repetition = 0;
  TrajectoryOptions options;
  /// m: the most any robot point moves between two samples (the transition check's
  /// resolution; 0: sampled at options.rate instead).
  double resolution = 0;
  std::vector<TrajectoryPiece> pieces;
  /// The robot's wheels' rolling joints (wheel.hpp): their angles in the trajectory are
  /// integrated along the rolls and differ from the postures' (unbounded joints).
  std::vector<std::string> rolling_joints;
  double duration() const;
};

}  // namespace nspg
