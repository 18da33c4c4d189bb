#include "nspg/self_collision.hpp"

#include <coal/collision.h>

#include <pinocchio/algorithm/geometry.hpp>
#include <pinocchio/collision/coal-pinocchio-conversions.hpp>

#include <algorithm>

#include "nspg/error.hpp"
#include "robot/collision_detail.hpp"
#include "robot/robot_model_impl.hpp"

namespace nspg {

void updateGeometryPlacements(const RobotModel::Impl& robot, RobotData::Impl& data,
                              const Eigen::VectorXd& q) {
  pinocchio::updateGeometryPlacements(robot.model, data.data, robot.geom, data.geom_data, q);
}

bool geometriesCollide(const RobotModel::Impl& robot, RobotData::Impl& data, int a, int b) {
  const auto& ga = robot.geom.geometryObjects[static_cast<std::size_t>(a)];
  const auto& gb = robot.geom.geometryObjects[static_cast<std::size_t>(b)];
  // Broad phase: disjoint bounding spheres, |c_a − c_b| > r_a + r_b, cannot collide.
  const auto& Ma = data.geom_data.oMg[static_cast<std::size_t>(a)];
  const auto& Mb = data.geom_data.oMg[static_cast<std::size_t>(b)];
  const Eigen::Vector3d ca = Ma.act(robot.geom_center[static_cast<std::size_t>(a)]);
  const Eigen::Vector3d cb = Mb.act(robot.geom_center[static_cast<std::size_t>(b)]);
  const double r = robot.geom_radius[static_cast<std::size_t>(a)] +
                   robot.geom_radius[static_cast<std::size_t>(b)];
  if ((ca - cb).squaredNorm() > r * r) return false;
  data.result.clear();
  return coal::collide(
             ga.geometry.get(),
             pinocchio::toCoalTransform3s(data.geom_data.oMg[static_cast<std::size_t>(a)]),
             gb.geometry.get(),
             pinocchio::toCoalTransform3s(data.geom_data.oMg[static_cast<std::size_t>(b)]),
             data.request, data.result) > 0;
}

bool linksCollide(const RobotModel::Impl& robot, RobotData::Impl& data, int la, int lb) {
  const int n = static_cast<int>(robot.geom_link.size());
  for (int a = 0; a < n; ++a) {
    if (robot.geom_link[a] != la) continue;
    for (int b = 0; b < n; ++b)
      if (robot.geom_link[b] == lb && geometriesCollide(robot, data, a, b)) return true;
  }
  return false;
}

std::vector<LinkPair> selfCollisions(const RobotModel& model, RobotData& data,
                                     const Eigen::VectorXd& q, bool stop_at_first) {
  const auto& r = model.impl();
  auto& d = data.impl();
  updateGeometryPlacements(r, d, q);
  std::vector<LinkPair> out;
  int last = -1;
  for (const auto& gp : r.geom_pairs) {
    if (gp.link_pair == last) continue;  // this link pair is already known to collide
    if (geometriesCollide(r, d, gp.first, gp.second)) {
      out.push_back(r.pairs[static_cast<std::size_t>(gp.link_pair)]);
      last = gp.link_pair;
      if (stop_at_first) break;
    }
  }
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
  updateGeometryPlacements(r, data.impl(), q);
  return linksCollide(r, data.impl(), la, lb);
}

bool isSelfCollisionFree(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  return selfCollisions(model, data, q, true).empty();
}

}  // namespace nspg
