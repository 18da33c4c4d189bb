#pragma once
// Private: Algorithm 1's search loop and the pieces the NSPG and the constrained-IK baseline
// share. They differ in their IK (with or without the damper rows) and in how ν is drawn
// and adapted; the loop, the candidate checks and the integration of ν are the same.

#include <algorithm>
#include <chrono>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/posture_generator.hpp"
#include "nspg/statics/centroidal_statics.hpp"

namespace nspg::search {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// Uniform in [lo, hi), the same on every platform (std's distributions are not).
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + (hi - lo) * u;
}

/// The verdicts on one candidate that drive ν (§5.2, §5.4).
struct CandidateState {
  bool contacts_met = false;
  bool free = false;
  bool stable = false;
  bool base_colliding = false;
  std::vector<char> chain_colliding;  ///< per chain of the robot (filled with a report)
  bool feasible() const { return contacts_met && free && stable; }
};

/// The fast checks of a candidate q: collisions (with the colliding chains when `report` is
/// given) and stability on `stab`, timed and counted into `out`.
inline void evaluate(CollisionChecker& checker, CentroidalStatics& statics, const RobotModel& robot,
                     RobotData& data, const Stance& stance, const Stance& stab,
                     const Eigen::VectorXd& q, bool met, CollisionReport* report, CandidateState& s,
                     PostureResult& out) {
  s.contacts_met = met;
  const auto t0 = Clock::now();
  if (report) {
    report->pairs.clear();
    report->chains.clear();
  }
  s.free = checker.isFree(q, stance, report);
  const auto t1 = Clock::now();
  if (report) {
    std::fill(s.chain_colliding.begin(), s.chain_colliding.end(), 0);
    for (int c : report->chains) s.chain_colliding[static_cast<std::size_t>(c)] = 1;
    s.base_colliding = report->base_colliding;
  }
  const Eigen::Vector3d com = centerOfMass(robot, data, q);
  s.stable = statics.solve(stab, com).stable;
  const auto t2 = Clock::now();
  out.cc_time_s += seconds(t0, t1);
  out.cs_time_s += seconds(t1, t2);
  ++out.cc_calls;
  ++out.cs_calls;
  if (!s.free) ++out.failures.collision;
  if (!s.stable) ++out.failures.stability;
  if (!s.free || !s.stable) ++out.failures.failed_candidates;
}

/// q_out = I(q_old, ν, dt) (line 25), ν's base velocity given in the world frame and rotated
/// into the base frame; `v` is scratch.
inline void integrateVelocity(const RobotModel& robot, const Eigen::VectorXd& nu, double dt,
                              const Eigen::VectorXd& q_old, Eigen::VectorXd& v,
                              Eigen::VectorXd& q_out) {
  v = nu;
  const Eigen::Quaterniond base(q_old[6], q_old[3], q_old[4], q_old[5]);
  v.head<3>() = base.conjugate() * nu.head<3>();
  integrate(robot, q_old, v, dt, q_out);
}

/// Algorithm 1: the nominal projection (§5.1); then, until a candidate passes the fast
/// checks and the afresh re-check (`final_check`), the timeout or the budget: q_new =
/// I(q_old, ν, dt), q_pose = IK(seed q_pose, ref q_new), q_old ← q_new when the contacts are
/// met, ν adapted (§5.4), q_old reset to q_{i−1} and ν redrawn every N iterations.
/// `S` provides ik, final_check, q_pose, seed, q_old, q_new, current, next, and
/// evaluate(q, met, state, out), initialVelocity(state), updateVelocity(was, now),
/// integrate(q_old, q_new), solved(IKResult), and describe(std::ostream&) (what it adds to
/// a failure's message).
template <class S>
PostureResult run(S& s, const Stance& stance, const Stance& stab, const Eigen::VectorXd& q_prev,
                  const NSPGParameters& p) {
  PostureResult out;
  const auto start = Clock::now();
  auto solve = [&](const Eigen::VectorXd& seed, const Eigen::VectorXd& ref) -> bool {
    const auto t0 = Clock::now();
    if (p.timeout > 0)  // what is left of T
      s.ik.options().max_time = std::max(1e-6, p.timeout - seconds(start, t0));
    const IKResult& r = s.ik.solve(stance, seed, ref);
    out.ik_time_s += seconds(t0, Clock::now());
    ++out.ik_calls;
    s.solved(r);
    s.q_pose = r.q;
    if (!r.contacts_met) ++out.failures.ik;
    return r.contacts_met;
  };
  auto finish = [&](bool success, const std::string& message) {
    out.success = success;
    out.q = s.q_pose;
    out.message = message;
    out.time_s = seconds(start, Clock::now());
    return out;
  };
  auto accept = [&]() {
    out.check = s.final_check.check(stance, stab, s.q_pose);
    return out.check.feasible;
  };

  const bool met = solve(q_prev, q_prev);
  s.evaluate(s.q_pose, met, s.current, out);
  if (s.current.feasible() && accept()) return finish(true, "");

  s.initialVelocity(s.current);
  s.q_old = q_prev;
  for (;;) {
    if (p.max_iterations >= 0 && out.iterations >= p.max_iterations) break;
    if (p.timeout > 0 && seconds(start, Clock::now()) >= p.timeout) break;
    if (out.iterations > 0 && p.reset_every > 0 && out.iterations % p.reset_every == 0) {
      s.q_old = q_prev;  // line 10
      s.initialVelocity(s.current);
    }
    s.integrate(s.q_old, s.q_new);  // line 25
    ++out.iterations;
    s.seed = s.q_pose;
    if (!solve(s.seed, s.q_new)) {  // lines 26–30: keep q_old, ν and the candidate
      s.q_pose = s.seed;
      continue;
    }
    s.q_old = s.q_new;  // line 32
    s.evaluate(s.q_pose, true, s.next, out);
    if (s.next.feasible() && accept()) return finish(true, "");
    s.updateVelocity(s.current, s.next);  // line 33
    std::swap(s.current, s.next);
  }
  out.check = s.final_check.check(stance, stab, s.q_pose);
  std::ostringstream msg;
  const bool budget = p.max_iterations >= 0 && out.iterations >= p.max_iterations;
  msg << (budget ? "iteration budget" : "timeout") << " reached after " << out.iterations
      << " iterations (" << out.failures.collision << " candidates in collision, "
      << out.failures.stability << " unstable, " << out.failures.ik
      << " IK solves not meeting the contacts";
  s.describe(msg);
  msg << "); last candidate: " << out.check.reasons;
  return finish(false, msg.str());
}

}  // namespace nspg::search
