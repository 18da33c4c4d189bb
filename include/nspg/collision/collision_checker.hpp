#pragma once
/// \file collision/collision_checker.hpp
/// Self-collisions and collisions with the environment on the links' convex hulls, with the
/// colliding kinematic chains of the paper (§5.2.1).
///
/// Contact exemption (DESIGN.md Conventions): a link and an obstacle that both touch an active
/// contact point (each within ε_touch of it) are not a collision — CENTAURO's wheel on the
/// floor under contact_i, a sole on its step. For a point cloud only its points within the
/// link's bounding radius of the contact point are exempt for that link. Every other pair is
/// checked.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/kinematics.hpp"
#include "nspg/robot_model.hpp"
#include "nspg/stance.hpp"

namespace nspg {

struct CollisionOptions {
  double touch_tolerance = 0.01;  ///< ε_touch, m
  double security_margin = 0.0;   ///< m: pairs closer than this count as colliding
  bool check_self = true;
  bool check_environment = true;
};

/// A pair in collision: two link names (self) or a link and an obstacle name.
struct CollidingPair {
  std::string first;   ///< a link
  std::string second;  ///< a link or an obstacle
  bool self = true;
};

struct CollisionReport {
  bool free = true;
  std::vector<CollidingPair> pairs;
  /// Indices in RobotModel::chains() of the chains whose links collide (§5.2.1).
  std::vector<int> chains;
  /// A colliding link belongs to no chain (the base link).
  bool base_colliding = false;
};

struct LinkObstacleDistance {
  int link = -1;              ///< index in RobotModel::collisionLinks()
  int obstacle = -1;          ///< index in Environment::obstacles()
  double distance = 0.0;      ///< m, negative when penetrating
  Eigen::Vector3d on_link;    ///< closest points, world frame
  Eigen::Vector3d on_obstacle;
};

class CollisionChecker {
 public:
  CollisionChecker(const RobotModel& robot, const Environment& environment,
                   const CollisionOptions& options = {});
  ~CollisionChecker();

  /// Is q free of collisions, the stance's contact points exempt as above? Stops at the first
  /// collision when `report` is null; otherwise fills it with every colliding pair and chain.
  /// No allocation when `report` is null.
  bool isFree(const Eigen::VectorXd& q, const Stance& stance, CollisionReport* report = nullptr);

  /// Distances between every collision link and every obstacle closer than `max_distance`
  /// at q (the exempt pairs left out), for collision-avoidance constraints.
  const std::vector<LinkObstacleDistance>& distances(const Eigen::VectorXd& q, const Stance& stance,
                                                     double max_distance);

  const CollisionOptions& options() const;
  const RobotModel& robot() const;
  const Environment& environment() const;

  /// The chain a link belongs to (index in robot.chains()), -1 for none.
  int chainOfLink(int link) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
