// The contact planner on the corridors (§6.2, Tables 2 and 3 as the paper counts them): for
// each scenario, search strategy and T, plans with seeds 1..N and prints how many reached the
// goal within the planning limit, their planning time, the nearest distance of those that did
// not, and the paper's statistics over every NSPG call the planner made (Eq. 22 over every
// call, success over every call, t̄_HIK, t̄_CS, t̄_CC, ī, %CC, %CS) as a markdown table.
// Planning times and nearest distances are medians over the plans.
// Usage: bench_plan [SCENARIO...] [--seeds N] [--timeouts 0.5,1,2] [--strategies paper,directed]
//                   [--time-limit S] [--chains tip_to_base|srdf]

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/run/plan_scenario.hpp"

using nspg::bench_stats::median;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenarios;
  int seeds = 10;
  std::vector<std::string> timeouts = {"0.5"}, strategies = {"paper", "directed"};
  double time_limit = -1;
  std::string chains;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else if (a == "--timeouts" && i + 1 < argc)
      timeouts = split(argv[++i]);
    else if (a == "--strategies" && i + 1 < argc)
      strategies = split(argv[++i]);
    else if (a == "--time-limit" && i + 1 < argc)
      time_limit = std::atof(argv[++i]);
    else if (a == "--chains" && i + 1 < argc)
      chains = argv[++i];
    else
      scenarios.push_back(a);
  }
  if (scenarios.empty())
    for (const char* s : {"centauro_corridor_plan", "coman_corridor_plan"})
      scenarios.push_back(std::string(NSPG_SOURCE_DIR) + "/scenarios/" + s + ".yaml");

  std::cout << "| scenario | strategy | T [s] | goal reached | median t_plan [s] | median nearest "
               "[m] | calls | t̄ [s] | t̄ ok [s] | t̄_HIK [ms] | t̄_CS [ms] | t̄_CC [ms] | ī | % ok | "
               "%CC | %CS |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& file : scenarios) {
    const nspg::LoadedScenario sc = nspg::loadScenario(file);
    for (const auto& strategy : strategies)
      for (const auto& T : timeouts) {
        nspg::PlanOptions o;
        o.run.repetitions = seeds;
        o.run.seed = 1;
        o.run.parameters.setText("timeout", T, "--timeouts");
        o.run.parameters.set("strategy", strategy, "--strategies");
        if (time_limit >= 0) o.planner.set("time_limit", time_limit, "--time-limit");
        if (!chains.empty()) o.run.parameters.set("chains", chains, "--chains");
        const nspg::RunResult r = nspg::planScenario(sc, o);
        std::vector<double> t_plan, nearest;
        int reached = 0;
        for (const auto& run : r.planner->runs) {
          if (run.stats.goal_reached) {
            ++reached;
            t_plan.push_back(run.stats.planning_time_s);
          } else {
            nearest.push_back(run.stats.goal_distance);
          }
        }
        const nspg::SequenceStats& s = r.planner->calls;
        std::ostringstream goal;
        goal << reached << "/" << seeds;
        const auto cell = [](double v, int precision) {
          std::ostringstream c;
          c << std::fixed << std::setprecision(precision) << v;
          return c.str();
        };
        std::cout << "| " << sc.scenario.name << " | " << strategy << " | " << T << " | "
                  << goal.str() << " | " << (t_plan.empty() ? "–" : cell(median(t_plan), 1))
                  << " | " << (nearest.empty() ? "–" : cell(median(nearest), 2)) << " | " << s.calls
                  << " | " << cell(s.t_mean_s, 4) << " | " << cell(s.t_success_mean_s, 4) << " | "
                  << cell(s.t_hik_ms, 4) << " | " << cell(s.t_cs_ms, 4) << " | "
                  << cell(s.t_cc_ms, 4) << " | " << cell(s.iterations_mean, 1) << " | "
                  << cell(s.success_rate, 1) << " | " << cell(s.fail_cc_pct, 1) << " | "
                  << cell(s.fail_cs_pct, 1) << " |\n"
                  << std::flush;
      }
  }
  return 0;
}
