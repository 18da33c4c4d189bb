#pragma once
/// \file ik/joint_limits.hpp
/// JointLimitsConstraint (paper Eq. 12, its lower bound's sign corrected) with the joint
/// velocity limits, on one IK step Δq = q̇ dt:
///   max(q_lo − q, −q̇_max dt) ≤ Δq ≤ min(q_hi − q, q̇_max dt)
/// for every bounded one-degree-of-freedom joint; the root joint, continuous joints and
/// unbounded revolute joints get only the velocity bound (or none).

#include <Eigen/Core>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

class JointLimitsConstraint {
 public:
  explicit JointLimitsConstraint(const RobotModel& model);

  /// Bounds on Δq (size nv) at q for a step of dt seconds; `use_velocity_limits` false keeps
  /// only the position bounds.
  void compute(const RobotModel& model, const Eigen::VectorXd& q, double dt,
               bool use_velocity_limits);

  const Eigen::VectorXd& lower() const { return lb_; }
  const Eigen::VectorXd& upper() const { return ub_; }

  /// Clamps the bounded joints of q into their limits (in place); returns the largest
  /// violation found before clamping (0 when q was within limits).
  static double clampIntoLimits(const RobotModel& model, Eigen::VectorXd& q);

  /// Smallest distance to a limit over the bounded joints (negative when one is crossed);
  /// +∞ when no joint is bounded. `joint` receives the index in jointNames() of the worst.
  static double limitMargin(const RobotModel& model, const Eigen::VectorXd& q,
                            int* joint = nullptr);

 private:
  Eigen::VectorXd lb_, ub_;
};

}  // namespace nspg
