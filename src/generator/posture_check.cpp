#include "nspg/generator/posture_check.hpp"

#include "generator/empty_environment.hpp"

#include <limits>
#include <sstream>

#include "nspg/ik/joint_limits.hpp"

namespace nspg {

struct PostureChecker::Impl {
  Impl(const Robot& r, const Environment* e, const PostureCheckOptions& o)
      : robot(r),
        options(o),
        ik(r, ikOptions(o)),
        data(r),
        statics(r.mass(), o.statics),
        checker(r, e ? *e : emptyEnvironment(), o.collision) {}

  static IKOptions ikOptions(const PostureCheckOptions& o) {
    IKOptions io;
    io.eps_position = o.eps_position;
    io.eps_orientation = o.eps_orientation;
    return io;
  }

  const Robot& robot;
  PostureCheckOptions options;
  HierarchicalIK ik;
  RobotData data;
  CentroidalStatics statics;
  CollisionChecker checker;
};

PostureChecker::PostureChecker(const Robot& robot, const Environment* environment,
                               const PostureCheckOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, options)) {}

PostureChecker::~PostureChecker() = default;

PostureCheck PostureChecker::check(const Stance& stance, const Stance& stability_stance,
                                   const Eigen::VectorXd& q, const Stance* exemption_stance) {
  Impl& s = *impl_;
  PostureCheck c;
  std::ostringstream why;
  if (q.size() != s.robot.nq() || !q.allFinite()) {
    c.reasons = q.size() != s.robot.nq()
                    ? "q has " + std::to_string(q.size()) +
                          " entries, the robot nq = " + std::to_string(s.robot.nq())
                    : "q has a non-finite entry";
    c.worst_position = c.worst_orientation = std::numeric_limits<double>::infinity();
    c.statics.force_residual = c.statics.moment_residual = std::numeric_limits<double>::infinity();
    return c;
  }

  const IKResult& r = s.ik.evaluate(stance, q);
  c.contacts = r.residuals;
  c.worst_position = r.worst_position;
  c.worst_orientation = r.worst_orientation;
  c.contacts_met = r.contacts_met;
  if (!c.contacts_met)
    why << "contacts not met (worst " << r.worst_position << " m, " << r.worst_orientation
        << " rad); ";

  int joint = -1;
  c.joint_limit_margin = JointLimitsConstraint::limitMargin(s.robot, q, &joint);
  c.joint_limits_ok = c.joint_limit_margin >= 0;
  if (joint >= 0) c.worst_joint = s.robot.jointNames()[static_cast<std::size_t>(joint)];
  if (!c.joint_limits_ok) why << "joint '" << c.worst_joint << "' beyond its limits; ";

  c.com = centerOfMass(s.robot, s.data, q);
  // The IK's data holds the joint Jacobians at q (evaluate): the joint torques come from it.
  c.statics = s.statics.solve(stability_stance, c.com, s.robot, s.ik.data(), q);
  if (c.statics.torques_computed) {
    c.torque_ratio = c.statics.worst_torque_ratio;
    if (c.statics.worst_torque_joint >= 0)
      c.torque_joint = s.robot.jointNames()[static_cast<std::size_t>(c.statics.worst_torque_joint)];
  }
  if (!c.statics.stable) why << "not statically stable: " << c.statics.reason << "; ";

  c.collision_free =
      s.checker.isFree(q, exemption_stance ? *exemption_stance : stance, &c.collisions);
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

PostureCheck checkPosture(const Robot& robot, const Environment* environment, const Stance& stance,
                          const Stance& stability_stance, const Eigen::VectorXd& q,
                          const PostureCheckOptions& options) {
  return PostureChecker(robot, environment, options).check(stance, stability_stance, q);
}

}  // namespace nspg
