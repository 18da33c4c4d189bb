// A contact no posture can realize: its frame deep inside its link, on a floor (docs/robots.md,
// "Ball feet").

#include <cmath>
#include <cstdio>

#include "nspg/collision/collision_checker.hpp"

namespace nspg {

std::string sinkingContact(const Robot& robot, const Environment& environment,
                           const CollisionOptions& options, const Stance& stance) {
  for (std::size_t k = 0; k < stance.contacts.size(); ++k) {
    const Contact& c = stance.contacts[k];
    if (!robot.hasFrame(c.frame)) continue;
    const int f = robot.frameId(c.frame);
    const double depth = robot.frameDepth(f);
    if (contactBall(robot, f, c) != nullptr || !(depth > options.sink_tolerance)) continue;
    for (const Obstacle& o : environment.obstacles()) {
      if (o.type != ObstacleType::HalfSpace) continue;
      const Eigen::Vector3d n = o.pose.linear().col(2);
      if (std::abs(n.dot(c.position - o.pose.translation())) > options.touch_tolerance) continue;
      char mm[96];
      std::snprintf(mm, sizeof mm, "%.1f mm inside link '%s''s collision geometry", 1e3 * depth,
                    robot.frameLink(f).c_str());
      char tol[32];
      std::snprintf(tol, sizeof tol, "%.1f mm", 1e3 * options.sink_tolerance);
      return "contact " + std::to_string(k) + " (frame '" + c.frame +
             "') can't be realized: " + "its frame lies " + mm +
             ", so in every posture the link reaches that far below " +
             "the contact's plane, where half-space '" + o.name + "' lets a link sink " + tol +
             "; give a frame on the link's surface (the robot mapping's frames:, `nspg robot "
             "info` prints one for a foot) or, for a ball foot, ball_feet: {" +
             c.frame + ": RADIUS} (docs/robots.md)";
    }
  }
  return "";
}

}  // namespace nspg
