#include "util/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace nspg {

int workerThreads(int requested, std::size_t count) {
  std::size_t n = requested > 0 ? static_cast<std::size_t>(requested)
                                : std::max(1u, std::thread::hardware_concurrency());
  n = std::min(n, std::max<std::size_t>(count, 1));
  return static_cast<int>(n);
}

void parallelFor(std::size_t count, int threads,
                 const std::function<void(std::size_t task, int worker)>& task) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_lock;
  const auto work = [&](int worker) {
    for (std::size_t i; !failed.load(std::memory_order_acquire) &&
                        (i = next.fetch_add(1, std::memory_order_relaxed)) < count;) {
      try {
        task(i, worker);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_lock);
        if (!error) error = std::current_exception();
        failed.store(true, std::memory_order_release);
      }
    }
  };
  const int n = workerThreads(threads, count);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  for (int t = 1; t < n; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace nspg
