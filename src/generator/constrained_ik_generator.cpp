#include "nspg/constrained_ik_generator.hpp"

#include <string>

#include "generator/empty_environment.hpp"
#include "generator/search.hpp"

#include "nspg/error.hpp"

namespace nspg {

using search::CandidateState;

struct ConstrainedIKGenerator::Impl {
  Impl(const RobotModel& r, const Environment* e, const NSPGParameters& p,
       const ConstrainedIKOptions& o)
      : robot(r),
        env(e ? e : &emptyEnvironment()),
        params(p),
        options(o),
        ik(r,
           [&] {
             IKOptions ik = p.ik;
             ik.backend = o.backend;
             return ik;
           }()),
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

  double uniform(double lo, double hi) { return search::uniform(rng, lo, hi); }

  /// Collisions and stability of the candidate q into `st`.
  void evaluate(const Eigen::VectorXd& q, bool met, CandidateState& st, PostureResult& out) {
    search::evaluate(checker, statics, robot, data, *stance, *stab, q, met, nullptr, st, out);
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

  void integrate(const Eigen::VectorXd& q_old, Eigen::VectorXd& q_out) {
    search::integrateVelocity(robot, nu, params.dt, q_old, v, q_out);
  }
  void solved(const IKResult& r) {
    relaxed_steps += r.relaxed_steps;
    inequality_failures += r.inequality_failures;
  }
  void describe(std::ostream& msg) const {
    msg << "; damper relaxed on " << relaxed_steps << " IK steps, ignored on "
        << inequality_failures;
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
  const Stance* stance = nullptr;  ///< of the current generate()
  const Stance* stab = nullptr;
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
  s.ik.options().backend = s.options.backend;
  s.ik.options().eps_position = p.check.eps_position;
  s.ik.options().eps_orientation = p.check.eps_orientation;
  s.relaxed_steps = s.inequality_failures = 0;

  s.stance = &stance;
  s.stab = &stab;
  return search::run(s, stance, stab, q_prev, p);
}

}  // namespace nspg
