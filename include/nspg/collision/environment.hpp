#pragma once
/// \file collision/environment.hpp
/// The environment the robot must not collide with: named obstacles (boxes, half-spaces,
/// meshes) and point clouds turned into octrees (the paper's Lidar case, §6.2).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace nspg {

enum class ObstacleType { Box, HalfSpace, Mesh, PointCloud };

struct Obstacle {
  std::string name;
  ObstacleType type = ObstacleType::Box;
  /// World pose of the obstacle's frame (box: its centre; half-space: a point on its plane,
  /// z axis = outward normal, the solid is z ≤ 0 in that frame; mesh / cloud: the file's frame).
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< box: full edge lengths, m
  std::string file;                                 ///< mesh or point cloud file (absolute)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< mesh scale
  double resolution = 0.0;                          ///< point cloud: octree leaf size, m
  /// Point cloud: its points in the obstacle's frame (NaN-free). io/point_cloud.hpp reads them
  /// from `file` (the scenario and problem readers do); Environment::add takes them from here.
  std::vector<Eigen::Vector3d> points;
};

/// Owns the obstacles and their collision geometry (Coal shapes, BVHs, octrees). Loading a
/// file that can't be read, or is malformed, throws nspg::Error naming the file and what is
/// wrong with it. A point cloud becomes, in world coordinates, a coal::OcTree (an octomap
/// tree with one occupied leaf per cell of `resolution` holding a point, never pruned), a
/// flat copy of that tree for fast traversal, and its points grouped by cell (for the
/// contact exemption). Meshes are kept exact (a BVH of their triangles, not a hull).
class Environment {
 public:
  Environment();
  ~Environment();
  Environment(Environment&&) noexcept;
  Environment& operator=(Environment&&) noexcept;

  /// Adds an obstacle (geometry built now); names must be unique and non-empty. A point cloud's
  /// points are taken from `Obstacle::points` (obstacles() keeps them out: the geometry holds
  /// them).
  void add(const Obstacle& obstacle);

  const std::vector<Obstacle>& obstacles() const;
  int size() const;
  /// Number of points of a point-cloud obstacle as read from its file (NaN points skipped);
  /// 0 for other obstacles. Throws nspg::Error for an index out of range.
  std::size_t numPoints(int obstacle) const;

  /// A mesh obstacle's triangles as loaded (scale applied, in the obstacle's frame); empty for
  /// other obstacles. Throws nspg::Error for an index out of range.
  void meshTriangles(int obstacle, std::vector<Eigen::Vector3d>& vertices,
                     std::vector<Eigen::Vector3i>& triangles) const;
  /// A point-cloud obstacle's points as the checks hold them (world frame, grouped by octree
  /// cell, NaN points skipped); empty for other obstacles. Throws nspg::Error for an index out of
  /// range.
  const std::vector<Eigen::Vector3d>& cloudPoints(int obstacle) const;

  struct Impl;

 private:
  friend struct EnvironmentAccess;
  std::unique_ptr<Impl> impl_;
};

/// "TYPE obstacle 'NAME'", as errors name an obstacle.
std::string describeObstacle(const Obstacle& obstacle);

/// The one spelling of each obstacle type, as scenario and result files write it: `box`,
/// `halfspace`, `mesh`, `point_cloud`.
const char* toString(ObstacleType type);
/// The inverse of toString; throws nspg::Error naming the accepted spellings.
ObstacleType obstacleTypeFromString(const std::string& name);

}  // namespace nspg
