#pragma once
/// \file trajectory.hpp
/// A sequence of postures as a trajectory in time (Appendix A): consecutive postures joined
/// by CubicSegments of their smallest duration (× a factor), sampled at a rate, and written as
/// CSV with one named column per q coordinate.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

struct TrajectoryOptions {
  double rate = 100.0;           ///< Hz, samples per second
  double duration_factor = 1.0;  ///< ≥ 1: each segment's smallest duration times this
  /// The floating base's speed limits (the URDF gives it none): a segment lasts at least
  /// 1.5 ‖Δp‖ / v̄ and 1.5 ‖Δθ‖ / ω̄ (Δ the base's SE(3) twist), so that a base moved while the
  /// joints barely change is not a jump.
  double base_linear_velocity = 0.5;   ///< m/s
  double base_angular_velocity = 1.0;  ///< rad/s
};

struct Trajectory {
  std::vector<double> times;          ///< s, increasing
  std::vector<Eigen::VectorXd> q;     ///< Pinocchio's order, one per time
  std::vector<double> posture_times;  ///< s: when each posture is reached (a sample each)
};

/// The duration interpolatePostures gives the segment from q0 to q1: the smallest within the
/// joints' velocity limits and the base's, times the factor.
double segmentDuration(const RobotModel& robot, const Eigen::VectorXd& q0,
                       const Eigen::VectorXd& q1, const TrajectoryOptions& options = {});

/// The least time between two consecutive samples q0, q1 that keeps each joint's finite
/// difference |Δq_k| / Δt within its velocity limit v̄_k and the base's twist within the
/// options' limits, times the factor (0 when q1 = q0).
double sampleInterval(const RobotModel& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                      const TrajectoryOptions& options = {});

/// postures[0] at t = 0, then each next one after its segment; samples every 1/rate s within a
/// segment and at every segment's end. Throws nspg::Error for a rate or factor out of range or
/// a posture of the wrong size.
Trajectory interpolatePostures(const RobotModel& robot,
                               const std::vector<Eigen::VectorXd>& postures,
                               const TrajectoryOptions& options = {});

/// One name per q coordinate: a free-flyer root as base_x base_y base_z base_qx base_qy base_qz
/// base_qw, then one per joint coordinate in q order (`<joint>_cos`, `<joint>_sin` for a
/// joint with a (cos, sin) pair, `<joint>_<k>` for other multi-coordinate joints).
std::vector<std::string> configurationNames(const RobotModel& robot);

}  // namespace nspg
