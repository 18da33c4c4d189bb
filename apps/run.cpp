// `nspg run SCENARIO --out DIR [--method nspg|constrained-ik] [--repetitions R] [--seed S]
// [--timeout T] [--max-iterations N] [--limit K] [--jobs J] [--strict] [--quiet]`: runScenario on a
// scenario file, a progress bar, a summary like the paper's Table 3, DIR/result.json and the
// viewer beside it.

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/io/atomic_file.hpp"
#include "nspg/pipeline/pipeline.hpp"
#include "progress.hpp"
#include "search_options.hpp"
#include "signals.hpp"
#include "transitions_output.hpp"

namespace fs = std::filesystem;

namespace nspg::cli {
namespace {

struct RunCommandOptions {
  std::string scenario, out, method = "nspg", repetitions, limit, max_stances, jobs;
  SearchOptions search;
  TransitionsOption transitions;
  bool strict = false, quiet = false;
};

void printSummary(const RunResult& r, std::size_t stances) {
  const NSPGParameters& p = r.parameters;
  const SequenceStats& s = r.stats;
  std::cout << std::fixed << "\n"
            << r.scenario_name << ": " << r.robot.name << ", " << stances << " stances x "
            << r.repetitions << " repetition(s), method " << r.method << "\n\n"
            << "   dt     N    T [s]   t [s]     t_HIK [ms]  t_CS [ms]  t_CC [ms]  i       "
               "% success  %CC    %CS\n"
            << std::setprecision(3) << std::setw(7) << p.dt << std::setw(5) << p.reset_every
            << std::setw(8) << std::setprecision(2) << p.timeout << std::setprecision(4)
            << std::setw(10) << s.t_mean_s << std::setw(12) << s.t_hik_ms << std::setw(11)
            << s.t_cs_ms << std::setw(11) << s.t_cc_ms << std::setprecision(1) << std::setw(8)
            << s.iterations_mean << std::setw(11) << s.success_rate << std::setw(7) << s.fail_cc_pct
            << std::setw(7) << s.fail_cs_pct << "\n\n"
            << std::defaultfloat;
  std::cout << "t: mean time per call (Eq. 22); i: mean NSPG iterations per call; %CC / %CS: "
               "collision / stability failures per failed candidate (Table 2)\n";
  if (r.failed() > 0)
    std::cout << r.failed() << " posture(s) not found (see result.json 'message')\n";
  else
    std::cout << "every posture found\n";
}

int run(const RunCommandOptions& o) {
  // Every option is checked, and the output folder found writable, before any work.
  RunOptions options;
  options.method = methodFromString(o.method);
  options.repetitions = positiveInt(o.repetitions, "--repetitions");
  options.seed = o.search.seedValue();
  options.parameters = o.search.overrides();
  if (!o.jobs.empty())
    options.jobs = static_cast<int>(limits::parseInteger(o.jobs, 0, 1024, "--jobs"));
  ScenarioReadOptions read;
  if (const auto k = positiveInt(o.limit, "--limit"))
    read.stance_limit = static_cast<std::size_t>(*k);
  if (const auto m = positiveInt(o.max_stances, "--max-stances"))
    read.max_stances = static_cast<std::size_t>(*m);
  const int transition_repetitions = o.transitions.repetitions();
  checkWritableFolder(o.out);

  Pipeline pipeline = Pipeline::fromScenario(o.scenario, read);
  pipeline.options().run = options;
  pipeline.options().transition_repetitions = transition_repetitions;
  for (const auto& w : pipeline.warnings()) std::cerr << "nspg: warning: " << w << "\n";
  const NSPGParameters params = pipeline.parameters();
  if (const auto w = limits::budgetWarning(params.timeout, params.max_iterations))
    std::cerr << "nspg: warning: " << *w << " (Ctrl-C stops it)\n";

  const LoadedScenario& sc = pipeline.scenario();
  const int repetitions = options.repetitions.value_or(sc.scenario.repetitions);
  Progress progress(sc.scenario.stances.size() * static_cast<std::size_t>(repetitions), o.quiet);
  pipeline.setProgress([&](const RunProgress& e) {
    progress.update(e.repetition, e.repetitions, e.index, e.stances, e.result->success,
                    e.result->time_s, e.result->iterations, e.result->message);
  });
  pipeline.setTransitionProgress(transitionProgressLine(o.quiet));
  pipeline.setCancel(cancelOnSignals());
  const RunResult& result = pipeline.generate();
  const PipelineFiles files = pipeline.write(o.out);
  printWritten(result, files, o.quiet, [&] { printSummary(result, sc.scenario.stances.size()); });
  return result.failed() > 0 && o.strict ? 1 : 0;
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Generate the postures of a scenario (a stance sequence)");
  auto o = std::make_shared<RunCommandOptions>();
  cmd->add_option("scenario", o->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  cmd->add_option("--out", o->out, "output folder (result.json)")->required();
  cmd->add_option("--method", o->method, "posture generator")
      ->check(CLI::IsMember({"nspg", "constrained-ik"}));
  cmd->add_option("--repetitions", o->repetitions, "overrides the file's repetitions (>= 1)");
  o->transitions.add(cmd);
  o->search.add(cmd, "seed of the first repetition (overrides the file)");
  cmd->add_option("--limit", o->limit, "only the first N stances (N >= 1)");
  cmd->add_option("--max-stances", o->max_stances,
                  "the most stances a scenario may expand to (default 100000)");
  cmd->add_option("--jobs", o->jobs,
                  "repetitions run at once, one thread each (0: one per core; default 1)");
  cmd->add_flag("--strict", o->strict, "exit with status 1 when a posture is not found");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary");
  cmd->callback([o]() {
    const int status = run(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace nspg::cli
