#include "nspg/posture_check.hpp"

#include <sstream>

#include "nspg/ik/joint_limits.hpp"

namespace nspg {

PostureCheck checkPosture(const RobotModel& robot, const Environment* environment,
                          const Stance& stance, const Stance& stability_stance,
                          const Eigen::VectorXd& q, const PostureCheckOptions& options) {
  PostureCheck c;
  std::ostringstream why;

  IKOptions io;
  io.eps_position = options.eps_position;
  io.eps_orientation = options.eps_orientation;
  HierarchicalIK ik(robot, io);
  const IKResult& r = ik.evaluate(stance, q);
  c.contacts = r.residuals;
  c.worst_position = r.worst_position;
  c.worst_orientation = r.worst_orientation;
  c.contacts_met = r.contacts_met;
  if (!c.contacts_met)
    why << "contacts not met (worst " << r.worst_position << " m, " << r.worst_orientation
        << " rad); ";

  int joint = -1;
  c.joint_limit_margin = JointLimitsConstraint::limitMargin(robot, q, &joint);
  c.joint_limits_ok = c.joint_limit_margin >= 0;
  if (joint >= 0) c.worst_joint = robot.jointNames()[static_cast<std::size_t>(joint)];
  if (!c.joint_limits_ok) why << "joint '" << c.worst_joint << "' beyond its limits; ";

  RobotData data(robot);
  c.com = centerOfMass(robot, data, q);
  CentroidalStatics statics(robot.mass(), options.statics);
  c.statics = statics.solve(stability_stance, c.com);
  if (!c.statics.stable) why << "not statically stable: " << c.statics.reason << "; ";

  static const Environment empty;
  CollisionChecker checker(robot, environment ? *environment : empty, options.collision);
  c.collision_free = checker.isFree(q, stance, &c.collisions);
  if (!c.collision_free) {
    why << "in collision:";
    for (const auto& p : c.collisions.pairs) why << " " << p.first << "-" << p.second;
    why << "; ";
  }

  c.feasible = c.contacts_met && c.joint_limits_ok && c.statics.stable && c.collision_free;
  c.reasons = why.str();
  if (c.reasons.size() >= 2) c.reasons.resize(c.reasons.size() - 2);
  return c;
}

}  // namespace nspg
