#include "nspg/posture_generator.hpp"

#include "generator/empty_environment.hpp"

#include <chrono>
#include <random>
#include <sstream>

namespace nspg {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The verdicts on one candidate that drive ν (§5.2, §5.4).
struct CandidateState {
  bool contacts_met = false;
  bool free = false;
  bool stable = false;
  bool base_colliding = false;
  std::vector<char> chain_colliding;  ///< per chain of the robot
  bool feasible() const { return contacts_met && free && stable; }
};

}  // namespace

struct PostureGenerator::Impl {
  Impl(const RobotModel& r, const Environment* e, const NSPGParameters& p)
      : robot(r),
        env(e ? e : &emptyEnvironment()),
        params(p),
        ik(r, p.ik),
        checker(r, *env, p.check.collision),
        statics(r.mass(), p.check.statics),
        final_check(r, env, p.check),
        data(r),
        nu(r.nv()),
        v(r.nv()),
        constrained(r.chains().size(), 0) {
    current.chain_colliding.assign(r.chains().size(), 0);
    next.chain_colliding.assign(r.chains().size(), 0);
  }

  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), portable
    return lo + (hi - lo) * u;
  }

  /// Chains holding the parent link of an active contact's frame (DESIGN.md, Chains).
  void markConstrainedChains(const Stance& stance) {
    const auto& chains = robot.chains();
    for (std::size_t c = 0; c < chains.size(); ++c) {
      constrained[c] = 0;
      for (const auto& contact : stance.contacts) {
        const int f = robot.frameId(contact.frame);
        const std::string a = robot.frameLink(f), b = robot.parentLink(f);
        for (const auto& l : chains[c].links)
          if (l == a || l == b) constrained[c] = 1;
      }
    }
  }

  /// Contacts (IK residual), collisions and stability of q_pose into `s`.
  void evaluate(const Stance& stance, const Stance& stab, const Eigen::VectorXd& q, bool met,
                CandidateState& s, PostureResult& out) {
    s.contacts_met = met;
    auto t0 = Clock::now();
    report.pairs.clear();
    report.chains.clear();
    s.free = checker.isFree(q, stance, &report);
    auto t1 = Clock::now();
    std::fill(s.chain_colliding.begin(), s.chain_colliding.end(), 0);
    for (int c : report.chains) s.chain_colliding[static_cast<std::size_t>(c)] = 1;
    s.base_colliding = report.base_colliding;
    const Eigen::Vector3d com = centerOfMass(robot, data, q);
    s.stable = statics.solve(stab, com).stable;
    auto t2 = Clock::now();
    out.cc_time_s += seconds(t0, t1);
    out.cs_time_s += seconds(t1, t2);
    ++out.cc_calls;
    ++out.cs_calls;
    if (!s.free) ++out.failures.collision;
    if (!s.stable) ++out.failures.stability;
    if (!s.free || !s.stable) ++out.failures.failed_candidates;
  }

  bool baseNeeded(const CandidateState& s) const {
    if (!s.stable || s.base_colliding) return true;
    for (std::size_t c = 0; c < constrained.size(); ++c)
      if (s.chain_colliding[c] && constrained[c]) return true;
    return false;
  }

  void randomBase() {
    for (int k = 0; k < 3; ++k)
      nu[k] = uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
    nu.segment<3>(3).setZero();  // no base rotation
  }

  void randomChain(std::size_t c) {
    const auto& vmax = robot.velocityLimits();
    for (int k : robot.chains()[c].v_indices) nu[k] = uniform(-vmax[k], vmax[k]);
  }

  void zeroChain(std::size_t c) {
    for (int k : robot.chains()[c].v_indices) nu[k] = 0.0;
  }

  /// Lines 11–23: ν from the colliding chains and the stability of the candidate.
  void initialVelocity(const CandidateState& s) {
    nu.setZero();
    for (std::size_t c = 0; c < constrained.size(); ++c)
      if (s.chain_colliding[c] && !constrained[c]) randomChain(c);
    if (baseNeeded(s)) randomBase();
  }

  /// §5.4: C_more gets random components (Eq. 19a), C_less loses its own (19b); a base
  /// velocity is added when stability is lost (20a–b) and removed when nothing needs it (20c).
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    for (std::size_t c = 0; c < constrained.size(); ++c) {
      if (constrained[c]) continue;
      if (now.chain_colliding[c] && !was.chain_colliding[c]) randomChain(c);
      if (!now.chain_colliding[c] && was.chain_colliding[c]) zeroChain(c);
    }
    const bool base_active = nu.head<3>().squaredNorm() > 0;
    if (was.stable && !now.stable) {
      for (int k = 0; k < 3; ++k)
        nu[k] += uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
    } else if (baseNeeded(now) && !base_active) {
      randomBase();
    } else if (!baseNeeded(now)) {
      nu.head<3>().setZero();
    }
  }

  /// q_out = I(q_old, ν, dt), the world-frame base velocity rotated into the base frame.
  void integrateVelocity(const Eigen::VectorXd& q_old, Eigen::VectorXd& q_out) {
    v = nu;
    const Eigen::Quaterniond base(q_old[6], q_old[3], q_old[4], q_old[5]);
    v.head<3>() = base.conjugate() * nu.head<3>();
    integrate(robot, q_old, v, params.dt, q_out);
  }

  const RobotModel& robot;
  const Environment* env;
  NSPGParameters params;
  HierarchicalIK ik;
  CollisionChecker checker;
  CentroidalStatics statics;
  PostureChecker final_check;  ///< its own objects, apart from the search's
  RobotData data;
  std::mt19937_64 rng;
  Eigen::VectorXd nu, v, q_old, q_pose, seed;
  std::vector<char> constrained;
  CandidateState current, next;
  CollisionReport report;
};

