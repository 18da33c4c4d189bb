#include "nspg/trajectory/transition_repair.hpp"

namespace nspg {

TransitionRepair::TransitionRepair(TransitionChecker& checker, PostureGenerator& generator,
                                   const TransitionRepairOptions& options)
    : checker_(checker), generator_(generator), options_(options) {}

bool TransitionRepair::segment(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
                               const Stance& sb, int depth, RepairedTransition& out) {
  const RobotModel& robot = generator_.robot();
  const CubicSegment seg(robot, a, b, minimumCubicDuration(robot, a, b, options_.duration_factor));
  TransitionCheck c = checker_.check(seg, sa, sb);
  if (c.feasible) {
    out.checks.push_back(std::move(c));
    out.q.push_back(b);
    out.stances.push_back(sb);
    return true;
  }
  const Stance common = commonStance(sa, sb);
  const bool lift = common.size() == sb.size() && sb.size() < sa.size();
  if (lift && depth == 0) {
    // the lift-off posture: on σ_from, stable on σ_to
    const PostureResult off = generator_.generate(sa, a, &sb);
    if (off.success) {
      ++out.inserted;
      return segment(a, sa, off.q, sa, depth + 1, out) && segment(off.q, sa, b, sb, depth + 1, out);
    }
  }
  if (depth < options_.max_depth && !common.contacts.empty()) {
    Eigen::VectorXd mid;
    seg.configuration(0.5 * seg.duration(), mid);
    const PostureResult m = generator_.generate(common, mid, &common);
    if (m.success) {
      ++out.inserted;
      return segment(a, sa, m.q, common, depth + 1, out) &&
             segment(m.q, common, b, sb, depth + 1, out);
    }
  }
  out.reason = "the segment to posture " + std::to_string(out.q.size()) +
               " fails at t = " + std::to_string(c.first_failure_time) + " s: " + c.reason;
  out.checks.push_back(std::move(c));
  return false;
}

RepairedTransition TransitionRepair::repair(const Eigen::VectorXd& q_from, const Stance& from,
                                            const Eigen::VectorXd& q_to, const Stance& to) {
  RepairedTransition out;
  out.feasible = segment(q_from, from, q_to, to, 0, out);
  return out;
}

}  // namespace nspg
