#include "nspg/generator/posture_generator.hpp"

#include <limits>

#include "generator/directed_velocity.hpp"
#include "generator/nspg_velocity.hpp"
#include "nspg/core/error.hpp"

namespace nspg {

using search::CandidateState;

const char* toString(SearchStrategy strategy) {
  return strategy == SearchStrategy::Directed ? "directed" : "paper";
}

SearchStrategy searchStrategyFromString(const std::string& name) {
  if (name == "paper") return SearchStrategy::Paper;
  if (name == "directed") return SearchStrategy::Directed;
  throw Error("unknown search strategy '" + name + "' (expected paper or directed)");
}

namespace {

constexpr double kRandomShare = 1.0;    // ρ: the share of the paper's random ν in the directed ν
constexpr long kRandomPeriodEvery = 4;  // every 4th reset period is the paper's alone
constexpr long kMaxPeriods = 8;         // N lengthens up to 8 N while the search progresses

}  // namespace

struct PostureGenerator::Impl : search::SearchCore {
  Impl(const Robot& r, const Environment* e, const NSPGParameters& p)
      : SearchCore(r, e, p, p.ik), directed_nu(r, p.dt), nu_random(r.nv()) {
    report.with_pairs = false;  // the colliding chains are what ν needs
  }

  const std::vector<char>& constrained() const { return stance->constrainedChains(); }
  bool directed() const { return params.strategy == SearchStrategy::Directed; }

  void evaluate(bool met, CandidateState& st, PostureResult& out) {
    SearchCore::evaluate(met, &report, st, out);
  }

  // The paper's ν (§5.2–5.4); the directed strategy keeps it as its random share, nu_random.
  void initialVelocity(const CandidateState& s) {
    search::initialVelocity(robot, params.chains, constrained(), s, params.base_velocity_bound, rng,
                            nu);
    if (!directed()) return;
    ++periods;
    nu_random = nu;
    direct(s);
    period_start = last_iteration;
    period_length = params.reset_every;
    period_progress = directed_nu.progress();
  }
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    if (!directed()) {
      search::updateVelocity(robot, params.chains, constrained(), was, now,
                             params.base_velocity_bound, rng, nu);
      return;
    }
    search::updateVelocity(robot, params.chains, constrained(), was, now,
                           params.base_velocity_bound, rng, nu_random);
    direct(now);
  }
  /// The first reset period and every kRandomPeriodEvery-th are the paper's alone: what the
  /// paper finds near the nominal posture it finds as fast, and the search stays complete.
  bool paperPeriod() const { return periods == 1 || periods % kRandomPeriodEvery == 0; }
  /// ν = ν_dir(q_pose) + ρ ν_random, or ν_random alone in a paper period.
  void direct(const CandidateState& s) {
    if (paperPeriod()) {
      nu = nu_random;
      return;
    }
    directed_nu.compute(q_pose, s.free, s.stable, checker, *stance, *stab, constrained(),
                        params.chains);
    nu = directed_nu.velocity() + kRandomShare * nu_random;
  }
  /// Directed: after an IK failure, a new random share at once (the IK is deterministic).
  void ikFailed() {
    if (!directed() || paperPeriod()) return;
    search::initialVelocity(robot, params.chains, constrained(), current,
                            params.base_velocity_bound, rng, nu_random);
    nu = directed_nu.velocity() + kRandomShare * nu_random;
  }
  /// Directed: the period lengthens by N while progress() decreases, up to kMaxPeriods N.
  bool resetDue(long iteration) {
    if (!directed()) return SearchCore::resetDue(iteration);
    last_iteration = iteration;
    if (iteration == 0 || params.reset_every <= 0) return false;
    if (iteration - period_start < period_length) return false;
    const double now = directed_nu.progress();
    if (!paperPeriod() && now < period_progress - 1e-4 &&
        period_length < kMaxPeriods * params.reset_every) {
      period_length += params.reset_every;
      period_progress = now;
      return false;
    }
    return true;  // initialVelocity starts the next period
  }
  void solved(const IKResult&) {}
  void describe(std::ostream&) const {}

  void beginDirected() {
    directed_nu.setStep(params.dt);
    periods = 0;
    last_iteration = 0;
    period_start = 0;
    period_length = params.reset_every;
    period_progress = std::numeric_limits<double>::infinity();
  }

  CollisionReport report;
  search::DirectedVelocity directed_nu;
  Eigen::VectorXd nu_random;
  long periods = 0, period_start = 0, period_length = 0, last_iteration = 0;
  double period_progress = 0;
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
  s.beginDirected();
  return search::run(s, q_prev);
}

}  // namespace nspg
