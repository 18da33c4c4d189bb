#pragma once
// `--transitions N|all|none` of `nspg run` and `nspg plan`: the first N repetitions'
// transitions checked and repaired by the pipeline before result.json is written, then
// trajectory.json and trajectory.csv of the first repetition beside it; what was written.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>

#include <functional>

#include "nspg/core/input_limits.hpp"
#include "nspg/pipeline/pipeline.hpp"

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

/// A line of progress on stderr per checked transition, unless quiet.
inline TransitionProgress transitionProgressLine(bool quiet) {
  if (quiet) return {};
  return [](std::size_t done, std::size_t total, const TransitionRecord&) {
    std::cerr << "\rnspg: transitions " << done << "/" << total << (done == total ? "\n" : "")
              << std::flush;
  };
}

/// What a pipeline wrote, as `nspg run` and `nspg plan` print it: result.json, the
/// transitions' summary line and the trajectory files, the viewer page; its warnings on stderr.
inline void printWritten(const RunResult& result, const PipelineFiles& files, bool quiet,
                         const std::function<void()>& summary) {
  if (!quiet) summary();
  std::cout << "wrote " << files.result << "\n";
  if (!files.trajectory_json.empty()) {
    const TransitionSummary s = summarizeTransitions(result);
    if (!quiet)
      std::cout << "transitions: " << s.feasible << " of " << s.interpolated << " feasible at a "
                << result.transition_resolution * 100 << " cm resolution (" << s.waypoints
                << " postures inserted, " << s.splits << " split(s) at missing postures)"
                << "\n";
    std::cout << "wrote " << files.trajectory_json << " and trajectory.csv (" << std::defaultfloat
              << std::setprecision(4) << files.trajectory_duration << " s, "
              << files.trajectory_samples << " checked samples)\n";
  }
  for (const auto& w : files.warnings) std::cerr << "nspg: warning: " << w << "\n";
  if (!files.viewer.empty())
    std::cout << "wrote " << files.viewer << " (viewer, " << files.viewer_bytes / 1024 << " KiB)\n";
}

}  // namespace nspg::cli
