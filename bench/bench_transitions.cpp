// The transition check (Eq. 17) on the shipped walking scenarios: each scenario run once
// (seed 1, default parameters), then every segment between consecutive found postures whose
// stances share contacts is interpolated (smallest duration), sampled at 1 cm and checked as
// TransitionChecker reads Eq. 17 (on the first stance until the end). Prints, per scenario:
// segments, feasible before any repair (the first segment, from q_start, is left out: its stance is
// the scenario's, not a run's posture), the first failure causes, samples per segment, the check's
// time per sample against one NSPG iteration of the run (t̄_HIK + t̄_CS + t̄_CC; the target is at most
// two), and the worst contact drift before and after projection. Usage: bench_transitions
// [SCENARIO...]

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/posture_generator.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/trajectory/transition_repair.hpp"

using nspg::bench_stats::median;

namespace {

/// The first clause of a check's reasons: its cause.
std::string cause(const std::string& reasons) {
  const std::string first = reasons.substr(0, reasons.find(';'));
  for (const char* k : {"collision", "collides", "stable", "contact", "limit"})
    if (first.find(k) != std::string::npos) return k;
  return first.substr(0, 40);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios(argv + 1, argv + argc);
  if (scenarios.empty())
    for (const char* s : {"coman_corridor", "coman_corridor_cloud", "talos_corridor",
                          "talos_corridor_cloud", "talos_stairs", "coman_stairs"})
      scenarios.push_back(std::string(NSPG_SOURCE_DIR) + "/scenarios/" + s + ".yaml");
  std::cout << "| scenario | segments | feasible | first failures | feasible after repair | "
               "postures inserted | not repaired | median samples | "
               "median check per sample [ms] | NSPG iteration [ms] | ratio | worst drift "
               "before [mm] | worst drift after [mm] "
               "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& file : scenarios) {
    const nspg::LoadedScenario sc = nspg::loadScenario(file);
    nspg::RunOptions o;
    o.seed = 1;
    o.repetitions = 1;
    const nspg::RunResult r = nspg::runScenario(sc, o);
    nspg::TransitionChecker checker(sc.robot, &sc.environment);
    nspg::PostureGenerator generator(sc.robot, &sc.environment, r.parameters);
    nspg::TransitionRepair repair(checker, generator);
    int segments = 0, feasible = 0, repaired = 0, inserted = 0;
    std::map<std::string, int> unrepaired;
    std::map<std::string, int> failures;
    std::vector<double> samples, per_sample_ms;
    double before = 0, after = 0;
    Eigen::VectorXd previous = sc.q_start;
    const nspg::PostureRecord* before_p = nullptr;
    for (const auto& p : r.postures) {
      if (!p.result.success) {
        before_p = nullptr;  // the trajectory splits at a stance without a posture
        continue;
      }
      const nspg::CubicSegment seg(sc.robot, previous, p.result.q,
                                   nspg::minimumCubicDuration(sc.robot, previous, p.result.q));
      previous = p.result.q;
      const nspg::PostureRecord* from = before_p;
      before_p = &p;
      if (!from) continue;  // the start posture's own stance is not in the run
      const auto t0 = std::chrono::steady_clock::now();
      const nspg::TransitionCheck t = checker.check(seg, from->stance, p.stance);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      ++segments;
      feasible += t.feasible;
      if (!t.feasible) {
        ++failures[cause(t.reason)];
        const nspg::RepairedTransition rt =
            repair.repair(seg.start(), from->stance, p.result.q, p.stance);
        repaired += rt.feasible;
        inserted += rt.inserted;
        if (!rt.feasible) ++unrepaired[cause(rt.reason.substr(rt.reason.find(": ") + 2))];
      }
      samples.push_back(t.samples);
      per_sample_ms.push_back(ms / t.samples);
      before = std::max(before, t.worst_drift_before);
      after = std::max(after, t.worst_drift);
    }
    const double iteration_ms = r.stats.t_hik_ms + r.stats.t_cs_ms + r.stats.t_cc_ms;
    std::string why;
    for (const auto& [k, n] : failures)
      why += (why.empty() ? "" : ", ") + k + " " + std::to_string(n);
    std::string left;
    for (const auto& [k, n] : unrepaired)
      left += (left.empty() ? "" : ", ") + k + " " + std::to_string(n);
    const double check = median(per_sample_ms);
    std::cout << std::fixed << "| " << sc.scenario.name << " | " << segments << " | " << feasible
              << " | " << (why.empty() ? "–" : why) << " | " << feasible + repaired << " | "
              << inserted << " | " << (left.empty() ? "–" : left) << " | " << std::setprecision(0)
              << median(samples) << " | " << std::setprecision(3) << check << " | " << iteration_ms
              << " | " << std::setprecision(1) << check / iteration_ms << " | "
              << std::setprecision(2) << 1e3 * before << " | " << 1e3 * after << " |" << std::endl;
  }
}
