// The transitions of the shipped scenarios (Eq. 17, Appendix A) as `nspg run` makes them: each
// scenario run once (seed 1, default parameters), then checkTransitions (the library's: every
// stance's segment from the previous posture, q_start first, checked at 1 cm and repaired).
// Prints, per scenario: transitions interpolated and feasible after repair, splits, the
// postures inserted by kind, what stays infeasible and why, the worst contact drift, the time
// of checkTransitions, and the check's cost: the feasible transitions' segments checked again,
// their time per sample against one NSPG iteration of the run (t̄_HIK + t̄_CS + t̄_CC; the target
// is at most two). Then the trajectory a robot would play: trajectory.json written, read back and
// audited by forward kinematics (auditTrajectory, apart from the check's code): held contacts'
// drift, joint limits, finite-difference velocities, frame steps. Usage:
// bench_transitions [SCENARIO...]

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <filesystem>
#include <sstream>

#include "bench_stats.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/run/run_transitions.hpp"
#include "nspg/run/trajectory_audit.hpp"

using nspg::bench_stats::median;

namespace {

/// The first clause of a failing check's reasons: its cause.
std::string cause(const std::string& reason) {
  const std::size_t at = reason.find(" s: ");
  const std::string first = reason.substr(at == std::string::npos ? 0 : at + 4, 80);
  for (const char* k : {"collision", "collides", "stable", "contact", "limit", "wheel"})
    if (first.find(k) != std::string::npos) return k;
  return first.substr(0, 40);
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios(argv + 1, argv + argc);
  if (scenarios.empty())
    for (const char* s :
         {"centauro_corridor", "centauro_corridor_cloud", "coman_corridor", "coman_corridor_cloud",
          "talos_corridor", "talos_corridor_cloud", "talos_stairs", "coman_stairs"})
      scenarios.push_back(std::string(NSPG_SOURCE_DIR) + "/scenarios/" + s + ".yaml");
  std::cout << "| scenario | transitions | feasible after repair | splits | postures inserted | "
               "not repaired | worst drift [mm] | checkTransitions [s] | samples | "
               "median check per sample [ms] | NSPG iteration [ms] | ratio |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> audits;
  for (const auto& file : scenarios) {
    const nspg::LoadedScenario sc = nspg::loadScenario(file);
    nspg::RunOptions o;
    o.seed = 1;
    o.repetitions = 1;
    nspg::RunResult r = nspg::runScenario(sc, o);
    const auto t0 = std::chrono::steady_clock::now();
    nspg::checkTransitions(sc, r);
    const double total = seconds(t0);
    const nspg::TransitionSummary s = nspg::summarizeTransitions(r);
    std::map<std::string, int> kinds, left;
    for (const auto& t : r.transitions) {
      for (const auto& w : t.waypoints) ++kinds[w.kind];
      if (t.interpolated && !t.feasible) ++left[cause(t.reason)];
    }
    // The cost: the feasible transitions' segments, checked again.
    nspg::TransitionChecker checker(sc.robot, &sc.environment);
    std::vector<double> per_sample_ms;
    long samples = 0;
    for (const auto& t : r.transitions) {
      if (!t.feasible) continue;
      std::vector<Eigen::VectorXd> q{t.from < 0 ? r.startPosture() : r.postures[t.from].result.q};
      std::vector<const nspg::Stance*> on{t.from < 0 ? &r.postures[t.to].stance
                                                     : &r.postures[t.from].stance};
      for (const auto& w : t.waypoints) {
        q.push_back(w.q);
        on.push_back(&w.stance);
      }
      q.push_back(r.postures[t.to].result.q);
      on.push_back(&r.postures[t.to].stance);
      for (std::size_t k = 1; k < q.size(); ++k) {
        const nspg::CubicSegment seg(sc.robot, q[k - 1], q[k],
                                     nspg::segmentDuration(sc.robot, q[k - 1], q[k]));
        const auto c0 = std::chrono::steady_clock::now();
        const nspg::TransitionCheck c = checker.check(seg, *on[k - 1], *on[k]);
        per_sample_ms.push_back(1e3 * seconds(c0) / c.samples);
        samples += c.samples;
      }
    }
    const double iteration_ms = r.stats.t_hik_ms + r.stats.t_cs_ms + r.stats.t_cc_ms;
    auto list = [](const std::map<std::string, int>& m) {
      std::string out;
      for (const auto& [k, n] : m) out += (out.empty() ? "" : ", ") + k + " " + std::to_string(n);
      return out.empty() ? std::string("–") : out;
    };
    const double check = median(per_sample_ms);
    std::cout << std::fixed << "| " << sc.scenario.name << " | " << s.interpolated << " | "
              << s.feasible << " | " << s.splits << " | " << list(kinds) << " | " << list(left)
              << " | " << std::setprecision(2) << 1e3 * s.worst_drift << " | "
              << std::setprecision(1) << total << " | " << samples << " | " << std::setprecision(3)
              << check << " | " << iteration_ms << " | " << std::setprecision(1)
              << check / iteration_ms << " |" << std::endl;

    // The file a robot plays, read back.
    const auto t1 = std::chrono::steady_clock::now();
    const nspg::RunTrajectory written = nspg::runTrajectory(sc.robot, r);
    const double trajectory_s = seconds(t1);
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("bench_transitions_" + sc.scenario.name);
    std::filesystem::create_directories(dir);
    nspg::writeTrajectoryFiles(sc.robot, written, dir.string());
    const nspg::RunTrajectory back = nspg::readTrajectoryFile((dir / "trajectory.json").string());
    std::filesystem::remove_all(dir);
    const nspg::TrajectoryAudit a = nspg::auditTrajectory(sc.robot, r, back);
    std::ostringstream row;
    row << std::fixed << "| " << sc.scenario.name << " | " << a.samples << " | "
        << std::setprecision(1) << back.duration() << " | " << trajectory_s << " | "
        << std::setprecision(3) << 1e3 * a.worst_drift << " | " << a.drift_over << " | "
        << a.worst_limit << " | " << a.worst_velocity_ratio << " | " << 1e3 * a.worst_step << " |";
    audits.push_back(row.str());
  }
  std::cout << "\n| scenario | trajectory samples | duration [s] | runTrajectory [s] | worst held "
               "drift [mm] | samples > 1 mm | worst beyond a limit | worst speed / limit | "
               "worst frame step [mm] |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : audits) std::cout << row << "\n";
}
