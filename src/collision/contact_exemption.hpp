#pragma once
// Private: the contact exemption (docs/collision.md). Boxes, half-spaces and meshes: a link
// and an obstacle that both touch an active contact point do not collide, unless (half-spaces)
// the link sinks below the contact's plane by more than the sink tolerance. Point clouds: the
// support region of each contact (the cells near its plane and under its footprint: the links on
// it projected onto the plane, grown by the band) is exempt for every link, and the region's
// underside (below the plane lowered by the sink tolerance) is solid.

#include <coal/shape/geometric_shapes.h>

#include <Eigen/Core>
#include <vector>

#include "collision/environment_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

class ContactExemption {
 public:
  ContactExemption(const Environment::Impl& environment, const RobotGeometry& robot,
                   NarrowPhase& narrow, const CollisionOptions& options, CollisionStats& stats);

  /// Before each check: the stance's contact points, and which obstacles touch them (cached
  /// while the contact positions and normals stay the same). The links' touch tests and the
  /// support regions are made afresh on the placements of this check. Throws nspg::Error for
  /// a non-finite contact position.
  void beginCheck(const Stance& stance);

  /// Box, half-space or mesh o: do the link and o both touch a contact point (for a
  /// half-space, one whose plane the link does not sink below by more than the sink
  /// tolerance)?
  bool pairExempt(int link, int o);

  /// The support regions of this check (computed once per check, on the first call): for
  /// each contact, the radius R along its surface.
  void prepareRegions();
  bool hasRegions() const { return !contacts_.empty(); }
  /// Does every cell (of side `cell`) the box [lo, hi] may hold lie in a support region?
  bool nodeExempt(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell) const;
  /// Is the cell [lo, hi] in a support region (exempt for every link)?
  bool cellExempt(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  /// Does geometry g reach the underside of a support region that cloud o supports (holds
  /// a cell of)? A wheel sunk into a scanned floor.
  bool sinksIntoCloud(int g, int o);

  /// The radius R of contact c's support region in this check (after prepareRegions).
  double regionRadius(int c) const { return radius_[static_cast<std::size_t>(c)]; }

 private:
  int nc() const { return static_cast<int>(contacts_.size()); }
  bool obstacleTouches(int o, const Eigen::Vector3d& p);
  bool linkTouches(int link, int c);
  bool linkWithin(int link, int c, double tol);
  /// Lowest point of the link's geometry along contact c's normal, above the contact's plane.
  double linkHeight(int link, int c);
  bool cellInRegion(const Eigen::Vector3d& centre, double cell, int c) const;
  bool cloudSupports(int o, int c);

  const Environment::Impl& env_;
  const RobotGeometry& robot_;
  NarrowPhase& narrow_;
  double eps_;   ///< ε_touch
  double band_;  ///< half-thickness of a support region about its plane (a cloud adds half a cell)
  double sink_;  ///< how far below a contact's plane a link may reach
  CollisionStats& stats_;
  coal::Sphere touch_sphere_;  ///< radius ε_touch, for Coal's collide
  coal::Sphere point_;         ///< a point, for the boolean GJK
  coal::Cylinder underside_;   ///< a support region's underside, resized per contact
  coal::Box rectangle_;        ///< a surface contact's rectangle (flat), for the boolean GJK
  coal::Box touch_box_;        ///< the rectangle grown by ε_touch, for Coal's collide

  bool stance_known_ = false;
  std::vector<Eigen::Vector3d> contacts_;
  std::vector<Eigen::Vector3d> normals_;    ///< z axes of the contact frames
  std::vector<Eigen::Matrix3d> rotations_;  ///< ^wR_c
  std::vector<Eigen::Vector2d> halves_;     ///< a surface contact's half-sizes; 0 for a point
  std::vector<char> obstacle_touches_;      ///< [obstacle * nc + contact]
  std::vector<signed char> link_touches_;   ///< [link * nc + contact]: -1 not yet computed
  bool regions_ready_ = false;
  std::vector<double> radius_;  ///< per contact: R, the region's reach along its surface
  /// Per contact: its footprint on its plane (contact-frame x, y), a convex polygon: the
  /// region is the footprint grown by the band.
  std::vector<std::vector<Eigen::Vector2d>> footprint_;
  std::vector<Eigen::Vector2d> points_;      ///< the footprint's points, before the hull
  std::vector<signed char> cloud_supports_;  ///< [obstacle * nc + contact]: -1 not yet known
};

}  // namespace nspg
