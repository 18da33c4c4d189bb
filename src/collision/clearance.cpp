#include "nspg/collision/clearance.hpp"

#include <algorithm>

namespace nspg {

Clearance measureClearance(CollisionChecker& checker, RobotData& data, const Eigen::VectorXd& q,
                           const Stance& stance, double range) {
  Clearance c;
  const Robot& robot = checker.robot();
  forwardKinematics(robot, data, q);
  const auto& links = robot.collision().links();
  for (const auto& d : checker.distances(data, stance, range))
    if (d.distance < c.environment) {
      c.environment = d.distance;
      c.environment_link = links[static_cast<std::size_t>(d.link)];
      c.obstacle = checker.environment().obstacles()[static_cast<std::size_t>(d.obstacle)].name;
    }
  for (const auto& d : checker.selfDistances(data, range))
    if (d.distance < c.self) {
      c.self = d.distance;
      c.self_pair = links[static_cast<std::size_t>(d.first)] + "/" +
                    links[static_cast<std::size_t>(d.second)];
    }
  return c;
}

double environmentClearance(CollisionChecker& checker, const RobotData& data, const Stance& stance,
                            double range) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& d : checker.distances(data, stance, range)) best = std::min(best, d.distance);
  return best;
}

}  // namespace nspg
