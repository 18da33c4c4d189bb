#include "nspg/generator/constrained_ik_generator.hpp"

#include <string>

#include "generator/search.hpp"
#include "nspg/core/error.hpp"

namespace nspg {

using search::CandidateState;

/// The search's core and its policy (search::run): ν a base velocity for stability only.
struct ConstrainedIKGenerator::Impl : search::SearchCore {
  Impl(const Robot& r, const Environment* e, const NSPGParameters& p, const ConstrainedIKOptions& o)
      : SearchCore(r, e, p, ikOptions(p, o)), options(o), damper(r, checker, o.damper) {
    checkSafetyDistance();
    ik.setInequalityProvider(&damper);
  }

  static IKOptions ikOptions(const NSPGParameters& p, const ConstrainedIKOptions& o) {
    IKOptions ik = p.ik;
    ik.backend = o.backend;
    return ik;
  }

  void checkSafetyDistance() const {
    if (!(options.damper.safety_distance > params.check.collision.security_margin))
      throw Error("constrained IK: the damper's safety_distance (" +
                  std::to_string(options.damper.safety_distance) +
                  " m) must exceed the collision security margin (" +
                  std::to_string(params.check.collision.security_margin) + " m)");
  }

  /// Collisions and stability of the candidate into `st`.
  void evaluate(bool met, CandidateState& st, PostureResult& out) {
    SearchCore::evaluate(met, nullptr, st, out);
  }

  /// ν of a reset: a random base linear velocity when unstable, else none.
  void initialVelocity(const CandidateState& s) {
    nu.setZero();
    if (!s.stable) search::randomBaseVelocity(params.base_velocity_bound, rng, nu);
  }

  /// Eq. 20 on stability alone: the base is needed exactly when unstable.
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    search::adaptBaseVelocity(was.stable, now.stable, !now.stable, params.base_velocity_bound, rng,
                              nu);
  }

  /// After an IK failure, q_old and ν are kept (lines 27–29).
  void ikFailed() {}

  void solved(const IKResult& r) {
    relaxed_steps += r.relaxed_steps;
    inequality_failures += r.inequality_failures;
  }
  void describe(std::ostream& msg) const {
    msg << "; damper relaxed on " << relaxed_steps << " IK steps, ignored on "
        << inequality_failures;
  }

  ConstrainedIKOptions options;
  VelocityDamperConstraint damper;  ///< its distances from the search's checker
  long relaxed_steps = 0, inequality_failures = 0;
};

ConstrainedIKGenerator::ConstrainedIKGenerator(const Robot& robot, const Environment* environment,
                                               const NSPGParameters& parameters,
                                               const ConstrainedIKOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, parameters, options)) {}

ConstrainedIKGenerator::~ConstrainedIKGenerator() = default;

const Robot& ConstrainedIKGenerator::robot() const { return impl_->robot; }
const NSPGParameters& ConstrainedIKGenerator::parameters() const { return impl_->params; }
NSPGParameters& ConstrainedIKGenerator::parameters() { return impl_->params; }
const ConstrainedIKOptions& ConstrainedIKGenerator::options() const { return impl_->options; }
ConstrainedIKOptions& ConstrainedIKGenerator::options() { return impl_->options; }

PostureResult ConstrainedIKGenerator::generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                               const Stance* stability_stance,
                                               const CancellationToken* cancel) {
  Impl& s = *impl_;
  s.checkSafetyDistance();
  s.damper.options() = s.options.damper;
  s.damper.resetNormals();
  s.relaxed_steps = s.inequality_failures = 0;
  s.begin(stance, stability_stance, q_prev, "constrained IK seed q_{i-1}",
          Impl::ikOptions(s.params, s.options), cancel);
  return search::run(s, s, q_prev);
}

}  // namespace nspg
