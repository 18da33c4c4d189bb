#pragma once
// Private: the directed strategy's null-space velocity (docs/design.md, "Search strategies"):
// ν = ν_dir(q_pose) + ρ ν_random, ν_random the paper's ν (PaperVelocity's rules), ν_dir the
// colliding links pushed out along their witness points and the CoM toward the support
// (DirectedVelocity); every kRandomPeriodEvery-th reset period the paper's alone; a period
// lengthened while the search progresses; a new random share after an IK failure.
// The hybrid strategy is the paper's search, unchanged, until its IK has taken `stuck_after`
// steps, then this one while stuck deep (docs/design.md, "Search strategies").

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

  /// generate()'s prologue: the step and the periods of a new call; `hybrid`: the paper's
  /// search alone until its IK has taken `paper_steps` steps, then the pushes when stuck deep.
  void begin(bool hybrid, long paper_steps) {
    hybrid_ = hybrid;
    paper_steps_ = hybrid ? paper_steps : 0;
    ik_steps_ = 0;
    deep_periods_ = 0;
    paper_period_ = true;
    directed_.setStep(s_.params.dt);
    periods_ = 0;
    last_iteration_ = 0;
    ik_at_pose_ = true;
    period_start_ = 0;
    period_length_ = s_.params.reset_every;
    period_progress_ = std::numeric_limits<double>::infinity();
  }

  void initialVelocity(const CandidateState& st) {
    period_start_ = last_iteration_;
    ++periods_;
    const bool pushed = decidePeriod(st);
    // The hybrid's paper periods are the paper's search, reshape_constrained included.
    reshape_allowed_ = hybrid_ && paper_period_;
    draw(st, s_.nu);
    nu_random_ = s_.nu;
    direct(st, pushed);
    period_length_ = s_.params.reset_every;
    period_progress_ = directed_.progress();
  }
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    adapt(was, now, nu_random_);
    direct(now);
  }
  void solved(const IKResult& r) {
    ik_at_pose_ = true;
    ik_steps_ += r.iterations;
  }
  /// After an IK failure, a new random share at once (the IK is deterministic).
  void ikFailed() {
    ik_at_pose_ = false;  // q_pose stays the seed; the IK holds the failed solve's kinematics
    if (paperPeriod()) return;
    draw(s_.current, nu_random_);
    direct(s_.current, true);  // the same ν_dir: the candidate has not changed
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

  static constexpr double kDeep = 0.01;         // m: the hybrid pushes only when stuck deeper
  static constexpr long kHybridPaperEvery = 2;  // every 2nd deep period is the paper's alone

  bool paperPeriod() const { return paper_period_; }
  /// Whether the period that starts at candidate `st` is the paper's alone. Directed: the
  /// first and every kRandomPeriodEvery-th (what the paper finds near the nominal posture it
  /// finds as fast, and the search stays complete). Hybrid: every period that starts before
  /// the call's IK has taken paper_steps_ steps; after them, a period whose candidate is stuck
  /// less than kDeep deep (progress(): its deepest penetration, plus its CoM's distance to the
  /// support when unstable), and every kHybridPaperEvery-th of the deep ones. Returns whether
  /// it computed ν_dir at `st` (it does to measure the depth).
  bool decidePeriod(const CandidateState& st) {
    if (!hybrid_) {
      paper_period_ = periods_ == 1 || periods_ % kRandomPeriodEvery == 0;
      return false;
    }
    if (ik_steps_ < paper_steps_) {
      paper_period_ = true;
      return false;
    }
    computeDirected(st);
    paper_period_ = directed_.progress() < kDeep || ++deep_periods_ % kHybridPaperEvery == 0;
    return true;
  }
  void computeDirected(const CandidateState& st) {
    directed_.compute(s_.q_pose, ik_at_pose_ ? &s_.ik.data() : nullptr, st.free, st.stable,
                      s_.checker, *s_.stance, *s_.stab, constrained(), s_.params.chains);
  }
  /// ν = ν_dir(q_pose) + ρ ν_random, or ν_random alone in a paper period; `computed`: ν_dir
  /// is already this candidate's.
  void direct(const CandidateState& st, bool computed = false) {
    if (paperPeriod()) {
      s_.nu = nu_random_;
      return;
    }
    if (!computed) computeDirected(st);
    s_.nu = directed_.velocity() + kRandomShare * nu_random_;
  }

  DirectedVelocity directed_;
  Eigen::VectorXd nu_random_;
  long periods_ = 0, period_start_ = 0, period_length_ = 0, last_iteration_ = 0;
  bool hybrid_ = false;
  bool paper_period_ = true;  ///< the current period is the paper's alone
  long paper_steps_ = 0;      ///< hybrid: IK steps of the paper's search alone
  long ik_steps_ = 0;         ///< hybrid: IK steps of this call so far
  long deep_periods_ = 0;     ///< hybrid: periods begun stuck deeper than kDeep
  bool ik_at_pose_ = true;    ///< the IK's kinematics are q_pose's (not after an IK failure)
  double period_progress_ = 0;
};

}  // namespace nspg::search
