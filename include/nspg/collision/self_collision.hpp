#pragma once
/// \file self_collision.hpp
/// Self-collision queries on the links' collision geometry, over the checked pairs. Each call
/// prepares the geometry anew: in a loop, use CollisionChecker.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/collision/robot.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg {

/// The checked link pairs in collision at q (empty: self-collision free). With
/// `stop_at_first`, returns after the first one found.
std::vector<LinkPair> selfCollisions(const Robot& robot, RobotData& data, const Eigen::VectorXd& q,
                                     bool stop_at_first = false);

/// Do any geometries of links `a` and `b` intersect at q? Disabled pairs are tested too.
/// Throws nspg::Error when a link has no collision geometry.
bool linksInCollision(const Robot& robot, RobotData& data, const Eigen::VectorXd& q,
                      const std::string& a, const std::string& b);

/// True when no checked pair collides at q.
bool isSelfCollisionFree(const Robot& robot, RobotData& data, const Eigen::VectorXd& q);

}  // namespace nspg
