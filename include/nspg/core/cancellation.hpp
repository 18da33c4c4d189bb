#pragma once
/// \file cancellation.hpp
/// A request to stop, shared between the thread that works and whoever may ask it to stop (a
/// signal handler, another thread, Python's Ctrl-C). The search loop of the generators and the
/// IK poll it; the run layer turns it into nspg::Cancelled.

#include <atomic>

#include "nspg/core/error.hpp"

namespace nspg {

class CancellationToken {
 public:
  /// Asks the work to stop. Async-signal-safe (one lock-free atomic store each).
  void cancel(int signal = 0) noexcept {
    signal_.store(signal, std::memory_order_relaxed);
    cancelled_.store(true, std::memory_order_release);
  }
  bool cancelled() const noexcept { return cancelled_.load(std::memory_order_acquire); }
  /// The signal number given to cancel() (0: none).
  int signal() const noexcept { return signal_.load(std::memory_order_relaxed); }
  void reset() noexcept {
    cancelled_.store(false, std::memory_order_release);
    signal_.store(0, std::memory_order_relaxed);
  }

 private:
  std::atomic<bool> cancelled_{false};
  std::atomic<int> signal_{0};
  static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
                "a signal handler may only store to lock-free atomics");
};

/// Thrown by the run layer when its token was cancelled: no result exists.
class Cancelled : public Error {
 public:
  explicit Cancelled(int signal)
      : Error(signal ? "interrupted by signal " + std::to_string(signal) : "cancelled"),
        signal_(signal) {}
  int signal() const noexcept { return signal_; }

 private:
  int signal_;
};

}  // namespace nspg
