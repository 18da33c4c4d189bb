// `nspg plan SCENARIO --out DIR [--planner NAME] [--seed S] [--repetitions R] [--time-limit S]
// [--max-calls N] [--timeout T] [--max-iterations N] [--quiet]`: planScenario on a scenario
// with `planner` and `goal`, a progress line, a summary, DIR/result.json (the paths and the
// planner section) and the viewer beside it. Exit 1 when a plan did not reach its goal.

#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/io/atomic_file.hpp"
#include "nspg/pipeline/pipeline.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "search_options.hpp"
#include "signals.hpp"
#include "transitions_output.hpp"

namespace fs = std::filesystem;

namespace nspg::cli {
namespace {

struct PlanCommandOptions {
  std::string scenario, out, method = "nspg", repetitions;
  SearchOptions search;
  OverrideOptions<PlannerSpec> planner;
  TransitionsOption transitions;
  bool quiet = false, verbose = false;
};

/// A line redrawn in place on a terminal; a line per 25 calls otherwise.
class PlanProgressLine {
 public:
  PlanProgressLine(bool quiet, bool verbose)
      : quiet_(quiet), verbose_(verbose), tty_(isatty(2) == 1) {}
  void update(const PlanRunProgress& e) {
    if (quiet_) return;
    const PlannerStats& s = *e.stats;
    if (verbose_) {
      finish();
      const PostureResult& r = *e.result;
      std::cerr << "plan " << e.repetition + 1 << " call " << s.nspg_calls << ": "
                << (r.success ? "ok" : "FAILED") << " in " << std::fixed << std::setprecision(2)
                << 1e3 * r.time_s << " ms, " << r.iterations << " iterations"
                << (r.success ? "" : " (" + r.message + ")") << std::defaultfloat << "\n";
      return;
    }
    if (!tty_ && s.nspg_calls % 25 != 0) return;
    std::ostringstream line;
    line << "plan " << e.repetition + 1 << "/" << e.repetitions << ": " << s.nspg_calls
         << " NSPG calls (" << s.nspg_successes << " ok), tree " << s.tree_size << ", "
         << std::fixed << std::setprecision(1) << s.planning_time_s << " s";
    if (tty_)
      std::cerr << "\r" << line.str() << "   " << std::flush;
    else
      std::cerr << line.str() << "\n";
    dirty_ = tty_;
  }
  void finish() {
    if (dirty_) std::cerr << "\n";
    dirty_ = false;
  }

 private:
  bool quiet_, verbose_, tty_, dirty_ = false;
};

void printSummary(const RunResult& r) {
  const PlannerSummary& p = *r.planner;
  std::cout << "\n"
            << r.scenario_name << ": " << r.robot.name << ", planner " << p.planner << " ("
            << p.motion << "), " << p.runs.size() << " plan(s)\n";
  for (const auto& run : p.runs) {
    const PlannerStats& s = run.stats;
    std::cout << "  seed " << run.seed << ": " << (s.goal_reached ? "goal reached" : "NO PATH")
              << ", " << run.path_postures << " postures on the path, " << s.nspg_calls
              << " NSPG calls (" << std::fixed << std::setprecision(1)
              << (s.nspg_calls ? 100.0 * static_cast<double>(s.nspg_successes) /
                                     static_cast<double>(s.nspg_calls)
                               : 0.0)
              << " % found), tree " << s.tree_size << ", " << std::setprecision(2)
              << s.planning_time_s << " s" << std::defaultfloat << "\n";
    if (!s.goal_reached) std::cout << "    " << s.message << "\n";
  }
  const SequenceStats& c = p.calls;
  std::cout << std::fixed << "NSPG calls: t " << std::setprecision(4) << c.t_mean_s
            << " s (successful: " << c.t_success_mean_s << " s), i " << std::setprecision(1)
            << c.iterations_mean << ", " << c.success_rate << " % success, %CC " << c.fail_cc_pct
            << ", %CS " << c.fail_cs_pct << std::defaultfloat << "\n";
}

int plan(const PlanCommandOptions& o) {
  PipelineOptions options;
  options.run.method = methodFromString(o.method);
  options.run.repetitions = positiveInt(o.repetitions, "--repetitions");
  options.run.seed = o.search.seedValue();
  options.run.parameters = o.search.overrides();
  options.planner = o.planner.overrides();
  options.transition_repetitions = o.transitions.repetitions();
  checkWritableFolder(o.out);

  Pipeline pipeline = Pipeline::fromScenario(o.scenario);
  pipeline.options() = options;
  for (const auto& w : pipeline.warnings()) std::cerr << "nspg: warning: " << w << "\n";
  pipeline.validate();  // the overrides checked before any work

  PlanProgressLine progress(o.quiet, o.verbose);
  pipeline.setPlanProgress([&](const PlanRunProgress& e) { progress.update(e); });
  pipeline.setTransitionProgress(
      [&](std::size_t done, std::size_t total, const TransitionRecord& t) {
        progress.finish();
        if (const auto line = transitionProgressLine(o.quiet)) line(done, total, t);
      });
  pipeline.setCancel(cancelOnSignals());
  const RunResult& result = pipeline.plan();
  progress.finish();
  const PipelineFiles files = pipeline.write(o.out);
  printWritten(result, files, o.quiet, [&] { printSummary(result); });
  if (!result.planner->goalReached()) {
    for (const auto& run : result.planner->runs)
      if (!run.stats.goal_reached)
        std::cerr << "nspg: seed " << run.seed << ": " << run.stats.message << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "Plan stances to a goal with an OMPL planner, the NSPG validating each (§6.2)");
  auto o = std::make_shared<PlanCommandOptions>();
  cmd->add_option("scenario", o->scenario,
                  "scenario file with 'planner' and 'goal' (docs/planning.md)")
      ->required();
  cmd->add_option("--out", o->out, "output folder (result.json, viewer)")->required();
  cmd->add_option("--method", o->method, "posture generator validating the stances")
      ->check(CLI::IsMember({"nspg", "constrained-ik"}));
  cmd->add_option("--repetitions", o->repetitions, "plans, seeds S, S+1, ... (overrides the file)");
  o->transitions.add(cmd);
  o->search.add(cmd, "seed of the first plan (overrides the file)");
  o->planner.add(cmd, schema::planner(), "planner");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary");
  cmd->add_flag("--verbose", o->verbose, "a line per NSPG call, with why a call failed");
  cmd->callback([o]() {
    const int status = plan(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace nspg::cli
