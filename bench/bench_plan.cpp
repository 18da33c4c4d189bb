// The contact planner on the corridors (§6.2, Tables 2 and 3 as the paper counts them): for
// each scenario, search strategy and T, plans with seeds 1..N and prints how many reached the
// goal within the planning limit, their planning time, the nearest distance of those that did
// not, and the paper's statistics over every NSPG call the planner made (Eq. 22 over every
// call, success over every call, ī, %CC, %CS). Medians over the plans.
// Usage: bench_plan [SCENARIO...] [--seeds N] [--timeouts 0.5,1,2] [--strategies paper,directed]
//                   [--time-limit S]

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "nspg/run/plan_scenario.hpp"

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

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
    else
      scenarios.push_back(a);
  }
  if (scenarios.empty())
    for (const char* s : {"centauro_corridor_plan", "coman_corridor_plan"})
      scenarios.push_back(std::string(NSPG_SOURCE_DIR) + "/scenarios/" + s + ".yaml");

  std::cout << "scenario                       strategy  T [s]  goal     t_plan [s]  nearest [m]"
               "  calls   t [s]    t_ok [s]  i        % ok   %CC    %CS\n";
  for (const auto& file : scenarios) {
    const nspg::LoadedScenario sc = nspg::loadScenario(file);
    for (const auto& strategy : strategies)
      for (const auto& T : timeouts) {
        nspg::PlanOptions o;
        o.run.repetitions = seeds;
        o.run.seed = 1;
        o.run.timeout = std::atof(T.c_str());
        o.run.strategy = nspg::searchStrategyFromString(strategy);
        if (time_limit >= 0) o.time_limit = time_limit;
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
        std::cout << std::left << std::setw(31) << sc.scenario.name << std::setw(10) << strategy
                  << std::setw(7) << T << std::setw(9) << goal.str() << std::right << std::fixed
                  << std::setprecision(1) << std::setw(10) << median(t_plan) << std::setw(13)
                  << std::setprecision(2) << median(nearest) << std::setw(7) << s.calls
                  << std::setprecision(4) << std::setw(9) << s.t_mean_s << std::setw(10)
                  << s.t_success_mean_s << std::setprecision(1) << std::setw(9) << s.iterations_mean
                  << std::setw(7) << s.success_rate << std::setw(7) << s.fail_cc_pct << std::setw(7)
                  << s.fail_cs_pct << std::defaultfloat << "\n"
                  << std::flush;
      }
  }
  return 0;
}
