#pragma once
/// \file planning/support_surface.hpp
/// Where a contact planner may place contacts (§6.2): planes with a region of world (x, y),
/// each made from a half-space or a box top of the environment, or given (for a scan, the
/// floor's plane). A contact at (x, y) stands on the highest surface whose region holds it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"

namespace nspg {

struct SupportSurface {
  std::string name;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< a point of the plane
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, out of the surface
  /// The region: the world x, y a contact on this surface may have (inclusive).
  Eigen::Vector2d min = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());

  /// The plane's point at (x, y), along the world z: z = p_z − (n_x (x − p_x) + n_y (y − p_y)) /
  /// n_z; none outside the region.
  std::optional<Eigen::Vector3d> pointAt(double x, double y) const;
};

/// The most a support may tilt: |n_z| ≥ cos(60°).
inline constexpr double kMinSupportNormalZ = 0.5;

/// A half-space's plane (unbounded region) or a box's top face (its region the face's x, y
/// extent; the box's z axis must be vertical). Throws nspg::Error naming the obstacle for a
/// mesh, a point cloud, a tilted box or a half-space steeper than 60°.
SupportSurface supportFromObstacle(const Obstacle& obstacle);

/// The index of the highest surface whose region holds (x, y), its point in `point`; -1 when
/// none does.
int supportAt(const std::vector<SupportSurface>& supports, double x, double y,
              Eigen::Vector3d* point = nullptr);

/// A contact frame's orientation on a support: z along the normal, x the heading `yaw`
/// (about world z) projected onto the plane.
Eigen::Quaterniond supportOrientation(const SupportSurface& support, double yaw);

}  // namespace nspg
