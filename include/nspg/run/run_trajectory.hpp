#pragma once
/// \file run/run_trajectory.hpp
/// One repetition of a run as the trajectory a robot executes (Appendix A): q_start, each
/// found posture and the waypoints its transition's repair inserted, joined by cubic segments
/// (interpolatePostures) and sampled at a rate. Where a stance has no posture the trajectory
/// splits: a piece ends at the last posture before it and the next starts at the next found
/// posture, its clock continuing. trajectory.json and trajectory.csv (docs/result-format.md)
/// are written from it, atomically.

#include "nspg/io/run_result.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/trajectory/trajectory_pieces.hpp"

namespace nspg {

/// The trajectory of `repetition` (whose transitions the result must have: throws
/// nspg::Error otherwise, or for a repetition out of range).
RunTrajectory runTrajectory(const RobotModel& robot, const RunResult& result, int repetition = 0,
                            const TrajectoryOptions& options = {});

}  // namespace nspg
