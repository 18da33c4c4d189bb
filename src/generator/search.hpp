#pragma once
// Private: Algorithm 1's search loop and what the NSPG and the constrained-IK baseline share.
// They differ in their IK (with or without the damper rows) and in how ν is drawn and
// adapted; the prologue, the loop, the candidate checks, Eq. 20 and the integration of ν are
// the same.

#include <algorithm>
#include <chrono>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/generator.hpp"
#include "nspg/stance/bound_stance.hpp"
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

/// Eq. 20 on the base's linear velocity ν_b (the first three entries of ν): stability lost
/// adds a fresh random velocity (20a–b); needed and absent, one is drawn; no longer needed
/// (stable, and for the NSPG no constrained chain or base link colliding), it is removed
/// (20c). `bound`: the uniform draw's half-range per axis, world frame.
inline void adaptBaseVelocity(bool was_stable, bool now_stable, bool needed,
                              const Eigen::Vector3d& bound, std::mt19937_64& rng,
                              Eigen::VectorXd& nu) {
  if (was_stable && !now_stable) {
    for (int k = 0; k < 3; ++k) nu[k] += uniform(rng, -bound[k], bound[k]);
  } else if (needed && nu.head<3>().squaredNorm() == 0) {
    for (int k = 0; k < 3; ++k) nu[k] = uniform(rng, -bound[k], bound[k]);
  } else if (!needed) {
    nu.head<3>().setZero();
  }
}

/// A random base linear velocity in ±bound (world frame), no base rotation.
inline void randomBaseVelocity(const Eigen::Vector3d& bound, std::mt19937_64& rng,
                               Eigen::VectorXd& nu) {
  for (int k = 0; k < 3; ++k) nu[k] = uniform(rng, -bound[k], bound[k]);
  nu.segment<3>(3).setZero();
}

/// q_out = I(q_old, ν, dt) (line 25), ν's base velocity given in the world frame and rotated
/// into the base frame (R_bᵀ ṗ_b); `v` is scratch.
inline void integrateVelocity(const RobotModel& robot, const Eigen::VectorXd& nu, double dt,
                              const Eigen::VectorXd& q_old, Eigen::VectorXd& v,
                              Eigen::VectorXd& q_out) {
  v = nu;
  const Eigen::Quaterniond base(q_old[6], q_old[3], q_old[4], q_old[5]);
  v.head<3>() = base.conjugate() * nu.head<3>();
  integrate(robot, q_old, v, dt, q_out);
}

/// What both generators hold: the robot, the checks the search runs on its candidates, the
/// afresh re-check of a success, the random generator, ν and the candidate buffers, and the
/// call's stances bound once.
struct SearchCore {
  SearchCore(const Robot& r, const Environment* e, const NSPGParameters& p,
             const IKOptions& ik_options);

  /// generate()'s prologue: σ_i and the stability stance validated and bound once, the seed
  /// checked, the random generator seeded, the IK's options set (its tolerances the checks').
  void begin(const Stance& stance, const Stance* stability_stance, const Eigen::VectorXd& q_prev,
             const char* seed_name, const IKOptions& ik_options, const CancellationToken* cancel);

  /// Collisions (with the colliding chains when `report` is given) and stability of the
  /// candidate the IK returned last, on the IK's kinematics (nothing recomputed), timed and
  /// counted into `out`.
  void evaluate(bool met, CollisionReport* report, CandidateState& s, PostureResult& out);

  void integrate(const Eigen::VectorXd& from, Eigen::VectorXd& to) {
    integrateVelocity(robot, nu, params.dt, from, v, to);
  }

  /// Line 9: q_old is reset every N iterations (a policy may decide otherwise).
  bool resetDue(long iteration) const {
    return iteration > 0 && params.reset_every > 0 && iteration % params.reset_every == 0;
  }

  const Robot& robot;
  const Environment* env;
  NSPGParameters params;
  HierarchicalIK ik;
  CollisionChecker checker;
  CentroidalStatics statics;
  PostureChecker final_check;  ///< its own objects, apart from the search's
  std::mt19937_64 rng;
  Eigen::VectorXd nu, v, q_old, q_pose, seed, q_new;
  CandidateState current, next;
  std::optional<BoundStance> stance, stab;  ///< of the current generate()
  /// Why no posture can realize the stance (sinkingContact), found by begin(); empty: search.
  std::string impossible;
  const CancellationToken* cancel = nullptr;
};

