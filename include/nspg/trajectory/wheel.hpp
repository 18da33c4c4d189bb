#pragma once
/// \file wheel.hpp
/// Appendix A's wheels (Eqs. 24–25): a wheel whose contact moves by Δ (world) is first steered
/// so that it rolls along Δ, then rolled by α = d / r, d = ‖Δ‖ the Euclidean distance (the
/// paper's ‖·‖² is a misprint: α must scale with d) and r the wheel's radius. Readings: the
/// rolling direction of a wheel with axis a on ground of normal n is a × n (for α > 0);
/// φ = atan2(Δy, Δx) is compared with the wheel's current heading, not with the world's x axis
/// (the leg's yaw and the base's are in it); the steer is the smallest turn that aligns the
/// wheel with Δ or with −Δ (then it rolls backward, α < 0), within the steering joint's limits.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// A wheel read from the robot: a contact frame hanging below a revolute joint whose axis is
/// within 45° of the vertical at q (the steering joint; CENTAURO's `ankle_yaw_i`), beside an
/// unbounded revolute joint on the same link with an axis perpendicular to it (the rolling
/// joint, `j_wheel_i`): the same wheels at any q a leg can take.
struct WheelJoints {
  std::string contact_frame;
  std::string steering_joint, rolling_joint;
  int steering_q = -1, rolling_q = -1;  ///< their indices in q
  double radius = 0;                    ///< m: the contact point's distance from the rolling axis
};

/// The wheels among `stance`'s contacts at q (contacts that are not wheels are left out).
std::vector<WheelJoints> findWheels(const RobotModel& robot, const Stance& stance,
                                    const Eigen::VectorXd& q);

struct WheelMove {
  double steer = 0;      ///< the steering joint's angle to roll at (q[steering_q] + the turn)
  double turn = 0;       ///< rad, the steer's change from q
  double roll = 0;       ///< α = ±d / r, rad, the rolling joint's change
  double distance = 0;   ///< d = ‖Δ‖ on the ground, m
  bool feasible = true;  ///< false when no turn within the steering limits aligns the wheel
};

/// Eqs. 24–25 for `wheel` at q moving its contact from `from` to `to` (world positions).
WheelMove wheelMove(const RobotModel& robot, const WheelJoints& wheel, const Eigen::VectorXd& q,
                    const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace nspg