PostureGenerator::PostureGenerator(const RobotModel& robot, const Environment* environment,
                                   const NSPGParameters& parameters)
    : impl_(std::make_unique<Impl>(robot, environment, parameters)) {}

PostureGenerator::~PostureGenerator() = default;

const RobotModel& PostureGenerator::robot() const { return impl_->robot; }
const NSPGParameters& PostureGenerator::parameters() const { return impl_->params; }
NSPGParameters& PostureGenerator::parameters() { return impl_->params; }

PostureResult PostureGenerator::generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                         const Stance* stability_stance) {
  Impl& s = *impl_;
  const NSPGParameters& p = s.params;
  const Stance& stab = stability_stance ? *stability_stance : stance;
  validateStance(stance, s.robot);
  validateStance(stab, s.robot);
  validateConfiguration(s.robot, q_prev, "NSPG seed q_{i-1}");
  s.rng.seed(p.seed);
  s.markConstrainedChains(stance);
  s.ik.options() = p.ik;
  s.ik.options().eps_position = p.check.eps_position;
  s.ik.options().eps_orientation = p.check.eps_orientation;

  PostureResult out;
  const auto start = Clock::now();
  auto solve = [&](const Eigen::VectorXd& seed, const Eigen::VectorXd& ref) -> bool {
    const auto t0 = Clock::now();
    const IKResult& r = s.ik.solve(stance, seed, ref);
    out.ik_time_s += seconds(t0, Clock::now());
    ++out.ik_calls;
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
  // A candidate that passes the fast checks is re-checked afresh before it is returned.
  auto accept = [&]() {
    out.check = s.final_check.check(stance, stab, s.q_pose);
    return out.check.feasible;
  };

  // §5.1: the nominal configuration.
  const bool met = solve(q_prev, q_prev);
  s.evaluate(stance, stab, s.q_pose, met, s.current, out);
  if (s.current.feasible() && accept()) return finish(true, "");

  s.initialVelocity(s.current);
  s.q_old = q_prev;
  Eigen::VectorXd q_new(s.robot.nq());
  for (;;) {
    if (p.max_iterations >= 0 && out.iterations >= p.max_iterations) break;
    if (p.timeout > 0 && seconds(start, Clock::now()) >= p.timeout) break;
    if (out.iterations > 0 && p.reset_every > 0 && out.iterations % p.reset_every == 0) {
      s.q_old = q_prev;  // line 10
      s.initialVelocity(s.current);
    }
    s.integrateVelocity(s.q_old, q_new);  // line 25
    ++out.iterations;
    s.seed = s.q_pose;
    if (!solve(s.seed, q_new)) {  // lines 26–30: keep q_old and ν
      s.q_pose = s.seed;
      continue;
    }
    s.q_old = q_new;  // line 32
    s.evaluate(stance, stab, s.q_pose, true, s.next, out);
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
      << " IK solves not meeting the contacts); last candidate: " << out.check.reasons;
  return finish(false, msg.str());
}

}  // namespace nspg
