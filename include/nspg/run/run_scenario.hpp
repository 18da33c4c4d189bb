#pragma once
/// \file run/run_scenario.hpp
/// A run of a scenario as a library call: the scenario loaded (robot, environment, q_start),
/// then its stance sequence generated `repetitions` times, each repetition from q_start with
/// a generator seeded `seed + r` (§6.1's runs), into one RunResult with the paper's
/// statistics over every call. `nspg run`, the benches and the bindings all go through it.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/make_generator.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/io/scenario.hpp"
#include "nspg/io/schema.hpp"

namespace nspg {

/// A scenario with everything it needs built: the robot, the environment and q_start, each
/// stance checked against the robot.
struct LoadedScenario {
  Scenario scenario;
  Robot robot;
  Environment environment;
  Eigen::VectorXd q_start;
  /// Contacts that can't work as meant (stanceWarnings), once per frame, naming the file.
  std::vector<std::string> warnings;
  /// q_start stands on the first stance and is placed on it (run/start_placement.hpp); false
  /// for a problem file's q, the posture of the stance before (NSPG(q_{i-1}, σ_i) as given).
  bool place_start = true;
};

/// Reads and loads a scenario file (`options.stance_limit` K > 0: only its first K stances are
/// made). Throws nspg::Error naming the file, line and key at fault; what is valid but likely a
/// mistake is in `scenario.warnings`.
LoadedScenario loadScenario(const std::string& path, const ScenarioReadOptions& options = {});

/// What a run may override of its scenario file.
struct RunOptions {
  Method method = Method::NSPG;
  std::optional<int> repetitions;
  std::optional<std::uint64_t> seed;
  /// The file's parameters overridden, each checked when set (any key of schema::parameters()
  /// but `seed`: `parameters.set("timeout", 0.0)`). `ik_backend` is the IK's QP backend for
  /// either method: the NSPG's `parameters.ik.backend`, the baseline's `constrained_ik.backend`.
  schema::ParameterOverrides parameters;
  /// The constrained-IK baseline's options (Method::ConstrainedIK only).
  ConstrainedIKOptions constrained_ik;
  /// Repetitions run at once, each on a thread of its own (0: one per core); a repetition's
  /// stances stay in order, and the result is the same whatever the number (T = 0, a budget).
  int jobs = 1;
};

/// One call done: which, of how many, and its result.
struct RunProgress {
  int repetition = 0, repetitions = 1;
  std::size_t index = 0, stances = 0;  ///< the stance's index, and stances per repetition
  std::size_t done = 0, total = 0;     ///< calls done so far (this one included), and in all
  const PostureResult* result = nullptr;
};

/// Called after every NSPG call, one call at a time (under the run's lock), possibly from a
/// thread other than the caller's: the callback needs no locking of its own.
using ProgressCallback = std::function<void(const RunProgress&)>;

/// The parameters a run uses: the scenario's, with `options`' overrides and seed.
NSPGParameters runParameters(const Scenario& scenario, const RunOptions& options);
/// The constrained-IK baseline's options a run uses: `options.constrained_ik` with
/// the override of `ik_backend` in force.
ConstrainedIKOptions constrainedIKOptions(const RunOptions& options);

/// Generates the scenario's postures. `cancel` is polled by the search (before every
/// iteration and IK step): once cancelled, the run stops within one IK step and throws
/// nspg::Cancelled; no partial result is returned.
RunResult runScenario(const LoadedScenario& scenario, const RunOptions& options = {},
                      const ProgressCallback& progress = {},
                      const CancellationToken* cancel = nullptr);

}  // namespace nspg
