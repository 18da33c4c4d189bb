#pragma once
// `--transitions N|all|none` of `nspg run` and `nspg plan`: the first N repetitions'
// transitions checked and repaired (run/run_transitions.hpp) before result.json is written,
// then trajectory.json and trajectory.csv of the first repetition beside it.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>

#include "nspg/core/input_limits.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/run/run_transitions.hpp"
#include "signals.hpp"

namespace nspg::cli {

struct TransitionsOption {
  std::string value = "1";

  void add(CLI::App* cmd) {
    cmd->add_option("--transitions", value,
                    "repetitions whose transitions are checked and repaired, from the first: "
                    "N, all or none (default 1); the first's trajectory is written")
        ->capture_default_str();
  }
  int repetitions() const {
    if (value == "none") return 0;
    if (value == "all") return std::numeric_limits<int>::max();
    return static_cast<int>(
        limits::parseUnsigned(value, std::numeric_limits<int>::max(), "--transitions"));
  }
};

/// The transitions into `result`, with a line of progress on stderr unless quiet.
inline void checkRunTransitions(const LoadedScenario& sc, RunResult& result, int repetitions,
                                int jobs, bool quiet) {
  if (repetitions == 0) return;
  TransitionRunOptions options;
  options.repetitions = repetitions;
  options.jobs = jobs;
  checkTransitions(
      sc, result, options,
      [&](std::size_t done, std::size_t total, const TransitionRecord&) {
        if (!quiet)
          std::cerr << "\rnspg: transitions " << done << "/" << total << (done == total ? "\n" : "")
                    << std::flush;
      },
      cancelOnSignals());
}

/// The transitions' summary line, and the first repetition's trajectory files.
inline void writeTrajectoryBeside(const RunResult& result, const LoadedScenario& sc,
                                  const std::filesystem::path& dir, bool quiet) {
  if (result.transition_repetitions == 0) return;
  const TransitionSummary s = summarizeTransitions(result);
  if (!quiet)
    std::cout << "transitions: " << s.feasible << " of " << s.interpolated << " feasible at a "
              << result.transition_resolution * 100 << " cm resolution (" << s.waypoints
              << " postures inserted, " << s.splits << " split(s) at missing postures)"
              << "\n";
  const RunTrajectory t = runTrajectory(sc.robot, result, 0);
  writeTrajectoryFiles(sc.robot, t, dir.string());
  std::cout << "wrote "
            << std::filesystem::absolute(dir / "trajectory.json").lexically_normal().string()
            << " and trajectory.csv (" << std::defaultfloat << std::setprecision(4) << t.duration()
            << " s at " << t.options.rate << " Hz)\n";
}

}  // namespace nspg::cli
