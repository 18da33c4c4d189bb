#include "nspg/posture_generator.hpp"

#include "generator/nspg_velocity.hpp"

namespace nspg {

using search::CandidateState;

struct PostureGenerator::Impl : search::SearchCore {
  Impl(const RobotModel& r, const Environment* e, const NSPGParameters& p)
      : SearchCore(r, e, p, p.ik) {
    report.with_pairs = false;  // the colliding chains are what ν needs
  }

  const std::vector<char>& constrained() const { return stance->constrainedChains(); }

  void evaluate(bool met, CandidateState& st, PostureResult& out) {
    SearchCore::evaluate(met, &report, st, out);
  }

  void initialVelocity(const CandidateState& s) {
    search::initialVelocity(robot, constrained(), s, params.base_velocity_bound, rng, nu);
  }
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    search::updateVelocity(robot, constrained(), was, now, params.base_velocity_bound, rng, nu);
  }
  void solved(const IKResult&) {}
  void describe(std::ostream&) const {}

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
                                         const Stance* stability_stance,
                                         const CancellationToken* cancel) {
  Impl& s = *impl_;
  s.begin(stance, stability_stance, q_prev, "NSPG seed q_{i-1}", s.params.ik, cancel);
  return search::run(s, q_prev);
}

}  // namespace nspg
