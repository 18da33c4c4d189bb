#pragma once
/// \file run/run_transitions.hpp
/// The transitions of a run (Eq. 17, §4; Appendix A): in each of the first repetitions, every
/// two consecutive stances' postures (q_start, taken on σ_0, first) joined by a cubic segment,
/// checked (TransitionChecker) and, where it fails or rolls, repaired (TransitionRepair); where
/// a stance has no posture nothing is interpolated and the trajectory splits. Each found
/// posture of those repetitions gets its clearance. `nspg run` and `nspg plan` call it after
/// generating; the result's `transitions` and the trajectory files come from it.

#include <functional>

#include "nspg/core/cancellation.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/trajectory/trajectory.hpp"
#include "nspg/trajectory/transition_check.hpp"
#include "nspg/trajectory/transition_repair.hpp"

namespace nspg {

struct TransitionRunOptions {
  int repetitions = 1;  ///< the first N repetitions' transitions (0: none; more: all)
  TransitionCheckOptions check;
  TransitionRepairOptions repair;
  double clearance_range = 0.5;  ///< m: each posture's clearance is looked for up to this
  TrajectoryOptions trajectory;  ///< the segments' timing (their durations in the records)
  /// Repetitions checked at once, each on a thread of its own (0: one per core); the records
  /// are the same whatever the number.
  int jobs = 1;
};

/// After each transition: how many are done of how many, and the record (one call at a time,
/// possibly from another thread).
using TransitionProgress =
    std::function<void(std::size_t done, std::size_t total, const TransitionRecord&)>;

/// Fills `result.transitions`, `result.transition_repetitions` and the postures' clearance (the
/// repairs' NSPG calls use the result's parameters and the repetition's seed). Once `cancel` is
/// cancelled it throws nspg::Cancelled within one IK step, `result` left without transitions.
void checkTransitions(const LoadedScenario& scenario, RunResult& result,
                      const TransitionRunOptions& options = {},
                      const TransitionProgress& progress = {},
                      const CancellationToken* cancel = nullptr);

/// A result's transitions counted.
struct TransitionSummary {
  std::size_t interpolated = 0, feasible = 0, splits = 0, waypoints = 0;
  double worst_drift = 0;  ///< m
};
TransitionSummary summarizeTransitions(const RunResult& result);

}  // namespace nspg
