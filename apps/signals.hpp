#pragma once
// SIGINT and SIGTERM cancel the command's work through one CancellationToken: the search
// polls it and stops within one IK step; the command then exits 130 / 143 (main.cpp).

#include <csignal>

#include "nspg/core/cancellation.hpp"

namespace nspg::cli {

inline CancellationToken& interruptToken() {
  static CancellationToken token;
  return token;
}

extern "C" inline void onInterrupt(int signal) { interruptToken().cancel(signal); }

/// From now on SIGINT and SIGTERM cancel interruptToken() instead of ending the process.
inline const CancellationToken* cancelOnSignals() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  return &interruptToken();
}

}  // namespace nspg::cli
