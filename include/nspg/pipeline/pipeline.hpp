#pragma once
/// \file pipeline.hpp
/// The whole job in one object, in the spirit of OMPL's SimpleSetup: a scenario (or a problem,
/// a one-stance scenario) loaded; its postures generated, or planned when it has a planner;
/// the transitions of the first repetitions checked and repaired; the trajectory made; every
/// output written (result.json, trajectory.json and .csv, the viewer page). `nspg run`,
/// `nspg plan`, the Python module and the benches are this object and their printing.
///
///   nspg::Pipeline p = nspg::Pipeline::fromScenario("scenarios/centauro_corridor.yaml");
///   p.options().run.parameters.set("max_iterations", 2000);  // the one way to override the file
///   p.options().run.parameters.set("timeout", 0.0);
///   p.solve();                               // generate (or plan), then the transitions
///   p.write("out");                          // every output

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nspg/core/cancellation.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/run/run_transitions.hpp"

namespace nspg {

/// Everything a pipeline may override of its file (a PlanOptions: the generator's overrides in
/// `run`, a planning scenario's in the rest), and what it does after the search.
struct PipelineOptions : PlanOptions {
  /// Repetitions whose transitions are checked and repaired, from the first (0: none; more
  /// than there are: all). The first repetition's trajectory is written when checked.
  int transition_repetitions = 1;
  bool write_viewer = true;  ///< the viewer page beside result.json
};

/// What write() wrote (absolute paths; empty when not written) and what it warns about.
struct PipelineFiles {
  std::string result;
  std::string trajectory_json, trajectory_csv;
  double trajectory_duration = 0;      ///< s
  std::size_t trajectory_samples = 0;  ///< over its pieces
  std::string viewer;
  std::size_t viewer_bytes = 0;
  /// The viewer page's missing meshes and warnings, or why it was not written (the result
  /// stays the output).
  std::vector<std::string> warnings;
};

class Pipeline {
 public:
  /// Reads and loads a scenario file; throws nspg::Error naming the file, line and key at fault.
  static Pipeline fromScenario(const std::string& path, const ScenarioReadOptions& read = {});
  /// A problem file (`nspg generate`'s) as a one-stance scenario.
  static Pipeline fromProblem(const std::string& path);
  explicit Pipeline(LoadedScenario scenario);
  ~Pipeline();
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;

  const LoadedScenario& scenario() const;
  PipelineOptions& options();
  const PipelineOptions& options() const;
  /// The robot's and the scenario's warnings (likely mistakes, each naming its file).
  std::vector<std::string> warnings() const;
  /// Does the scenario plan (a `planner:` section)? Then solve() plans, else it generates.
  bool plans() const;
  /// The parameters every call uses: the file's with the options' overrides.
  NSPGParameters parameters() const;

  void setProgress(ProgressCallback progress);          ///< after each call of a run
  void setPlanProgress(PlanProgressCallback progress);  ///< after each call of a plan
  void setTransitionProgress(TransitionProgress progress);
  /// Polled by every step; once cancelled a step throws nspg::Cancelled and write() refuses.
  void setCancel(const CancellationToken* cancel);

  /// The options checked against the scenario before any work (a plan's overrides; throws
  /// nspg::Error naming the option).
  void validate() const;
  /// The postures of the scenario's stances (runScenario; `nspg run`), then the transitions
  /// checked and repaired; the result.
  const RunResult& generate();
  /// The scenario's plan (planScenario; `nspg plan`), then the transitions; the result.
  const RunResult& plan();
  /// plan() when the scenario plans, generate() otherwise.
  const RunResult& solve();
  const RunResult& result() const;  ///< throws nspg::Error before solve()
  /// A repetition's trajectory (its checked transitions, or straight segments).
  RunTrajectory trajectory(int repetition = 0) const;
  /// result.json (atomically) in `dir` (made when missing), the first repetition's trajectory files
  /// when its transitions were checked, and the viewer page (options().write_viewer; a failure is a
  /// warning). Throws nspg::Cancelled, writing nothing, once the token is cancelled.
  PipelineFiles write(const std::string& dir) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
