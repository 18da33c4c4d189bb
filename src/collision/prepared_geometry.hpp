#pragma once
// Private: a model geometry prepared for the checks (its exact hull, local box, bounding
// sphere and support mapping), built once per process and shared by every checker.

#include <coal/collision_object.h>
#include <coal/shape/convex.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace nspg {

struct PreparedGeometry {
  /// The exact hull of a hull's vertices (null: the model's shape is used as it is).
  std::shared_ptr<coal::ConvexBase> hull;
  /// The shape tested: `hull` when there is one, else the model's geometry.
  const coal::CollisionGeometry* geometry = nullptr;
  /// `geometry` as a convex shape for the boolean GJK (box, sphere, capsule, cylinder or
  /// hull); null: Coal's collision functions handle it.
  const coal::ShapeBase* convex = nullptr;
  Eigen::Vector3d box_center = Eigen::Vector3d::Zero();  ///< local AABB
  Eigen::Vector3d box_half = Eigen::Vector3d::Zero();
  Eigen::Vector3d sphere_center = Eigen::Vector3d::Zero();  ///< through the farthest point
  double sphere_radius = 0;
};

/// The prepared form of each of `geometries`, from the process-wide cache (one lock for the
/// whole list). An entry lives while its source geometry does; the result keeps it alive.
std::vector<std::shared_ptr<const PreparedGeometry>> sharedPreparedGeometries(
    const std::vector<std::shared_ptr<coal::CollisionGeometry>>& geometries);

}  // namespace nspg
