#pragma once
// Progress of `nspg run` on stderr: a bar redrawn in place on a terminal, one line per
// posture otherwise.

#include <unistd.h>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace nspg::cli {

class Progress {
 public:
  Progress(std::size_t total, bool quiet) : total_(total), quiet_(quiet), tty_(isatty(2) == 1) {}

  void update(int repetition, int repetitions, std::size_t index, std::size_t n_stances,
              bool success, double time_s, long iterations, const std::string& message) {
    ++done_;
    if (success) ++ok_;
    if (quiet_) return;
    if (!tty_) {
      std::cerr << "repetition " << repetition + 1 << "/" << repetitions << " stance " << index + 1
                << "/" << n_stances << ": " << (success ? "ok" : "FAILED") << " in " << std::fixed
                << std::setprecision(2) << 1e3 * time_s << " ms, " << iterations << " iterations"
                << (success ? "" : " (" + message + ")") << std::defaultfloat << "\n";
      return;
    }
    const int width = 30;
    const int filled = static_cast<int>(width * done_ / total_);
    std::ostringstream bar;
    bar << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done_
        << "/" << total_ << "  ok " << ok_ << "  failed " << done_ - ok_ << "  repetition "
        << repetition + 1 << "/" << repetitions;
    std::cerr << bar.str() << std::flush;
    if (done_ == total_) std::cerr << "\n";
  }

 private:
  std::size_t total_, done_ = 0, ok_ = 0;
  bool quiet_, tty_;
};

}  // namespace nspg::cli
