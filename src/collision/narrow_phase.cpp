// The narrow phase: Coal's GJK as a boolean test on convex shapes, support points, Coal's
// collision and distance functions for the rest.

#include "collision/narrow_phase.hpp"

#include <coal/collision_func_matrix.h>
#include <coal/distance_func_matrix.h>

#include <algorithm>
#include <limits>
#include <utility>

#include "nspg/core/error.hpp"

namespace nspg {
namespace {

/// Shapes whose local AABB is finite and computed: GJK may start from their centres.
bool boundedShape(const coal::CollisionGeometry* g) {
  switch (g->getNodeType()) {
    case coal::GEOM_BOX:
    case coal::GEOM_SPHERE:
    case coal::GEOM_CAPSULE:
    case coal::GEOM_CONE:
    case coal::GEOM_CYLINDER:
    case coal::GEOM_CONVEX:
    case coal::GEOM_ELLIPSOID:
      return true;
    default:
      return false;
  }
}

const coal::CollisionFunctionMatrix& collisionTable() {
  static const coal::CollisionFunctionMatrix table;
  return table;
}

const coal::DistanceFunctionMatrix& distanceTable() {
  static const coal::DistanceFunctionMatrix table;
  return table;
}

}  // namespace

NarrowPhase::NarrowPhase()
    : gjk_(coal::GJK_DEFAULT_MAX_ITERATIONS, coal::GJK_DEFAULT_TOLERANCE),
      epa_(coal::EPA_DEFAULT_MAX_ITERATIONS, coal::EPA_DEFAULT_TOLERANCE) {
  request_.enable_contact = false;
  request_.num_max_contacts = 1;
  request_.distance_upper_bound = 0;  // a boolean query: stop at a separating plane
  distance_request_.enable_nearest_points = true;
  distance_request_.enable_signed_distance = true;
}

bool NarrowPhase::within(const coal::ShapeBase& a, const coal::Transform3s& ta,
                         const coal::ShapeBase& b, const coal::Transform3s& tb, double margin,
                         const Eigen::Vector3d& guess) {
  minkowski_.set<coal::details::SupportOptions::WithSweptSphere>(&a, &b, ta, tb);
  // No gjk_.reset(): its COAL_ASSERT on the tolerance allocates (an exception object built on
  // every call); evaluate() starts afresh, and the settings are the constructor's.
  gjk_.setDistanceEarlyBreak(margin);
  coal::Vec3s v = ta.getRotation().transpose() * guess;  // the difference in a's frame
  if (!(v.squaredNorm() > 1e-24)) v = coal::Vec3s::UnitX();
  switch (gjk_.evaluate(minkowski_, v)) {
    case coal::details::GJK::NoCollisionEarlyStopped:
      return false;
    case coal::details::GJK::NoCollision:
      return gjk_.distance <= margin;
    default:  // in collision, or undecided (conservative)
      return true;
  }
}

Eigen::Vector3d NarrowPhase::support(const coal::ShapeBase& s, const coal::Transform3s& ts,
                                     const Eigen::Vector3d& direction) {
  constexpr int kWith = coal::details::SupportOptions::WithSweptSphere;
  const coal::Vec3s d = ts.getRotation().transpose() * direction;
  coal::Vec3s p = coal::Vec3s::Zero();
  int hint = 0;
  switch (s.getNodeType()) {
    case coal::GEOM_BOX:
      coal::details::getShapeSupport<kWith>(static_cast<const coal::Box*>(&s), d, p, hint,
                                            support_data_);
      break;
    case coal::GEOM_SPHERE:
      coal::details::getShapeSupport<kWith>(static_cast<const coal::Sphere*>(&s), d, p, hint,
                                            support_data_);
      break;
    case coal::GEOM_CAPSULE:
      coal::details::getShapeSupport<kWith>(static_cast<const coal::Capsule*>(&s), d, p, hint,
                                            support_data_);
      break;
    case coal::GEOM_CYLINDER:
      coal::details::getShapeSupport<kWith>(static_cast<const coal::Cylinder*>(&s), d, p, hint,
                                            support_data_);
      break;
    case coal::GEOM_CONVEX:
      coal::details::getShapeSupport<kWith>(static_cast<const coal::ConvexBase*>(&s), d, p, hint,
                                            support_data_);
      break;
    default:
      throw Error("collision checker: no support function for this geometry type");
  }
  return ts.transform(p);
}

bool NarrowPhase::collide(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                          const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                          double margin) {
  if (a->getObjectType() == coal::OT_GEOM && b->getObjectType() == coal::OT_BVH)
    return collideOrdered(b, tb, a, ta, margin);
  return collideOrdered(a, ta, b, tb, margin);
}

bool NarrowPhase::convexDistance(const coal::ShapeBase& a, const coal::Transform3s& ta,
                                 const coal::ShapeBase& b, const coal::Transform3s& tb, double& d,
                                 Eigen::Vector3d& pa, Eigen::Vector3d& pb) {
  using coal::details::GJK;
  minkowski_.set<coal::details::SupportOptions::NoSweptSphere>(&a, &b, ta, tb);
  gjk_.setDistanceEarlyBreak(std::numeric_limits<double>::max());
  // Coal's bounding-volume guess: the boxes' centres, b's in a's frame.
  coal::Vec3s guess =
      a.aabb_local.center() - (minkowski_.oR1 * b.aabb_local.center() + minkowski_.ot1);
  if (!(guess.squaredNorm() > 1e-24)) guess = coal::Vec3s::UnitX();
  coal::Vec3s w0, w1, n;
  switch (gjk_.evaluate(minkowski_, guess)) {
    case GJK::NoCollision:
    case GJK::Failed:
    case GJK::CollisionWithPenetrationInformation:
      d = gjk_.distance;
      gjk_.getWitnessPointsAndNormal(minkowski_, w0, w1, n);
      break;
    case GJK::Collision:
      epa_.reset(coal::EPA_DEFAULT_MAX_ITERATIONS, coal::EPA_DEFAULT_TOLERANCE);
      epa_.evaluate(gjk_, -guess);
      if (epa_.status == coal::details::EPA::DidNotRun ||
          epa_.status == coal::details::EPA::FallBack)
        return false;
      d = std::min(0.0, -epa_.depth);
      epa_.getWitnessPointsAndNormal(minkowski_, w0, w1, n);
      break;
    default:
      return false;
  }
  // The witness points of Coal's extraction: about their midpoint, d apart along n (world).
  const coal::Vec3s mid = ta.transform(0.5 * (w0 + w1));
  n = ta.getRotation() * n;
  pa = mid - 0.5 * d * n;
  pb = mid + 0.5 * d * n;
  return true;
}

double NarrowPhase::distance(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                             const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                             Eigen::Vector3d& pa, Eigen::Vector3d& pb) {
  // A sphere against a cylinder is Coal's closed form (its depth is not EPA's).
  const auto na = a->getNodeType(), nb = b->getNodeType();
  const bool closed_form = (na == coal::GEOM_SPHERE && nb == coal::GEOM_CYLINDER) ||
                           (na == coal::GEOM_CYLINDER && nb == coal::GEOM_SPHERE);
  if (boundedShape(a) && boundedShape(b) && !closed_form) {
    double d = 0;
    if (convexDistance(*static_cast<const coal::ShapeBase*>(a), ta,
                       *static_cast<const coal::ShapeBase*>(b), tb, d, pa, pb))
      return d;
  }
  const bool swap = a->getObjectType() == coal::OT_GEOM && b->getObjectType() == coal::OT_BVH;
  const coal::CollisionGeometry* x = swap ? b : a;
  const coal::CollisionGeometry* y = swap ? a : b;
  const auto f = distanceTable().distance_matrix[x->getNodeType()][y->getNodeType()];
  if (!f) throw Error("collision checker: Coal has no distance between these geometry types");
  distance_request_.gjk_initial_guess = boundedShape(a) && boundedShape(b)
                                            ? coal::GJKInitialGuess::BoundingVolumeGuess
                                            : coal::GJKInitialGuess::DefaultGuess;
  distance_solver_.set(distance_request_);
  distance_solver_.support_func_cached_guess.setZero();
  distance_result_.clear();
  const double d = f(x, swap ? tb : ta, y, swap ? ta : tb, &distance_solver_, distance_request_,
                     distance_result_);
  pa = distance_result_.nearest_points[swap ? 1 : 0];
  pb = distance_result_.nearest_points[swap ? 0 : 1];
  return d;
}

bool NarrowPhase::collideOrdered(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                                 const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                                 double margin) {
  const auto f = collisionTable().collision_matrix[a->getNodeType()][b->getNodeType()];
  if (!f) throw Error("collision checker: Coal has no collision test between these geometry types");
  request_.security_margin = margin;
  request_.gjk_initial_guess = boundedShape(a) && boundedShape(b)
                                   ? coal::GJKInitialGuess::BoundingVolumeGuess
                                   : coal::GJKInitialGuess::DefaultGuess;
  solver_.set(request_);
  // The support hints are vertex indices of the previous pair's shapes: start afresh.
  solver_.support_func_cached_guess.setZero();
  result_.clear();
  return f(a, ta, b, tb, &solver_, request_, result_) > 0;
}

}  // namespace nspg
