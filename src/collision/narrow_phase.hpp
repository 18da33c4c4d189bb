#pragma once
// Private: the narrow phase. A boolean proximity test on convex shapes, by nspg's GJK
// (gjk.hpp) or Coal's (its GJK run directly, without the collision functions that allocate),
// and Coal's collision and distance functions for everything else.

#include <coal/collision_data.h>
#include <coal/narrowphase/gjk.h>
#include <coal/narrowphase/minkowski_difference.h>
#include <coal/narrowphase/narrowphase.h>

#include <Eigen/Core>

#include "collision/gjk.hpp"

namespace nspg {

/// Which GJK runs the boolean tests on convex shapes (internal: for the benchmark).
enum class NarrowPhaseEngine { Nspg, Coal };

/// A convex shape placed in the world, for both engines.
struct PlacedConvex {
  const gjk::Placed& placed;  ///< nspg's support mapping, R and t
  const coal::ShapeBase& shape;
};

class NarrowPhase {
 public:
  explicit NarrowPhase(NarrowPhaseEngine engine = NarrowPhaseEngine::Nspg);

  NarrowPhaseEngine engine() const { return engine_; }
  void setEngine(NarrowPhaseEngine engine) { engine_ = engine; }

  /// Are convex shapes a and b at most `margin` (≥ 0) apart? `guess`: a direction from b
  /// towards a (between their centres). Allocation-free.
  bool within(const PlacedConvex& a, const PlacedConvex& b, double margin,
              const Eigen::Vector3d& guess);

  /// Are a and b closer than `margin` (intersecting for 0)? Coal's collision functions, for
  /// meshes and shapes without a support mapping; Coal 3.0.3 allocates inside every call
  /// (its COAL_ASSERT builds an exception object even when the check passes).
  bool collide(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
               const coal::CollisionGeometry* b, const coal::Transform3s& tb, double margin);

  /// Signed distance between a and b and the closest points (world frame). Coal's.
  double distance(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                  const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                  Eigen::Vector3d& pa, Eigen::Vector3d& pb);

 private:
  bool coalWithin(const PlacedConvex& a, const PlacedConvex& b, double margin,
                  const Eigen::Vector3d& guess);
  bool collideOrdered(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                      const coal::CollisionGeometry* b, const coal::Transform3s& tb, double margin);

  NarrowPhaseEngine engine_;
  coal::details::MinkowskiDiff minkowski_;
  coal::details::GJK gjk_;
  coal::CollisionRequest request_;
  coal::CollisionResult result_;
  coal::GJKSolver solver_;
  coal::DistanceRequest distance_request_;
  coal::DistanceResult distance_result_;
  coal::GJKSolver distance_solver_;
};

}  // namespace nspg
