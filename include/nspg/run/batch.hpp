#pragma once
/// \file run/batch.hpp
/// Many independent NSPG calls at once (datasets of postures, sweeps over seeds): problems ×
/// seeds on a pool of threads, each thread with its own generator (its RobotData, IK and
/// solver workspaces), so that with T = 0 and an iteration budget the results are the same,
/// bit for bit, whatever the number of threads (timing fields aside): each is what a fresh
/// generator gives (a thread's generator serves its consecutive calls of one problem only when
/// its QP backends keep no warm start, eiquadprog, the default; else one per call).

#include <cstdint>
#include <vector>

#include "nspg/core/cancellation.hpp"
#include "nspg/generator/make_generator.hpp"
#include "nspg/run/problem_run.hpp"

namespace nspg {

/// generateProblem of every problem with every seed (each its `parameters` with that seed;
/// `seeds` empty: each once with its own), on `threads` threads (0: one per core). Results in
/// order: problem-major, result [i · seeds + j] is problem i with seed j. Once `cancel` is
/// set the calls stop within one IK step and nspg::Cancelled is thrown; an nspg::Error of
/// one call is rethrown after the running calls end. `method`: the generator of every call
/// (the constrained-IK baseline with its default options).
std::vector<PostureResult> generateBatch(const std::vector<LoadedProblem>& problems,
                                         const std::vector<std::uint64_t>& seeds, int threads,
                                         const CancellationToken* cancel = nullptr,
                                         Method method = Method::NSPG);

}  // namespace nspg
