// The paper's experiments (§6) on the shipped scenarios, printed as tables:
//   Table 3 / Table 2: each corridor scenario, T ∈ {0.5, 1, 2} s, dt = 0.005, N = 10, over
//     seeds 1..S: t̄ (Eq. 22), t̄_HIK, t̄_CS, t̄_CC, ī, % success, %CC, %CS;
//   Table 4: NSPG against the constrained-IK baseline on the bipeds' point-cloud corridor,
//     T = 1 s, side by side, then paired per stance (same seed, same stance index) over the
//     stances both solve: the median of the per-stance time ratio baseline / NSPG;
//   §6.1: the stairs, S runs: all 18 postures found, total time per run.
// Usage: bench_experiments [--scenarios DIR] [--seeds S] [--table3] [--table4] [--stairs]
//        [--only NAME] [--ik-backend B] [--cik-backend B] [--bound-scaling K] [--no-self-rows]
// (no table flag: all three). Table 4's options: --ik-backend puts both methods' IK on QP
// backend B (qpoases, eiquadprog, proxqp; default: each its own, the NSPG eiquadprog, the
// baseline qpoases), --cik-backend the baseline's only; --bound-scaling sets the baseline's
// damper gain to ξ = K (d_i − d_s) (OpenSoT's bound scaling; the authors' 0.1; default ξ =
// 0.05 m, K = 0.556); --no-self-rows leaves the damper's self-collision rows out. Scenarios
// whose robot files are absent are skipped with a note.

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/core/error.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/run/run_scenario.hpp"

namespace fs = std::filesystem;
using namespace nspg;

using nspg::bench_stats::median;

