#pragma once
// Private: the narrow phase, Coal's: a boolean proximity test on convex shapes by its GJK run
// directly (allocation-free, unlike its collision functions), support points, and its
// collision and distance functions for everything else.

#include <coal/collision_data.h>
#include <coal/narrowphase/gjk.h>
#include <coal/narrowphase/minkowski_difference.h>
#include <coal/narrowphase/narrowphase.h>

#include <Eigen/Core>

namespace nspg {

class NarrowPhase {
 public:
  NarrowPhase();

  /// Are convex shapes a and b at most `margin` (≥ 0) apart? `guess`: a direction from b
  /// towards a in the world (between their centres). Allocation-free once the largest hull
  /// has been seen.
  bool within(const coal::ShapeBase& a, const coal::Transform3s& ta, const coal::ShapeBase& b,
              const coal::Transform3s& tb, double margin, const Eigen::Vector3d& guess);

  /// The point of convex shape s (box, sphere, capsule, cylinder or hull) farthest along
  /// `direction`, world frame. Allocation-free as within().
  Eigen::Vector3d support(const coal::ShapeBase& s, const coal::Transform3s& ts,
                          const Eigen::Vector3d& direction);

  /// Are a and b closer than `margin` (intersecting for 0)? Coal's collision functions, for
  /// meshes and shapes that are not convex shapes; Coal 3.0.3 allocates inside every call
  /// (its COAL_ASSERT builds an exception object even when the check passes).
  bool collide(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
               const coal::CollisionGeometry* b, const coal::Transform3s& tb, double margin);

  /// Signed distance between a and b and the closest points (world frame). Two convex shapes
  /// (boxes, spheres, capsules, cones, cylinders, hulls, ellipsoids; a sphere and a cylinder
  /// excepted) go through Coal's GJK and EPA directly, as Coal's distance does (its steps and
  /// witness points), without its per-call reset, which allocates (Coal 3.0.3's COAL_ASSERT
  /// builds an exception object on every call); the rest through Coal's distance functions.
  double distance(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                  const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                  Eigen::Vector3d& pa, Eigen::Vector3d& pb);

 private:
  /// distance() of two convex shapes; false when GJK gave no answer (Coal's path then).
  bool convexDistance(const coal::ShapeBase& a, const coal::Transform3s& ta,
                      const coal::ShapeBase& b, const coal::Transform3s& tb, double& d,
                      Eigen::Vector3d& pa, Eigen::Vector3d& pb);

  bool collideOrdered(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                      const coal::CollisionGeometry* b, const coal::Transform3s& tb, double margin);

  coal::details::MinkowskiDiff minkowski_;
  coal::details::GJK gjk_;
  coal::details::EPA epa_;
  coal::details::ShapeSupportData support_data_;
  coal::CollisionRequest request_;
  coal::CollisionResult result_;
  coal::GJKSolver solver_;
  coal::DistanceRequest distance_request_;
  coal::DistanceResult distance_result_;
  coal::GJKSolver distance_solver_;
};

}  // namespace nspg
