#include "nspg/constrained_ik_generator.hpp"

#include "generator/empty_environment.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "nspg/error.hpp"

namespace nspg {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// The verdicts on one candidate.
struct CandidateState {
  bool contacts_met = false;
  bool free = false;
  bool stable = false;
  bool feasible() const { return contacts_met && free && stable; }
};

}  // namespace

struct ConstrainedIKGenerator::Impl {
  Impl(const RobotModel& r, const Environment* e, const NSPGParameters& p,
       const ConstrainedIKOptions& o)
      : robot(r),
        env(e ? e : &emptyEnvironment()),
        params(p),
        options(o),
        ik(r, p.ik),
        checker(r, *env, p.check.collision),
        damper(r, checker, o.damper),
        statics(r.mass(), p.check.statics),
        final_check(r, env, p.check),
        data(r),
        nu(r.nv()),
        v(r.nv()),
        q_new(r.nq()) {
    checkSafetyDistance();
    ik.setInequalityProvider(&damper);
  }

  void checkSafetyDistance() const {
    if (!(options.damper.safety_distance > params.check.collision.security_margin))
      throw Error("constrained IK: the damper's safety_distance (" +
                  std::to_string(options.damper.safety_distance) +
                  " m) must exceed the collision security margin (" +
                  std::to_string(params.check.collision.security_margin) + " m)");
  }

  double uniform(double lo, double hi) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), portable
    return lo + (hi - lo) * u;
  }

  void evaluate(const Stance& stab, const Stance& stance, const Eigen::VectorXd& q, bool met,
                CandidateState& s, PostureResult& out) {
    s.contacts_met = met;
    const auto t0 = Clock::now();
    s.free = checker.isFree(q, stance);
    const auto t1 = Clock::now();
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

  void randomBase() {
    for (int k = 0; k < 3; ++k)
      nu[k] = uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
  }

  /// ν of a reset: a random base linear velocity when unstable, else none.
  void initialVelocity(const CandidateState& s) {
    nu.setZero();
    if (!s.stable) randomBase();
  }

  /// Eq. 20 on stability alone: lost adds a random base velocity, still unstable without one
  /// draws it, stable removes it.
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    if (was.stable && !now.stable) {
      for (int k = 0; k < 3; ++k)
        nu[k] += uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
    } else if (!now.stable && nu.head<3>().squaredNorm() == 0) {
      randomBase();
    } else if (now.stable) {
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
  ConstrainedIKOptions options;
  HierarchicalIK ik;
  CollisionChecker checker;  ///< isFree of the candidates and the damper's distances
  VelocityDamperConstraint damper;
  CentroidalStatics statics;
  PostureChecker final_check;
  RobotData data;
  std::mt19937_64 rng;
  Eigen::VectorXd nu, v, q_old, q_pose, seed, q_new;
  CandidateState current, next;
  long relaxed_steps = 0, inequality_failures = 0;
};

ConstrainedIKGenerator::ConstrainedIKGenerator(const RobotModel& robot,
                                               const Environment* environment,
                                               const NSPGParameters& parameters,
                                               const ConstrainedIKOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, parameters, options)) {}

ConstrainedIKGenerator::~ConstrainedIKGenerator() = default;

const RobotModel& ConstrainedIKGenerator::robot() const { return impl_->robot; }
const NSPGParameters& ConstrainedIKGenerator::parameters() const { return impl_->params; }
NSPGParameters& ConstrainedIKGenerator::parameters() { return impl_->params; }
const ConstrainedIKOptions& ConstrainedIKGenerator::options() const { return impl_->options; }
ConstrainedIKOptions& ConstrainedIKGenerator::options() { return impl_->options; }

PostureResult ConstrainedIKGenerator::generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                               const Stance* stability_stance) {
  Impl& s = *impl_;
  const NSPGParameters& p = s.params;
  const Stance& stab = stability_stance ? *stability_stance : stance;
  validateStance(stance, s.robot);
  validateStance(stab, s.robot);
  validateConfiguration(s.robot, q_prev, "constrained IK seed q_{i-1}");
  s.checkSafetyDistance();
  s.damper.options() = s.options.damper;
  s.damper.resetNormals();
  s.rng.seed(p.seed);
  s.ik.options() = p.ik;
  s.ik.options().eps_position = p.check.eps_position;
  s.ik.options().eps_orientation = p.check.eps_orientation;
  s.relaxed_steps = s.inequality_failures = 0;

  PostureResult out;
  const auto start = Clock::now();
  auto solve = [&](const Eigen::VectorXd& seed, const Eigen::VectorXd& ref) -> bool {
    const auto t0 = Clock::now();
    const IKResult& r = s.ik.solve(stance, seed, ref);
    out.ik_time_s += seconds(t0, Clock::now());
    ++out.ik_calls;
    s.relaxed_steps += r.relaxed_steps;
    s.inequality_failures += r.inequality_failures;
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

  // The nominal configuration: the constrained IK from q_{i-1}.
  const bool met = solve(q_prev, q_prev);
  s.evaluate(stab, stance, s.q_pose, met, s.current, out);
  if (s.current.feasible() && accept()) return finish(true, "");

  s.initialVelocity(s.current);
  s.q_old = q_prev;
  for (;;) {
    if (p.max_iterations >= 0 && out.iterations >= p.max_iterations) break;
    if (p.timeout > 0 && seconds(start, Clock::now()) >= p.timeout) break;
    if (out.iterations > 0 && p.reset_every > 0 && out.iterations % p.reset_every == 0) {
      s.q_old = q_prev;
      s.initialVelocity(s.current);
    }
    s.integrateVelocity(s.q_old, s.q_new);
    ++out.iterations;
    s.seed = s.q_pose;
    if (!solve(s.seed, s.q_new)) {  // as the NSPG: keep q_old, ν and the candidate
      s.q_pose = s.seed;
      continue;
    }
    s.q_old = s.q_new;
    s.evaluate(stab, stance, s.q_pose, true, s.next, out);
    if (s.next.feasible() && accept()) return finish(true, "");
    s.updateVelocity(s.current, s.next);
    std::swap(s.current, s.next);
  }
  out.check = s.final_check.check(stance, stab, s.q_pose);
  std::ostringstream msg;
  const bool budget = p.max_iterations >= 0 && out.iterations >= p.max_iterations;
  msg << (budget ? "iteration budget" : "timeout") << " reached after " << out.iterations
      << " iterations (" << out.failures.collision << " candidates in collision, "
      << out.failures.stability << " unstable, " << out.failures.ik
      << " IK solves not meeting the contacts; damper relaxed on " << s.relaxed_steps
      << " IK steps, ignored on " << s.inequality_failures
      << "); last candidate: " << out.check.reasons;
  return finish(false, msg.str());
}

}  // namespace nspg
