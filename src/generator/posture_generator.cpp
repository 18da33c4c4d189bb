#include "nspg/generator/posture_generator.hpp"

#include "generator/directed_strategy.hpp"
#include "generator/paper_velocity.hpp"

namespace nspg {

struct PostureGenerator::Impl : search::SearchCore {
  Impl(const Robot& r, const Environment* e, const NSPGParameters& p)
      : SearchCore(r, e, p, p.ik), paper(*this, report), directed(*this, report) {
    report.with_pairs = false;  // the colliding chains are what ν needs
  }

  CollisionReport report;
  search::PaperVelocity paper;
  search::DirectedStrategy directed;
};

PostureGenerator::PostureGenerator(const Robot& robot, const Environment* environment,
                                   const NSPGParameters& parameters)
    : impl_(std::make_unique<Impl>(robot, environment, parameters)) {}

PostureGenerator::~PostureGenerator() = default;

const Robot& PostureGenerator::robot() const { return impl_->robot; }
const NSPGParameters& PostureGenerator::parameters() const { return impl_->params; }
NSPGParameters& PostureGenerator::parameters() { return impl_->params; }

PostureResult PostureGenerator::generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                         const Stance* stability_stance,
                                         const CancellationToken* cancel) {
  Impl& s = *impl_;
  s.begin(stance, stability_stance, q_prev, "NSPG seed q_{i-1}", s.params.ik, cancel);
  if (s.params.strategy == SearchStrategy::Paper) return search::run(s, s.paper, q_prev);
  s.directed.begin(s.params.strategy == SearchStrategy::Hybrid, s.params.stuck_after);
  return search::run(s, s.directed, q_prev);
}

}  // namespace nspg
