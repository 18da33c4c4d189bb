#pragma once
// Private: the robot's collision geometries as the checks see them: prepared once per model,
// placed in the world once per check from Pinocchio's geometry placements.

#include <coal/math/transform.h>

#include <Eigen/Core>
#include <memory>
#include <pinocchio/multibody/geometry.hpp>
#include <vector>

#include "collision/bounding_volumes.hpp"
#include "collision/collision_model_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/prepared_geometry.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg {

/// A robot geometry's placement and bounds in the world.
struct GeometryWorld {
  coal::Transform3s tf;
  Obb obb;
  Eigen::Vector3d sphere = Eigen::Vector3d::Zero();  ///< bounding-sphere centre
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero(), aabb_max = Eigen::Vector3d::Zero();
};

class RobotGeometry {
 public:
  explicit RobotGeometry(const CollisionModel::Impl& robot);

  /// World placements and bounds from the geometry placements in `data` (allocation-free).
  void place(const pinocchio::GeometryData& data);

  int size() const { return static_cast<int>(prepared_.size()); }
  const PreparedGeometry& prepared(int g) const { return *prepared_[static_cast<std::size_t>(g)]; }
  const GeometryWorld& world(int g) const { return world_[static_cast<std::size_t>(g)]; }
  /// World bounding-sphere centres, packed (world(g).sphere).
  const std::vector<Eigen::Vector3d>& centres() const { return centres_; }
  /// The collision link (index in RobotModel::collisionLinks()) of geometry g.
  int link(int g) const { return robot_.geom_link[static_cast<std::size_t>(g)]; }
  const std::vector<int>& linkGeometries(int link) const {
    return link_geoms_[static_cast<std::size_t>(link)];
  }
  const CollisionModel::Impl& robot() const { return robot_; }

 private:
  const CollisionModel::Impl& robot_;
  std::vector<std::shared_ptr<const PreparedGeometry>> prepared_;
  std::vector<GeometryWorld> world_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<std::vector<int>> link_geoms_;
};

/// A robot's geometry placed once at a posture, with workspaces of its own: what the one-off
/// analyses read (contact candidates, ball feet, frames' depths), not the checks.
struct PlacedGeometry {
  PlacedGeometry(const Robot& robot, const Eigen::VectorXd& q);
  RobotData data;  ///< the kinematics at q, frames placed
  CollisionData collision_data;
  RobotGeometry geometry;
  NarrowPhase narrow;
};

}  // namespace nspg