namespace {

using Loaded = LoadedScenario;

struct Runs {
  std::vector<PostureResult> calls;  ///< every call of every seed
  std::vector<double> run_time_s;    ///< Σ t_i per seed
  std::vector<double> run_t_mean_s;  ///< t̄ per seed
  std::vector<int> run_found;        ///< postures found per seed
};

/// The scenario run with seeds 1..S (runScenario's repetitions: repetition r has seed 1 + r).
Runs runSeeds(const Loaded& l, const std::string& method, double timeout, int seeds,
              RunOptions o = {}) {
  o.method = methodFromString(method);
  o.parameters.set("timeout", timeout);
  if (o.method == Method::NSPG && !o.parameters.find("strategy"))
    o.parameters.set("strategy", std::string("paper"));  // the paper's tables: Algorithm 1
  o.seed = 1;
  o.repetitions = seeds;
  const RunResult run = runScenario(l, o, [](const RunProgress& e) {
    if (e.index + 1 == e.stances) std::cerr << "." << std::flush;
  });
  std::cerr << "\n";
  Runs out;
  out.run_time_s.assign(static_cast<std::size_t>(seeds), 0.0);
  out.run_found.assign(static_cast<std::size_t>(seeds), 0);
  for (const auto& rec : run.postures) {
    out.run_time_s[static_cast<std::size_t>(rec.repetition)] += rec.result.time_s;
    out.run_found[static_cast<std::size_t>(rec.repetition)] += rec.result.success;
    out.calls.push_back(rec.result);
  }
  const double n = static_cast<double>(l.scenario.stances.size());
  for (const double t : out.run_time_s) out.run_t_mean_s.push_back(t / n);
  return out;
}

void header() {
  std::cout << "| robot | scenario | method | T [s] | t̄ [s] | median t̄ per run [s] | t̄ over "
               "successes [s] | t̄_HIK [ms] | t̄_CS [ms] | t̄_CC [ms] | ī | ī (Eq. 23) | % success | "
               "%CC | %CS |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

void row(const Loaded& l, const std::string& method, double T, const Runs& r) {
  const SequenceStats s = computeStats(r.calls);
  std::cout << std::fixed << "| " << l.robot.name() << " | " << l.scenario.name << " | " << method
            << " | " << std::setprecision(1) << T << " | " << std::setprecision(4) << s.t_mean_s
            << " | " << median(r.run_t_mean_s) << " | " << s.t_success_mean_s << " | "
            << std::setprecision(4) << s.t_hik_ms << " | " << s.t_cs_ms << " | " << s.t_cc_ms
            << " | " << std::setprecision(1) << s.iterations_mean << " | " << s.iterations_eq23
            << " | " << s.success_rate << " | " << s.fail_cc_pct << " | " << s.fail_cs_pct << " |\n"
            << std::defaultfloat << std::flush;
}

bool available(const std::string& path, std::unique_ptr<Loaded>& out) {
  if (!fs::exists(path)) {
    std::cout << "(skipped: " << path << " absent)\n";
    return false;
  }
  try {
    out = std::make_unique<Loaded>(loadScenario(path));
  } catch (const Error& e) {
    std::cout << "(skipped " << fs::path(path).filename().string() << ": " << e.what() << ")\n";
    return false;
  }
  return true;
}

/// Paired per stance: the calls of `a` and `b` in the same order (repetition, stance index).
struct Paired {
  int both = 0, only_a = 0, only_b = 0, neither = 0;
  double median_time_ratio = 0;  ///< median over `both` of t_b / t_a
  double median_hik_ratio = 0;   ///< median over `both` of (t_HIK per solve)_b / (..)_a
};

Paired paired(const Runs& a, const Runs& b) {
  Paired p;
  std::vector<double> t, hik;
  const std::size_t n = std::min(a.calls.size(), b.calls.size());
  for (std::size_t i = 0; i < n; ++i) {
    const PostureResult &x = a.calls[i], &y = b.calls[i];
    if (x.success && y.success) {
      ++p.both;
      if (x.time_s > 0) t.push_back(y.time_s / x.time_s);
      if (x.ik_calls > 0 && y.ik_calls > 0 && x.ik_time_s > 0)
        hik.push_back((y.ik_time_s / static_cast<double>(y.ik_calls)) /
                      (x.ik_time_s / static_cast<double>(x.ik_calls)));
    } else if (x.success) {
      ++p.only_a;
    } else if (y.success) {
      ++p.only_b;
    } else {
      ++p.neither;
    }
  }
  p.median_time_ratio = median(t);
  p.median_hik_ratio = median(hik);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = std::string(NSPG_SOURCE_DIR) + "/scenarios", only;
  int seeds = 10;
  bool t3 = false, t4 = false, stairs = false;
  RunOptions cik;  // the baseline's run options (Table 4)
  std::optional<std::string> nspg_backend;
  std::string gain_label = "0.05 m (k 0.556)";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--scenarios" && i + 1 < argc)
      dir = argv[++i];
    else if (a == "--seeds" && i + 1 < argc)
      seeds = std::stoi(argv[++i]);
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--table3")
      t3 = true;
    else if (a == "--table4")
      t4 = true;
    else if (a == "--stairs")
      stairs = true;
    else if (a == "--ik-backend" && i + 1 < argc) {
      nspg_backend = argv[++i];
      cik.parameters.set("ik_backend", *nspg_backend, "--ik-backend");
    } else if (a == "--cik-backend" && i + 1 < argc)
      cik.parameters.set("ik_backend", std::string(argv[++i]), "--cik-backend");
    else if (a == "--bound-scaling" && i + 1 < argc) {
      cik.constrained_ik.damper.setBoundScaling(std::stod(argv[++i]));
      std::ostringstream g;
      g << cik.constrained_ik.damper.gain << " m (k " << cik.constrained_ik.damper.boundScaling()
        << ")";
      gain_label = g.str();
    } else if (a == "--no-self-rows")
      cik.constrained_ik.damper.self_collision = false;
    else {
      std::cerr << "usage: bench_experiments [--scenarios DIR] [--seeds S] [--table3] [--table4] "
                   "[--stairs] [--only NAME] [--ik-backend B] [--cik-backend B] "
                   "[--bound-scaling K] [--no-self-rows]\n";
      return 2;
    }
  }
  if (!t3 && !t4 && !stairs) t3 = t4 = stairs = true;
  auto wanted = [&](const std::string& name) { return only.empty() || name == only; };
  std::cout << "seeds 1.." << seeds << ", dt 0.005, N 10, one thread\n\n";
  if (t3) {
    std::cout << "## Table 3 / Table 2: corridor scenarios\n\n";
    header();
    for (const char* name : {"centauro_corridor", "centauro_corridor_cloud", "coman_corridor",
                             "coman_corridor_cloud", "talos_corridor", "talos_corridor_cloud"}) {
      if (!wanted(name)) continue;
      std::unique_ptr<Loaded> l;
      if (!available(dir + "/" + name + ".yaml", l)) continue;
      for (const double T : {0.5, 1.0, 2.0}) row(*l, "nspg", T, runSeeds(*l, "nspg", T, seeds));
    }
    std::cout << "\n";
  }
  if (t4) {
    const std::string nb = nspg_backend ? *nspg_backend : toString(IKOptions{}.backend);
    const auto* cik_backend = cik.parameters.find("ik_backend");
    const std::string cb =
        cik_backend ? std::get<std::string>(*cik_backend) : toString(cik.constrained_ik.backend);
    const bool self_rows = cik.constrained_ik.damper.self_collision;
    std::cout << "## Table 4: NSPG against the constrained IK, point-cloud corridor, T = 1 s\n\n"
              << "IK QP backend: nspg " << nb << ", constrained-ik " << cb << "; damper gain "
              << gain_label << ", self-collision rows " << (self_rows ? "on" : "off") << "\n\n";
    header();
    std::ostringstream pairs;
    pairs << "| robot | backend nspg / constrained-ik | damper gain | self rows | calls | both "
             "solve | nspg only | constrained-ik only | neither | median per-stance t ratio "
             "constrained-ik / nspg | median per-stance t̄_HIK ratio |\n"
             "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const char* name : {"coman_corridor_cloud", "talos_corridor_cloud"}) {
      if (!wanted(name)) continue;
      std::unique_ptr<Loaded> l;
      if (!available(dir + "/" + name + ".yaml", l)) continue;
      RunOptions no;
      if (nspg_backend) no.parameters.set("ik_backend", *nspg_backend, "--ik-backend");
      const Runs a = runSeeds(*l, "nspg", 1.0, seeds, no);
      const Runs b = runSeeds(*l, "constrained-ik", 1.0, seeds, cik);
      row(*l, "nspg", 1.0, a);
      row(*l, "constrained-ik", 1.0, b);
      const SequenceStats sa = computeStats(a.calls), sb = computeStats(b.calls);
      std::cout << "| " << l->robot.name() << " | ratio constrained-ik / nspg | | | "
                << std::setprecision(3) << sb.t_mean_s / sa.t_mean_s << " | | "
                << sb.t_success_mean_s / sa.t_success_mean_s << " | " << sb.t_hik_ms / sa.t_hik_ms
                << " | | | | | | | |\n";
      const Paired p = paired(a, b);
      pairs << "| " << l->robot.name() << " | " << nb << " / " << cb << " | " << gain_label << " | "
            << (self_rows ? "on" : "off") << " | " << a.calls.size() << " | " << p.both << " | "
            << p.only_a << " | " << p.only_b << " | " << p.neither << " | " << std::setprecision(3)
            << p.median_time_ratio << " | " << p.median_hik_ratio << " |\n";
    }
    std::cout << "\nPaired per stance (same seed, same stance index):\n\n" << pairs.str() << "\n";
  }
  if (stairs) {
    std::cout << "## §6.1: stairs, non-co-planar contacts\n\n"
              << "| robot | stances | runs | runs with every posture | median total time [s] | "
                 "max total time [s] | median t̄ per posture [s] | ī "
                 "|\n|---|---|---|---|---|---|---|---|\n";
    for (const char* name : {"talos_stairs", "coman_stairs"}) {
      if (!wanted(name)) continue;
      std::unique_ptr<Loaded> l;
      if (!available(dir + "/" + name + ".yaml", l)) continue;
      const Runs r = runSeeds(*l, "nspg", l->scenario.parameters.timeout, seeds);
      const int n = static_cast<int>(l->scenario.stances.size());
      const int all = static_cast<int>(std::count(r.run_found.begin(), r.run_found.end(), n));
      std::cout << std::fixed << "| " << l->robot.name() << " | " << n << " | " << seeds << " | "
                << all << " | " << std::setprecision(4) << median(r.run_time_s) << " | "
                << *std::max_element(r.run_time_s.begin(), r.run_time_s.end()) << " | "
                << median(r.run_t_mean_s) << " | " << std::setprecision(1)
                << computeStats(r.calls).iterations_mean << " |\n"
                << std::defaultfloat;
    }
  }
  return 0;
}
