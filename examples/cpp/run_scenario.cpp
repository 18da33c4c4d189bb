// A whole run from C++, as `nspg run SCENARIO --out DIR` does it (README, "From C++").
#include <nspg/pipeline/pipeline.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  const std::string scenario = argc > 1 ? argv[1] : "scenarios/centauro_corridor.yaml";
  const std::string out = argc > 2 ? argv[2] : "out";
  nspg::Pipeline p = nspg::Pipeline::fromScenario(scenario);  // throws nspg::Error naming the key
  // Any key of the file's `parameters`, checked as the file's are; with timeout 0 and a budget
  // a run repeats bit for bit.
  p.options().run.parameters.set("max_iterations", 2000);
  p.options().run.parameters.set("timeout", 0.0);
  nspg::CancellationToken cancel;  // cancel.cancel() stops the search within one IK step
  p.setCancel(&cancel);
  const nspg::RunResult& run = p.solve();  // the postures (or a plan), then the transitions
  std::printf("%.1f %% found, t = %.2f ms\n", run.stats.success_rate, 1e3 * run.stats.t_mean_s);
  const nspg::PipelineFiles files = p.write(out);  // result.json, trajectory.json/.csv, viewer
  std::printf("wrote %s\n", files.result.c_str());
  return run.failed() == 0 ? 0 : 1;
}
