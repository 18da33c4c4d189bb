#include "nspg/run/batch.hpp"

#include <memory>
#include <string>

#include "nspg/core/error.hpp"
#include "util/parallel_for.hpp"

namespace nspg {

namespace {

// A search that keeps nothing from one call to the next (no QP warm start): a generator may
// then serve several calls and give what a fresh one gives.
bool historyFree(const NSPGParameters& p) {
  return p.ik.backend == QpBackend::Eiquadprog && p.check.statics.backend == QpBackend::Eiquadprog;
}

}  // namespace

std::vector<PostureResult> generateBatch(const std::vector<LoadedProblem>& problems,
                                         const std::vector<std::uint64_t>& seeds, int threads,
                                         const CancellationToken* cancel, Method method) {
  const std::size_t per_problem = seeds.empty() ? 1 : seeds.size();
  std::vector<PostureResult> results(problems.size() * per_problem);
  // Per worker: its generator and the problem it was made for (building one costs more than
  // a short search, so consecutive calls of one problem on a worker share it).
  const int workers = workerThreads(threads, results.size());
  std::vector<std::unique_ptr<Generator>> generators(static_cast<std::size_t>(workers));
  std::vector<std::size_t> made_for(static_cast<std::size_t>(workers), problems.size());
  parallelFor(results.size(), workers, [&](std::size_t k, int worker) {
    const std::size_t i = k / per_problem;
    const LoadedProblem& problem = problems[i];
    if (!problem.robot || !problem.environment)
      throw Error("generateBatch: problem " + std::to_string(i) +
                  " has no robot or environment (use loadProblem)");
    NSPGParameters parameters = problem.parameters;
    if (!seeds.empty()) parameters.seed = seeds[k % per_problem];
    auto& generator = generators[static_cast<std::size_t>(worker)];
    // The baseline's IK (qpOASES by default) keeps warm starts: a fresh one per call.
    const bool reusable = method == Method::NSPG && historyFree(parameters);
    if (!generator || made_for[static_cast<std::size_t>(worker)] != i || !reusable) {
      generator = makeGenerator(method, *problem.robot, problem.environment.get(), parameters);
      made_for[static_cast<std::size_t>(worker)] = i;
    }
    generator->parameters() = parameters;
    PostureResult r = generator->generate(problem.file.stance, problem.q, nullptr, cancel);
    if (r.cancelled || (cancel && cancel->cancelled()))
      throw Cancelled(cancel ? cancel->signal() : 0);
    results[k] = std::move(r);
  });
  return results;
}

}  // namespace nspg
