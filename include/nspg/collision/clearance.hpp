#pragma once
/// \file collision/clearance.hpp
/// A posture's clearance: the signed distance to the nearest obstacle and between the closest
/// checked self-collision pair, the contacts' exempt pairs left out (CollisionChecker's
/// distances), within a range beyond which nothing is looked for.

#include <Eigen/Core>
#include <limits>
#include <string>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// m; infinite (and the names empty) when nothing is within the range.
struct Clearance {
  double environment = std::numeric_limits<double>::infinity();
  std::string environment_link, obstacle;
  double self = std::numeric_limits<double>::infinity();
  std::string self_pair;  ///< "link_a/link_b"
};

/// The clearance of q on `stance` within `range` m. `data` is a workspace of the checker's robot.
Clearance measureClearance(CollisionChecker& checker, RobotData& data, const Eigen::VectorXd& q,
                           const Stance& stance, double range);

/// Only the nearest obstacle's distance (no names, no self pairs): the transition samples'.
double environmentClearance(CollisionChecker& checker, const RobotData& data, const Stance& stance,
                            double range);

}  // namespace nspg
