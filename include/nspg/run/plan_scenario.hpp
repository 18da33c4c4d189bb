#pragma once
/// \file run/plan_scenario.hpp
/// A plan of a scenario as a library call (`nspg plan`): its `planner` and `goal` run
/// `repetitions` times, repetition r seeded `seed + r`, into one RunResult whose postures are
/// each plan's path and whose `planner` section has what each plan did and the paper's
/// statistics over every NSPG call (§6.2, Table 3).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "nspg/core/cancellation.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/run/run_scenario.hpp"

namespace nspg {

/// What a plan may override of its scenario file.
struct PlanOptions {
  RunOptions run;  ///< the method, repetitions, seed, the generator's parameters
  /// The file's `planner:` overridden (any overridable key of schema::planner(), by its
  /// override name: `planner.set("time_limit", 0.0)`, `planner.set("planner", "est")`).
  schema::PlannerOverrides planner;
};

/// After every NSPG call of a plan.
struct PlanRunProgress {
  int repetition = 0, repetitions = 1;
  const PlannerStats* stats = nullptr;
  const PostureResult* result = nullptr;
};
using PlanProgressCallback = std::function<void(const PlanRunProgress&)>;

/// The planner spec a plan uses: the scenario's with `options`' overrides (checked; throws
/// nspg::Error naming the option). Throws when the scenario has no `planner`.
PlannerSpec planSpec(const Scenario& scenario, const PlanOptions& options);

/// Plans the scenario. `cancel` stops the plan within one IK step; it then throws
/// nspg::Cancelled and returns nothing. A plan that does not reach its goal is in the result
/// (goal_reached false, its nearest state's path, the reason), not an exception.
RunResult planScenario(const LoadedScenario& scenario, const PlanOptions& options = {},
                       const PlanProgressCallback& progress = {},
                       const CancellationToken* cancel = nullptr);

}  // namespace nspg
