#pragma once
// Private: the contact exemption (docs/collision.md): a link and an obstacle that both touch
// an active contact point do not collide; for a point cloud, the cells within a ball about a
// shared contact point are exempt for that link.

#include <coal/shape/geometric_shapes.h>

#include <Eigen/Core>
#include <vector>

#include "collision/environment_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/stance.hpp"

namespace nspg {

class ContactExemption {
 public:
  ContactExemption(const Environment::Impl& environment, const RobotGeometry& robot,
                   NarrowPhase& narrow, double touch_tolerance, CollisionStats& stats);

  /// Before each check: the stance's contact points, and which obstacles touch them (cached
  /// while the contact positions and normals stay the same). The links' touch tests are
  /// made afresh on the placements of this check. Throws nspg::Error for a non-finite
  /// contact position.
  void beginCheck(const Stance& stance);

  /// Do the link and obstacle o both touch a contact point?
  bool pairExempt(int link, int o);

  /// The exemption balls of the link against cloud o (the contacts both touch), for
  /// insideBall and cellExempt until the next call.
  void collectBalls(int link, int o);
  bool hasBalls() const { return !balls_.empty(); }
  /// Does the box [lo, hi] lie inside one of the balls (all its points exempt)?
  bool insideBall(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  /// Are all of the cell's points within one of the balls?
  bool cellExempt(const ObstacleGeometry& og, const CloudCell& cell, const Eigen::Vector3d& lo,
                  const Eigen::Vector3d& hi) const;

 private:
  int nc() const { return static_cast<int>(contacts_.size()); }
  bool obstacleTouches(int o, const Eigen::Vector3d& p);
  bool linkTouches(int link, int c);

  const Environment::Impl& env_;
  const RobotGeometry& robot_;
  NarrowPhase& narrow_;
  double eps_;
  CollisionStats& stats_;
  coal::Sphere touch_sphere_;  ///< radius ε_touch, for Coal's collide
  coal::Sphere point_;         ///< a point, for the boolean GJK

  bool stance_known_ = false;
  std::vector<Eigen::Vector3d> contacts_;
  std::vector<Eigen::Vector3d> normals_;   ///< z axes of the contact frames
  std::vector<char> obstacle_touches_;     ///< [obstacle * nc + contact]
  std::vector<signed char> link_touches_;  ///< [link * nc + contact]: -1 not yet computed
  std::vector<int> balls_;
  double ball_radius_ = 0;
};

}  // namespace nspg
