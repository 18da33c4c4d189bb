#pragma once
// A problem file loaded (nspg::loadProblem: its robot, q, environment, the stance checked), the
// stance's warnings printed: what `project`, `check` and `generate` start from.

#include <iostream>
#include <string>

#include "nspg/run/problem_run.hpp"

namespace nspg::cli {

inline LoadedProblem loadProblemPrintingWarnings(const std::string& path) {
  LoadedProblem p = loadProblem(path);
  for (const auto& w : p.warnings) std::cerr << "nspg: warning: " << w << "\n";
  return p;
}

}  // namespace nspg::cli
