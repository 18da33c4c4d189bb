#include "nspg/run/start_placement.hpp"

#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg {

StartPlacement placeStart(const Robot& robot, const Environment* environment, const Stance& first,
                          const Eigen::VectorXd& q_start, const PostureCheckOptions& check) {
  validateConfiguration(robot, q_start, "the start posture");
  IKOptions o;
  o.settle_postural = false;  // the start is the reference: only the contacts need meeting
  o.max_iterations = 200;
  o.eps_position = 1e-6;
  o.eps_orientation = 1e-5;
  HierarchicalIK ik(robot, o);
  StartPlacement out;
  out.q = first.contacts.empty() ? q_start : ik.solve(first, q_start, q_start).q;
  PostureChecker checker(robot, environment, check);
  const PostureCheck c = checker.check(first, first, out.q);
  out.feasible = c.feasible;
  out.reasons = c.reasons;
  out.worst_position = c.worst_position;
  Eigen::VectorXd d;
  difference(robot, q_start, out.q, d);
  out.moved = d.size() ? d.lpNorm<Eigen::Infinity>() : 0.0;
  return out;
}

}  // namespace nspg
