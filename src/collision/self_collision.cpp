#include "nspg/collision/self_collision.hpp"

#include <pinocchio/algorithm/geometry.hpp>

#include <algorithm>

#include "collision/collision_detail.hpp"
#include "collision/collision_model_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "collision/self_pairs.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"

namespace nspg {

void updateGeometryPlacements(const CollisionModel::Impl& collision, pinocchio::Data& data,
                              pinocchio::GeometryData& geometry, const Eigen::VectorXd& q) {
  pinocchio::updateGeometryPlacements(collision.model(), data, collision.geom, geometry, q);
}

namespace {

/// The robot's geometries placed at q (forward kinematics into `data`), for a one-off query.
RobotGeometry placedGeometry(const Robot& robot, RobotData& data, const Eigen::VectorXd& q) {
  const auto& r = CollisionModelAccess::impl(robot.collision());
  CollisionData cdata(robot.collision());
  auto& gd = CollisionModelAccess::impl(cdata).geom_data;
  updateGeometryPlacements(r, pinocchioData(data), gd, q);
  RobotGeometry geometry(r);
  geometry.place(gd);
  return geometry;
}

}  // namespace

std::vector<LinkPair> selfCollisions(const Robot& robot, RobotData& data, const Eigen::VectorXd& q,
                                     bool stop_at_first) {
  validateConfiguration(robot, q, "self-collision query");
  const auto& r = CollisionModelAccess::impl(robot.collision());
  const RobotGeometry geometry = placedGeometry(robot, data, q);
  SelfCollisionPairs pairs(geometry, r.geom_pairs, static_cast<int>(r.pairs.size()));
  NarrowPhase narrow;
  std::size_t tests = 0;
  std::vector<LinkPair> out;
  if (stop_at_first) {
    if (pairs.collide(narrow, 0, SelfCollisionPairs::Mode::FirstHit, tests))
      out.push_back(r.pairs[static_cast<std::size_t>(pairs.firstHit())]);
    return out;
  }
  pairs.collide(narrow, 0, SelfCollisionPairs::Mode::AllPairs, tests);
  for (std::size_t lp = 0; lp < r.pairs.size(); ++lp)
    if (pairs.hits()[lp]) out.push_back(r.pairs[lp]);
  return out;
}

bool linksInCollision(const Robot& robot, RobotData& data, const Eigen::VectorXd& q,
                      const std::string& a, const std::string& b) {
  const auto& r = CollisionModelAccess::impl(robot.collision());
  auto index = [&](const std::string& link) {
    const auto it = std::find(r.collision_links.begin(), r.collision_links.end(), link);
    if (it == r.collision_links.end())
      throw Error("robot '" + robot.name() + "': link '" + link + "' has no collision geometry");
    return static_cast<int>(it - r.collision_links.begin());
  };
  const int la = index(a), lb = index(b);
  validateConfiguration(robot, q, "self-collision query");
  const RobotGeometry geometry = placedGeometry(robot, data, q);
  std::vector<GeometryPair> both;
  for (int ga : geometry.linkGeometries(la))
    for (int gb : geometry.linkGeometries(lb)) both.push_back({ga, gb, 0});
  SelfCollisionPairs pairs(geometry, both, 1);
  NarrowPhase narrow;
  std::size_t tests = 0;
  return pairs.collide(narrow, 0, SelfCollisionPairs::Mode::FirstHit, tests);
}

bool isSelfCollisionFree(const Robot& robot, RobotData& data, const Eigen::VectorXd& q) {
  return selfCollisions(robot, data, q, true).empty();
}

}  // namespace nspg
