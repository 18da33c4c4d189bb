// The search strategies side by side on whole runs (issue "One default search"): each file
// (a scenario's stance sequence, or a problem file as a scenario of one stance) run with each
// strategy and seeds 1..S, the runs interleaved (seed, file, strategy) in one process so that the
// machine's load falls on all of them alike; T = 0.5 s unless --timeout. Per file and strategy:
// postures found, t̄ over the successes, and the time per iteration over every call
// (Σ time / Σ iterations, the nominal projection counted as one).
//
// Usage: bench_strategies [FILE...] [--seeds S] [--strategies hybrid,paper,directed]
//                         [--timeout T] [--stances K]
// A strategy "hybrid:K" is the hybrid one with stuck_after K.
// Without files: every shipped scenario that is not a plan, and examples/hard/.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/core/error.hpp"
#include "nspg/run/problem_run.hpp"
#include "nspg/run/run_scenario.hpp"

namespace fs = std::filesystem;

namespace {
using namespace nspg;

struct Tally {
  long calls = 0, found = 0, iterations = 0;
  double time_found = 0, time_all = 0;
  void add(const PostureResult& r) {
    ++calls;
    iterations += r.iterations + 1;
    time_all += r.time_s;
    if (r.success) ++found, time_found += r.time_s;
  }
  void add(const Tally& t) {
    calls += t.calls, found += t.found, iterations += t.iterations;
    time_found += t.time_found, time_all += t.time_all;
  }
  double meanFoundMs() const { return found ? 1e3 * time_found / found : 0; }
  double perIterationUs() const { return iterations ? 1e6 * time_all / iterations : 0; }
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string t; std::getline(in, t, ',');)
    if (!t.empty()) out.push_back(t);
  return out;
}

bool isProblemFile(const fs::path& p) {
  return p.parent_path().filename() == "hard" || p.string().find("witness") != std::string::npos;
}

std::vector<fs::path> defaultFiles() {
  std::vector<fs::path> files;
  const fs::path root(NSPG_SOURCE_DIR);
  for (const auto& e : fs::directory_iterator(root / "scenarios"))
    if (e.path().extension() == ".yaml" &&
        e.path().stem().string().find("plan") == std::string::npos)
      files.push_back(e.path());
  for (const auto& e : fs::directory_iterator(root / "examples" / "hard"))
    if (e.path().extension() == ".yaml" &&
        e.path().stem().string().find("witness") == std::string::npos)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string cell(const Tally& t) {
  std::ostringstream o;
  o << t.found << "/" << t.calls << " (" << std::fixed << std::setprecision(1)
    << 100.0 * static_cast<double>(t.found) / static_cast<double>(std::max(1L, t.calls)) << " %), "
    << std::setprecision(1) << t.meanFoundMs() << " ms, " << std::setprecision(1)
    << t.perIterationUs() << " µs";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  std::vector<std::string> strategies = {"hybrid", "paper", "directed"};
  int seeds = 10;
  double timeout = 0.5;
  std::size_t stances = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--strategies" && i + 1 < argc)
      strategies = split(argv[++i]);
    else if (a == "--timeout" && i + 1 < argc)
      timeout = std::atof(argv[++i]);
    else if (a == "--stances" && i + 1 < argc)
      stances = static_cast<std::size_t>(std::atol(argv[++i]));
    else
      files.push_back(a);
  }
  if (files.empty()) files = defaultFiles();
  try {
    std::vector<LoadedScenario> loaded;
    for (const auto& f : files) {
      ScenarioReadOptions ro;
      ro.stance_limit = stances;
      loaded.push_back(isProblemFile(f) ? loadProblemScenario(f.string())
                                        : loadScenario(f.string(), ro));
    }
    std::map<std::pair<std::size_t, std::string>, Tally> tally;
    for (int seed = 1; seed <= seeds; ++seed) {
      for (std::size_t k = 0; k < loaded.size(); ++k) {
        for (const auto& strategy : strategies) {
          RunOptions o;
          o.seed = static_cast<std::uint64_t>(seed);
          o.repetitions = 1;
          // "hybrid:300": the hybrid strategy with stuck_after 300.
          const auto colon = strategy.find(':');
          o.parameters.set("strategy", strategy.substr(0, colon));
          if (colon != std::string::npos)
            o.parameters.set("stuck_after", std::stoll(strategy.substr(colon + 1)));
          o.parameters.set("timeout", timeout);
          const RunResult r = runScenario(loaded[k], o);
          for (const auto& p : r.postures) tally[{k, strategy}].add(p.result);
        }
      }
      std::cerr << "seed " << seed << " done\n";
    }
    std::cout << "| file |";
    for (const auto& s : strategies) std::cout << " " << s << ": found, t̄ ok, per iteration |";
    std::cout << "\n|---|";
    for (std::size_t s = 0; s < strategies.size(); ++s) std::cout << "---|";
    std::cout << "\n";
    std::map<std::string, Tally> scen, hard;
    for (std::size_t k = 0; k < loaded.size(); ++k) {
      std::cout << "| " << files[k].stem().string() << " |";
      for (const auto& s : strategies) {
        const Tally& t = tally[{k, s}];
        std::cout << " " << cell(t) << " |";
        (loaded[k].place_start ? scen : hard)[s].add(t);  // a problem's q is not placed
      }
      std::cout << "\n";
    }
    for (const auto* group : {&scen, &hard}) {
      if (group->empty()) continue;
      std::cout << "| **" << (group == &scen ? "scenarios" : "problems") << "** |";
      for (const auto& s : strategies) std::cout << " " << cell(group->at(s)) << " |";
      std::cout << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_strategies: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
