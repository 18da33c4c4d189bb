#pragma once
/// \file run/problem_run.hpp
/// A problem file (io/problem.hpp) as a library call, what `nspg generate` does: the file read,
/// its robot, environment and q built and checked, then one NSPG call from q onto its stance.
/// The bindings and generateBatch (run/batch.hpp) start from it.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/run/run_scenario.hpp"

namespace nspg {

/// A problem with everything it needs built. The robot and the environment are shared (never
/// changed once loaded): copies of a problem, and problems made from one, use the same ones.
struct LoadedProblem {
  ProblemFile file;
  std::shared_ptr<const Robot> robot;
  std::shared_ptr<const Environment> environment;
  Eigen::VectorXd q;  ///< q_{i−1}: the seed posture
  /// The file's `parameters`; what a call uses (change them to override the file's).
  NSPGParameters parameters;
  /// The stance's warnings ("FILE: ...", stanceWarnings), for the caller to show; the file's
  /// own (a search without timeout or budget) are in `file.warnings`.
  std::vector<std::string> warnings;
};

/// Reads a problem file and loads its robot, environment and q; throws nspg::Error naming the
/// file, line and key at fault.
LoadedProblem loadProblem(const std::string& path);

/// NSPG(q, σ) of the problem with its `parameters` (what `nspg generate FILE` prints). The
/// search polls `cancel`; a cancelled call returns with `cancelled` set.
PostureResult generateProblem(const LoadedProblem& problem,
                              const CancellationToken* cancel = nullptr);

/// A problem file as a scenario of one stance: its q the start posture, its stance σ_1, its
/// obstacles and parameters, named after the file's stem, one repetition. runScenario of it
/// with seed s and R repetitions makes the R postures `nspg generate FILE --seed s + r` makes,
/// as one result (result.json, merged, drawn like any run's). Throws what loadProblem throws.
LoadedScenario loadProblemScenario(const std::string& path);

}  // namespace nspg