/// Algorithm 1: the nominal projection (§5.1); then, until a candidate passes the fast
/// checks and the afresh re-check (`final_check`), the timeout, the budget or a cancellation:
/// q_new = I(q_old, ν, dt), q_pose = IK(seed q_pose, ref q_new), q_old ← q_new when the
/// contacts are met, ν adapted (§5.4), q_old reset to q_{i−1} and ν redrawn every N
/// iterations. `Core` is a SearchCore (its members by name: a test scripts them); the
/// null-space velocity is the policy's: it provides evaluate(met, state, out),
/// initialVelocity(state), updateVelocity(was, now), resetDue(iteration), ikFailed(),
/// solved(IKResult) and describe(std::ostream&) (what it adds to a failure's message):
/// PaperVelocity and DirectedStrategy for the NSPG, the base-only velocity of the
/// constrained-IK baseline.
template <class Core, class Policy>
PostureResult run(Core& s, Policy& policy, const Eigen::VectorXd& q_prev) {
  const NSPGParameters& p = s.params;
  const auto& stance = *s.stance;
  PostureResult out;
  const auto start = Clock::now();
  IKLimits limits;
  limits.cancel = s.cancel;
  if (p.timeout > 0)
    limits.deadline = start + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(p.timeout));
  auto solve = [&](const Eigen::VectorXd& seed, const Eigen::VectorXd& ref) -> bool {
    const auto t0 = Clock::now();
    const IKResult& r = s.ik.solve(stance, seed, ref, limits);
    out.ik_time_s += seconds(t0, Clock::now());
    ++out.ik_calls;
    policy.solved(r);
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
    out.check = s.final_check.check(stance.stance(), s.stab->stance(), s.q_pose);
    return out.check.feasible;
  };

  if (!s.impossible.empty()) {  // fails at once: no posture exists to search for
    s.q_pose = q_prev;
    out.check = s.final_check.check(stance.stance(), s.stab->stance(), s.q_pose);
    return finish(false, s.impossible);
  }
  const bool met = solve(q_prev, q_prev);
  policy.evaluate(met, s.current, out);
  if (s.current.feasible() && accept()) return finish(true, "");

  policy.initialVelocity(s.current);
  s.q_old = q_prev;
  for (;;) {
    if (s.cancel && s.cancel->cancelled()) {
      out.cancelled = true;
      break;
    }
    if (p.max_iterations >= 0 && out.iterations >= p.max_iterations) break;
    if (p.timeout > 0 && Clock::now() >= limits.deadline) break;
    if (policy.resetDue(out.iterations)) {
      s.q_old = q_prev;  // line 10
      policy.initialVelocity(s.current);
    }
    s.integrate(s.q_old, s.q_new);  // line 25
    ++out.iterations;
    s.seed = s.q_pose;
    if (!solve(s.seed, s.q_new)) {  // lines 26–30: keep q_old and the candidate
      s.q_pose = s.seed;
      policy.ikFailed();
      continue;
    }
    s.q_old = s.q_new;  // line 32
    policy.evaluate(true, s.next, out);
    if (s.next.feasible() && accept()) return finish(true, "");
    policy.updateVelocity(s.current, s.next);  // line 33
    std::swap(s.current, s.next);
  }
  std::ostringstream msg;
  if (out.cancelled) {
    msg << "cancelled after " << out.iterations << " iterations";
    return finish(false, msg.str());
  }
  out.check = s.final_check.check(stance.stance(), s.stab->stance(), s.q_pose);
  const bool budget = p.max_iterations >= 0 && out.iterations >= p.max_iterations;
  msg << (budget ? "iteration budget" : "timeout") << " reached after " << out.iterations
      << " iterations (" << out.failures.collision << " candidates in collision, "
      << out.failures.stability << " unstable, " << out.failures.ik
      << " IK solves not meeting the contacts";
  policy.describe(msg);
  msg << "); last candidate: " << out.check.reasons;
  return finish(false, msg.str());
}

}  // namespace nspg::search
