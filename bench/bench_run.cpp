// What a user waits for in `nspg run SCENARIO`: each phase of a run through the library
// (loading the scenario, the robot and the environment; generating; writing result.json;
// writing the viewer) timed in one process, then the whole `nspg run` command's wall time.
// Caches warm (the first, cold repetition is reported apart). Medians over the repetitions.
// Usage: bench_run [SCENARIO] [--repetitions R] [--cli PATH]

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/viewer/viewer_page.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using nspg::bench_stats::median;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario = std::string(NSPG_SOURCE_DIR) + "/scenarios/centauro_corridor.yaml";
  std::string cli = std::string(NSPG_BINARY_DIR) + "/nspg";
  int reps = 7;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repetitions" && i + 1 < argc)
      reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--cli" && i + 1 < argc)
      cli = argv[++i];
    else
      scenario = a;
  }
  const fs::path out = fs::temp_directory_path() / "nspg-bench-run";
  fs::create_directories(out);
  std::vector<double> load, generate, result, viewer, total, command;
  for (int r = 0; r <= reps; ++r) {  // r = 0: the first, possibly cold, repetition
    const auto t0 = Clock::now();
    const nspg::LoadedScenario sc = nspg::loadScenario(scenario);
    const double t_load = since(t0);
    const auto t1 = Clock::now();
    const nspg::RunResult run = nspg::runScenario(sc);
    const double t_gen = since(t1);
    const auto t2 = Clock::now();
    nspg::writeResultFile(run, (out / "result.json").string());
    const double t_res = since(t2);
    const auto t3 = Clock::now();
    nspg::viewer::writeViewer(run, sc.robot, sc.environment, out);
    const double t_view = since(t3);
    if (r == 0) {
      std::cout << "first repetition (caches as found): " << std::fixed << std::setprecision(3)
                << since(t0) << " s\n";
      continue;
    }
    load.push_back(t_load);
    generate.push_back(t_gen);
    result.push_back(t_res);
    viewer.push_back(t_view);
    total.push_back(since(t0));
  }
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    const std::string cmd =
        cli + " run " + scenario + " --quiet --out " + (out / "cli").string() + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "bench_run: '" << cmd << "' failed\n";
      return 1;
    }
    command.push_back(since(t0));
  }
  std::cout << "\n"
            << fs::path(scenario).filename().string() << ", " << reps
            << " repetitions, caches warm, medians [s]\n\n"
            << "| phase | time [s] |\n|---|---|\n"
            << std::fixed << std::setprecision(3) << "| load (scenario, robot, environment) | "
            << median(load) << " |\n"
            << "| generation (runScenario) | " << median(generate) << " |\n"
            << "| result.json | " << median(result) << " |\n"
            << "| viewer (index.html, scene.js, nspg-viewer.js) | " << median(viewer) << " |\n"
            << "| all four, in one process | " << median(total) << " |\n"
            << "| `nspg run` command, wall | " << median(command) << " |\n";
  return 0;
}
