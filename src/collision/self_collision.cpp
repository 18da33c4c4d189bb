#include "nspg/collision/self_collision.hpp"

#include <pinocchio/algorithm/geometry.hpp>

#include <algorithm>

#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "collision/self_pairs.hpp"
#include "nspg/core/error.hpp"
#include "robot/collision_detail.hpp"
#include "robot/robot_model_impl.hpp"

namespace nspg {

void updateGeometryPlacements(const RobotModel::Impl& robot, RobotData::Impl& data,
                              const Eigen::VectorXd& q) {
  pinocchio::updateGeometryPlacements(robot.model, data.data, robot.geom, data.geom_data, q);
}

std::vector<LinkPair> selfCollisions(const RobotModel& model, RobotData& data,
                                     const Eigen::VectorXd& q, bool stop_at_first) {
  validateConfiguration(model, q, "self-collision query");
  const auto& r = model.impl();
  auto& d = data.impl();
  updateGeometryPlacements(r, d, q);
  RobotGeometry geometry(r);
  geometry.place(d.geom_data);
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

bool linksInCollision(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                      const std::string& a, const std::string& b) {
  const auto& r = model.impl();
  auto index = [&](const std::string& link) {
    const auto it = std::find(r.collision_links.begin(), r.collision_links.end(), link);
    if (it == r.collision_links.end())
      throw Error("robot '" + r.name + "': link '" + link + "' has no collision geometry");
    return static_cast<int>(it - r.collision_links.begin());
  };
  const int la = index(a), lb = index(b);
  validateConfiguration(model, q, "self-collision query");
  updateGeometryPlacements(r, data.impl(), q);
  RobotGeometry geometry(r);
  geometry.place(data.impl().geom_data);
  std::vector<GeometryPair> both;
  for (int ga : geometry.linkGeometries(la))
    for (int gb : geometry.linkGeometries(lb)) both.push_back({ga, gb, 0});
  SelfCollisionPairs pairs(geometry, both, 1);
  NarrowPhase narrow;
  std::size_t tests = 0;
  return pairs.collide(narrow, 0, SelfCollisionPairs::Mode::FirstHit, tests);
}

bool isSelfCollisionFree(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  return selfCollisions(model, data, q, true).empty();
}

}  // namespace nspg
