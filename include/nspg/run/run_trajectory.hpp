#pragma once
/// \file run/run_trajectory.hpp
/// One repetition of a run as the trajectory a robot executes (Appendix A): q_start, each
/// found posture and the waypoints its transition's repair inserted, joined by cubic segments
/// (interpolatePostures) and sampled at a rate. Where a stance has no posture the trajectory
/// splits: a piece ends at the last posture before it and the next starts at the next found
/// posture, its clock continuing. trajectory.json and trajectory.csv (docs/result-format.md)
/// are written from it, atomically.

#include <string>
#include <utility>
#include <vector>

#include "nspg/robot_model.hpp"
#include "nspg/run/run_result.hpp"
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
  std::vector<TrajectoryPiece> pieces;
  /// The robot's wheels' rolling joints (wheel.hpp): their angles in the trajectory are
  /// integrated along the rolls and differ from the postures' (unbounded joints).
  std::vector<std::string> rolling_joints;
  double duration() const;
};

/// The trajectory of `repetition` (whose transitions the result must have: throws
/// nspg::Error otherwise, or for a repetition out of range).
RunTrajectory runTrajectory(const RobotModel& robot, const RunResult& result, int repetition = 0,
                            const TrajectoryOptions& options = {});

/// trajectory.json's text: format_version, the robot, the rate, one name per q coordinate, and
/// per piece its times, q (Pinocchio's order), keyframes and infeasible intervals.
std::string trajectoryJson(const RobotModel& robot, const RunTrajectory& trajectory);
/// trajectory.csv's text: `t,piece,` then configurationNames(), one row per sample.
std::string trajectoryCsvText(const RobotModel& robot, const RunTrajectory& trajectory);

/// Writes DIR/trajectory.json and DIR/trajectory.csv, each whole or not at all.
void writeTrajectoryFiles(const RobotModel& robot, const RunTrajectory& trajectory,
                          const std::string& dir);

}  // namespace nspg
