#pragma once
// Library work called from Python without the GIL, stoppable by Ctrl-C: the work runs on a
// thread of its own with a CancellationToken while the calling thread waits without the GIL
// and, every 50 ms, lets Python run its signal handlers; a KeyboardInterrupt (or any
// exception a handler raises) cancels the token, waits for the work to stop (within one IK
// step), and is raised in place of the work's result.

#include <nanobind/nanobind.h>

#include <chrono>
#include <csignal>
#include <future>
#include <utility>

#include "nspg/core/cancellation.hpp"

namespace nspg::python {

/// work(const CancellationToken*) on a worker thread; its result, or its exception.
template <class Work>
auto cancellable(Work&& work) {
  CancellationToken token;
  std::future<decltype(work(&token))> done;
  {
    nanobind::gil_scoped_release release;
    done = std::async(std::launch::async, [&] { return work(&token); });
  }
  for (;;) {
    std::future_status status;
    {
      nanobind::gil_scoped_release release;
      status = done.wait_for(std::chrono::milliseconds(50));
    }
    if (status == std::future_status::ready) break;
    if (PyErr_CheckSignals() != 0) {  // a handler raised: the Python error is set
      token.cancel(SIGINT);
      {
        nanobind::gil_scoped_release release;
        done.wait();
      }
      try {
        done.get();
      } catch (...) {  // nspg::Cancelled, as asked
      }
      throw nanobind::python_error();
    }
  }
  return done.get();
}

}  // namespace nspg::python
