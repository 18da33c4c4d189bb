#pragma once
// Private: the directed strategy's null-space velocity (docs/design.md, "Search strategies"):
// ν = ν_dir(q_pose) + ρ ν_random, ν_random the paper's ν (PaperVelocity's rules), ν_dir the
// colliding links pushed out along their witness points and the CoM toward the support
// (DirectedVelocity); every kRandomPeriodEvery-th reset period the paper's alone; a period
// lengthened while the search progresses; a new random share after an IK failure.

#include <limits>

#include "generator/directed_velocity.hpp"
#include "generator/paper_velocity.hpp"

namespace nspg::search {

class DirectedStrategy : public PaperVelocity {
 public:
  DirectedStrategy(SearchCore& core, CollisionReport& report)
      : PaperVelocity(core, report),
        directed_(core.robot, core.params.dt),
        nu_random_(core.robot.nv()) {
    // A constrained chain moves through the base here (its push), whatever reshape_constrained
    // says: with random joint velocities on it the directed search no longer crouched Solo12
    // under examples/hard's ceiling within 5000 iterations (82 without; design.md).
    reshape_allowed_ = false;
  }

  /// generate()'s prologue: the step and the periods of a new call.
  void begin() {
    directed_.setStep(s_.params.dt);
    periods_ = 0;
    last_iteration_ = 0;
    period_start_ = 0;
    period_length_ = s_.params.reset_every;
    period_progress_ = std::numeric_limits<double>::infinity();
  }

  void initialVelocity(const CandidateState& st) {
    draw(st, s_.nu);
    ++periods_;
    nu_random_ = s_.nu;
    direct(st);
    period_start_ = last_iteration_;
    period_length_ = s_.params.reset_every;
    period_progress_ = directed_.progress();
  }
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    adapt(was, now, nu_random_);
    direct(now);
  }
  /// After an IK failure, a new random share at once (the IK is deterministic).
  void ikFailed() {
    if (paperPeriod()) return;
    draw(s_.current, nu_random_);
    s_.nu = directed_.velocity() + kRandomShare * nu_random_;
  }
  /// The period lengthens by N while progress() decreases, up to kMaxPeriods N.
  bool resetDue(long iteration) {
    last_iteration_ = iteration;
    if (iteration == 0 || s_.params.reset_every <= 0) return false;
    if (iteration - period_start_ < period_length_) return false;
    const double now = directed_.progress();
    if (!paperPeriod() && now < period_progress_ - 1e-4 &&
        period_length_ < kMaxPeriods * s_.params.reset_every) {
      period_length_ += s_.params.reset_every;
      period_progress_ = now;
      return false;
    }
    return true;  // initialVelocity starts the next period
  }

 private:
  static constexpr double kRandomShare = 1.0;    // ρ: the random share of the directed ν
  static constexpr long kRandomPeriodEvery = 4;  // every 4th reset period is the paper's alone
  static constexpr long kMaxPeriods = 8;         // N lengthens up to 8 N while progressing

  /// The first reset period and every kRandomPeriodEvery-th are the paper's alone: what the
  /// paper finds near the nominal posture it finds as fast, and the search stays complete.
  bool paperPeriod() const { return periods_ == 1 || periods_ % kRandomPeriodEvery == 0; }
  /// ν = ν_dir(q_pose) + ρ ν_random, or ν_random alone in a paper period.
  void direct(const CandidateState& st) {
    if (paperPeriod()) {
      s_.nu = nu_random_;
      return;
    }
    directed_.compute(s_.q_pose, st.free, st.stable, s_.checker, *s_.stance, *s_.stab,
                      constrained(), s_.params.chains);
    s_.nu = directed_.velocity() + kRandomShare * nu_random_;
  }

  DirectedVelocity directed_;
  Eigen::VectorXd nu_random_;
  long periods_ = 0, period_start_ = 0, period_length_ = 0, last_iteration_ = 0;
  double period_progress_ = 0;
};

}  // namespace nspg::search
