#include "nspg/trajectory/transition_repair.hpp"

#include <algorithm>

#include "nspg/core/error.hpp"
#include "nspg/ik/contact_task.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/wheel.hpp"

namespace nspg {
namespace {

/// `stance` with `extra` added: a contact task the IK reaches, not a support.
Stance with(const Stance& stance, const Contact& extra) {
  Stance out = stance;
  out.contacts.push_back(extra);
  return out;
}

}  // namespace

TransitionRepair::TransitionRepair(TransitionChecker& checker, Generator& generator,
                                   const TransitionRepairOptions& options)
    : checker_(checker), generator_(generator), options_(options) {
  if (!(options.swing_height >= 0))
    throw Error("transition repair: swing_height must be >= 0, got " +
                std::to_string(options.swing_height));
}

PostureResult TransitionRepair::generate(const Stance& stance, const Eigen::VectorXd& q,
                                         const Stance& stability) {
  PostureResult r = generator_.generate(stance, q, &stability, cancel_);
  if (r.cancelled) throw Cancelled(cancel_ ? cancel_->signal() : 0);
  return r;
}

bool TransitionRepair::chain(const Eigen::VectorXd& a, const Stance& sa,
                             const std::vector<Eigen::VectorXd>& qs,
                             const std::vector<Stance>& stances,
                             const std::vector<const char*>& kinds, int depth,
                             RepairedTransition& out) {
  out.inserted += static_cast<int>(qs.size()) - 1;
  const Eigen::VectorXd* from = &a;
  const Stance* on = &sa;
  for (std::size_t k = 0; k < qs.size(); ++k) {
    if (!segment(*from, *on, qs[k], stances[k], kinds[k], depth, out)) return false;
    from = &qs[k];
    on = &stances[k];
  }
  return true;
}

bool TransitionRepair::swing(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
                             const Stance& sb, const char* kind_b, int depth,
                             RepairedTransition& out) {
  // The frames that move (placed onto σ_b's new contacts, or lifted off σ_a's) are raised
  // `swing_height` above the higher of where they are at a and at b — first above where they
  // are, then above where they go — on the contacts both stances keep; the last segment lowers
  // them.
  const RobotModel& robot = generator_.robot();
  const Stance support = commonStance(sa, sb);
  RobotData at_a(robot), at_b(robot);
  forwardKinematics(robot, at_a, a);
  forwardKinematics(robot, at_b, b);
  std::vector<Eigen::VectorXd> qs;
  std::vector<Stance> stances;
  std::vector<const char*> kinds;
  Eigen::VectorXd q = a;
  for (const Stance* moving : {&sb, &sa})
    for (const auto& c : moving->contacts) {
      bool kept = false;
      for (const auto& k : support.contacts) kept = kept || k.frame == c.frame;
      if (kept) continue;
      const int f = robot.frameId(c.frame);
      Eigen::Isometry3d T0 = framePlacement(robot, at_a, f), T1 = framePlacement(robot, at_b, f);
      T0.translation() = contactPoint(robot, at_a, f, c);  // a ball's lowest point
      T1.translation() = contactPoint(robot, at_b, f, c);
      const Eigen::Vector3d n = c.rotation().col(2);
      // Up along the world's vertical for a support facing up, along the normal otherwise.
      const Eigen::Vector3d up = n.z() > 0.7 ? Eigen::Vector3d::UnitZ() : n;
      const double top =
          std::max(up.dot(T0.translation()), up.dot(T1.translation())) + options_.swing_height;
      for (const Eigen::Isometry3d* T : {&T0, &T1}) {
        Contact hover = c;
        hover.position = T->translation() + (top - up.dot(T->translation())) * up;
        hover.orientation = Eigen::Quaterniond(T->linear());
        const PostureResult r = generate(with(support, hover), q, support);
        if (!r.success) continue;
        q = r.q;
        qs.push_back(q);
        stances.push_back(support);
        kinds.push_back("swing");
      }
    }
  if (qs.empty()) return false;
  qs.push_back(b);
  stances.push_back(sb);
  kinds.push_back(kind_b);
  return chain(a, sa, qs, stances, kinds, depth + 1, out);
}

bool TransitionRepair::segment(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
                               const Stance& sb, const char* kind_b, int depth,
                               RepairedTransition& out) {
  const RobotModel& robot = generator_.robot();
  const CubicSegment seg(robot, a, b, segmentDuration(robot, a, b, options_.timing));
  TransitionCheck c = checker_.check(seg, sa, sb, cancel_);
  if (c.feasible) {
    out.checks.push_back(std::move(c));
    out.q.push_back(b);
    out.stances.push_back(sb);
    out.kinds.push_back(kind_b);
    return true;
  }
  const Stance common = commonStance(sa, sb);
  const bool lift = common.size() == sb.size() && sb.size() < sa.size();
  const bool place = common.size() == sa.size() && sa.size() < sb.size();
  const std::size_t before = out.q.size();
  const int inserted = out.inserted;
  auto undo = [&] {  // a failed attempt's postures, checks and count
    out.q.resize(before);
    out.stances.resize(before);
    out.kinds.resize(before);
    out.checks.resize(before);
    out.inserted = inserted;
  };
  if (depth == 0 && lift) {
    // the lift-off posture: on σ_from, stable on σ_to, from q_from or else from q_to (whose CoM
    // is already over the contacts that stay: the lifted frame put back down); then, if the
    // foot's way on to q_to still fails, its swing
    PostureResult off = generate(sa, a, sb);
    if (!off.success) off = generate(sa, b, sb);
    if (off.success) {
      if (chain(a, sa, {off.q, b}, {sa, sb}, {"lift-off", kind_b}, depth + 1, out)) return true;
      undo();
      if (chain(a, sa, {off.q}, {sa}, {"lift-off"}, depth + 1, out)) {
        ++out.inserted;
        if (swing(off.q, sa, b, sb, kind_b, depth, out)) return true;
      }
      undo();
    }
  }
  if (depth == 0 && place) {
    if (swing(a, sa, b, sb, kind_b, depth, out)) return true;
    undo();
  }
  const std::vector<RollingContact> rolling = rollingContacts(robot, sa, sb, a);
  const bool rolls = !rolling.empty() && sa.size() == sb.size() &&
                     common.size() + static_cast<int>(rolling.size()) == sa.size();
  if (depth < options_.max_depth && rolls) {
    // A roll's midpoint: a posture on the stance halfway along the wheels' lines, from the
    // segment's midpoint, its wheels steered and turned as the roll has them there (the NSPG
    // may move them; a roll keeps its steering), each half then checked and repaired.
    Eigen::VectorXd mid;
    seg.configuration(0.5 * seg.duration(), mid);
    Stance halfway = common;
    for (const auto& r : rolling) {
      Contact c = r.from;
      c.position = 0.5 * (r.from.position + r.to.position);
      c.orientation = r.from.orientation.slerp(0.5, r.to.orientation);
      halfway.contacts.push_back(c);
    }
    PostureResult m = generate(halfway, mid, halfway);
    if (m.success) {
      for (const auto& r : rolling) {
        m.q[r.wheel.steering_q] = mid[r.wheel.steering_q];
        m.q[r.wheel.rolling_q] = mid[r.wheel.rolling_q];
      }
      if (chain(a, sa, {m.q, b}, {halfway, sb}, {"midpoint", kind_b}, depth + 1, out)) return true;
      undo();
    }
  }
  if (depth < options_.max_depth && !common.contacts.empty()) {
    Eigen::VectorXd mid;
    seg.configuration(0.5 * seg.duration(), mid);
    const PostureResult m = generate(common, mid, common);
    if (m.success)
      return chain(a, sa, {m.q, b}, {common, sb}, {"midpoint", kind_b}, depth + 1, out);
  }
  out.reason = "the segment to posture " + std::to_string(out.q.size()) +
               " fails at t = " + std::to_string(c.first_failure_time) + " s: " + c.reason;
  out.checks.push_back(std::move(c));
  out.q.push_back(b);  // kept, so that q, stances, kinds and checks stay aligned
  out.stances.push_back(sb);
  out.kinds.push_back(kind_b);
  return false;
}

bool TransitionRepair::roll(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
                            const Stance& sb, const std::vector<RollingContact>& rolling,
                            RepairedTransition& out) {
  // Appendix A: steer each moving wheel along its displacement (Eq. 24), roll it by α = d / r
  // (Eq. 25) on the straight line, then steer to q_to's angle.
  const RobotModel& robot = generator_.robot();
  Eigen::VectorXd steered = a, rolled = b;
  Eigen::VectorXd end = b;  // steered back, the wheels where the roll left them
  for (const auto& r : rolling) {
    const WheelJoints& w = r.wheel;
    const WheelMove m = wheelMove(robot, w, a, r.from.position, r.to.position);
    if (!m.feasible) {
      out.reason = "wheel '" + w.contact_frame + "': no steer of '" + w.steering_joint +
                   "' within its limits aligns it with its displacement";
      return false;
    }
    steered[w.steering_q] = m.steer;
    rolled[w.steering_q] = m.steer;
    rolled[w.rolling_q] = end[w.rolling_q] = a[w.rolling_q] + m.roll;
  }
  return chain(a, sa, {steered, rolled, end}, {sa, sb, sb}, {"steer", "roll", "posture"}, 0, out);
}

RepairedTransition TransitionRepair::repair(const Eigen::VectorXd& q_from, const Stance& from,
                                            const Eigen::VectorXd& q_to, const Stance& to,
                                            const CancellationToken* cancel) {
  cancel_ = cancel;
  RepairedTransition out;
  const RobotModel& robot = generator_.robot();
  const std::vector<RollingContact> rolling = rollingContacts(robot, from, to, q_from);
  const std::size_t kept = static_cast<std::size_t>(commonStance(from, to).size());
  const bool rolls = !rolling.empty() && from.size() == to.size() &&
                     kept + rolling.size() == static_cast<std::size_t>(from.size());
  out.feasible = rolls ? roll(q_from, from, q_to, to, rolling, out)
                       : segment(q_from, from, q_to, to, "posture", 0, out);
  cancel_ = nullptr;
  if (out.feasible) out.reason.clear();  // an attempt given up on failed, not the transition
  if (!out.feasible) {  // what failed is q_from to q_to, as it was asked (checks kept)
    out.q.assign(1, q_to);
    out.stances.assign(1, to);
    out.kinds.assign(1, "posture");
  }
  return out;
}

}  // namespace nspg
