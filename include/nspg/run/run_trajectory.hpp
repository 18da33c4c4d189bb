#pragma once
/// \file run/run_trajectory.hpp
/// One repetition of a run as the trajectory a robot executes (Appendix A): q_start, each
/// found posture and the waypoints its transition's repair inserted, joined by cubic segments
/// and written at the samples the transition check took (TransitionChecker::samples: no robot
/// point moves more than the check's resolution between two, the held contacts projected),
/// timed by the cubic and stretched where a sample would exceed a velocity limit. Where a
/// stance has no posture the trajectory splits: a piece ends at the last posture before it and
/// the next starts at the next found posture, its clock continuing. trajectory.json and
/// trajectory.csv (docs/result-format.md) are written from it, atomically.

#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/trajectory/trajectory_pieces.hpp"

namespace nspg {

/// The trajectory of `repetition` (whose transitions the result must have: throws
/// nspg::Error otherwise, or for a repetition out of range), at the result's transition
/// resolution; `options.rate` is not used (the samples are the check's). Once `cancel` is
/// cancelled it throws nspg::Cancelled.
RunTrajectory runTrajectory(const Robot& robot, const RunResult& result, int repetition = 0,
                            const TrajectoryOptions& options = {},
                            const CancellationToken* cancel = nullptr);

}  // namespace nspg
