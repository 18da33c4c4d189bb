// Throughput of the batches on this machine's cores, in one run: generateBatch (the corridor
// problem x S seeds) and runScenario's repetitions (`nspg run --jobs`: Talos walking the
// corridor, 4 repetitions), each on 1 thread and on 2, alternated over rounds; medians of calls
// per second, the speed-up, and a check that both thread counts gave the same postures (T = 0,
// an iteration budget). coresN: the process's CPU time over the wall time with N threads, the
// cores it actually got (on a shared machine 2 threads may get fewer than 2).
// Usage: bench_batch [--seeds S] [--rounds R]

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/run/batch.hpp"
#include "nspg/run/run_scenario.hpp"

using Clock = std::chrono::steady_clock;
using nspg::bench_stats::median;

namespace {

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of the whole process (every thread) since `c0`.
double cpuSince(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

struct Row {
  std::string what;
  double calls = 0;
  std::vector<double> per_s[2];  // 1 thread, 2 threads
  std::vector<double> cores[2];  // process CPU time / wall time: the cores it got
  bool same = true;
};

void print(const Row& r) {
  const double one = median(r.per_s[0]), two = median(r.per_s[1]);
  std::cout << std::left << std::setw(34) << r.what << std::right << std::fixed
            << std::setprecision(0) << std::setw(7) << r.calls << std::setprecision(1)
            << std::setw(12) << one << std::setw(12) << two << std::setprecision(2) << std::setw(9)
            << two / one << "x" << std::setw(8) << median(r.cores[0]) << std::setw(8)
            << median(r.cores[1]) << std::setw(7) << (r.same ? "yes" : "NO") << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 48, rounds = 5;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--seeds") seeds = std::atoi(argv[i + 1]);
    if (a == "--rounds") rounds = std::atoi(argv[i + 1]);
  }
  const std::string src = NSPG_SOURCE_DIR;
  nspg::LoadedProblem problem = nspg::loadProblem(src + "/examples/centauro_corridor.yaml");
  problem.parameters.timeout = 0;
  problem.parameters.max_iterations = 400;
  std::vector<std::uint64_t> seed_list;
  for (int s = 1; s <= seeds; ++s) seed_list.push_back(static_cast<std::uint64_t>(s));

  // Talos walking the corridor: its stances need searches (CENTAURO's pass at once).
  const nspg::LoadedScenario sc = nspg::loadScenario(src + "/scenarios/talos_corridor.yaml");
  nspg::RunOptions run;
  run.repetitions = 4;
  run.seed = 1;
  run.parameters.set("timeout", 0.0);
  run.parameters.set("max_iterations", 400);

  Row batch{"generateBatch (corridor problem)", static_cast<double>(seeds), {}, {}, true};
  Row reps{"runScenario, talos_corridor x 4",
           4.0 * static_cast<double>(sc.scenario.stances.size()),
           {},
           {},
           true};
  std::vector<nspg::PostureResult> first[2];
  nspg::RunResult first_run[2];
  nspg::generateBatch({problem}, seed_list, 2);  // warm: caches, pages
  for (int round = 0; round < rounds; ++round)
    for (int t = 0; t < 2; ++t) {
      auto t0 = Clock::now();
      auto c0 = std::clock();
      auto results = nspg::generateBatch({problem}, seed_list, t + 1);
      double wall = since(t0);
      batch.per_s[t].push_back(batch.calls / wall);
      batch.cores[t].push_back(cpuSince(c0) / wall);
      if (round == 0) first[t] = std::move(results);
      run.jobs = t + 1;
      t0 = Clock::now();
      c0 = std::clock();
      nspg::RunResult r = nspg::runScenario(sc, run);
      wall = since(t0);
      reps.per_s[t].push_back(reps.calls / wall);
      reps.cores[t].push_back(cpuSince(c0) / wall);
      if (round == 0) first_run[t] = std::move(r);
    }
  for (std::size_t k = 0; k < first[0].size(); ++k)
    batch.same = batch.same && first[0][k].q == first[1][k].q;
  for (std::size_t k = 0; k < first_run[0].postures.size(); ++k)
    reps.same = reps.same && first_run[0].postures[k].result.q == first_run[1].postures[k].result.q;

  std::cout << "batch throughput, " << rounds << " rounds alternated, medians (calls/s)\n\n"
            << std::left << std::setw(34) << "" << std::right << std::setw(7) << "calls"
            << std::setw(12) << "1 thread" << std::setw(12) << "2 threads" << std::setw(10)
            << "speed-up" << std::setw(8) << "cores1" << std::setw(8) << "cores2" << std::setw(7)
            << "same\n";
  print(batch);
  print(reps);
  return batch.same && reps.same ? 0 : 1;
}
