#pragma once
// Independent tasks 0..count−1 run on a few threads: the batches, the repetitions of a run.

#include <cstddef>
#include <functional>

namespace nspg {

/// The threads `requested` means for `count` tasks: 0 is one per core; never more than tasks.
int workerThreads(int requested, std::size_t count);

/// Runs task(i, worker) for every i < count on workerThreads(threads, count) threads (the
/// caller's among them), each task once; a worker (0 … threads − 1: per-thread scratch) takes
/// the next task in increasing order. After a task throws no task starts; the running ones
/// finish and the first exception is rethrown here.
void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t task, int worker)>& task);

}  // namespace nspg
