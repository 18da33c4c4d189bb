// The robot's collision geometries: prepared per model, placed per check.

#include "collision/robot_geometry.hpp"

#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/geometry.hpp>

#include "nspg/robot/pinocchio.hpp"

namespace nspg {

RobotGeometry::RobotGeometry(const CollisionModel::Impl& robot) : robot_(robot) {
  std::vector<std::shared_ptr<coal::CollisionGeometry>> sources;
  for (const auto& go : robot.geom.geometryObjects) sources.push_back(go.geometry);
  prepared_ = sharedPreparedGeometries(sources);
  world_.resize(prepared_.size());
  centres_.resize(prepared_.size());
  link_geoms_.resize(robot.collision_links.size());
  for (int g = 0; g < size(); ++g) link_geoms_[static_cast<std::size_t>(link(g))].push_back(g);
}

void RobotGeometry::place(const pinocchio::GeometryData& data) {
  for (std::size_t g = 0; g < prepared_.size(); ++g) {
    const auto& M = data.oMg[g];
    const PreparedGeometry& p = *prepared_[g];
    GeometryWorld& w = world_[g];
    w.tf = coal::Transform3s(M.rotation(), M.translation());
    w.obb.R = M.rotation();
    w.obb.c = M.act(p.box_center);
    w.obb.h = p.box_half;
    w.sphere = M.act(p.sphere_center);
    centres_[g] = w.sphere;
    const Eigen::Vector3d e = w.obb.R.cwiseAbs() * p.box_half;
    w.aabb_min = w.obb.c - e;
    w.aabb_max = w.obb.c + e;
  }
}

PlacedGeometry::PlacedGeometry(const Robot& robot, const Eigen::VectorXd& q)
    : data(robot),
      collision_data(robot.collision()),
      geometry(CollisionModelAccess::impl(robot.collision())) {
  const CollisionModel::Impl& rm = CollisionModelAccess::impl(robot.collision());
  auto& gd = CollisionModelAccess::impl(collision_data).geom_data;
  forwardKinematics(robot, data, q);
  pinocchio::updateFramePlacements(rm.model(), pinocchioData(data));
  pinocchio::updateGeometryPlacements(rm.model(), pinocchioData(data), rm.geom, gd);
  geometry.place(gd);
}

}  // namespace nspg
