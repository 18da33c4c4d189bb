#pragma once
/// \file run/trajectory_audit.hpp
/// A trajectory checked by forward kinematics alone, apart from the transition check's code:
/// what a robot playing the file would do. Between two keyframes a contact both keyframes'
/// stances hold where it is must stay there, and one they hold at two places (a wheel's roll)
/// on the straight line between them; every joint within its position limits; every finite
/// difference |Δq_k| / Δt within the joint's velocity limit and the base's twist within the
/// trajectory's base limits; and no frame origin moving more than the resolution between two
/// samples.

#include <string>

#include "nspg/io/run_result.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/trajectory/trajectory_pieces.hpp"

namespace nspg {

struct TrajectoryAudit {
  long samples = 0;
  double worst_drift = 0;      ///< m: a held contact's frame from where it is held
  std::string worst_drift_at;  ///< "piece p, t = … s, frame f"
  long drift_over = 0;         ///< samples with a held contact more than `max_drift` off
  double worst_limit = 0;      ///< beyond a joint's position limit (rad or m; 0: none)
  std::string worst_limit_at;
  /// The largest finite-difference speed over its limit (joints and the base; ≤ 1: within).
  double worst_velocity_ratio = 0;
  std::string worst_velocity_at;
  double worst_step = 0;  ///< m: the most a frame origin moved between two samples
};

/// The audit of `trajectory`, a repetition of `result` (its keyframes' stances: the postures'
/// and the waypoints'). Throws nspg::Error for a keyframe the result does not have.
TrajectoryAudit auditTrajectory(const RobotModel& robot, const RunResult& result,
                                const RunTrajectory& trajectory, double max_drift = 0.001);

}  // namespace nspg
