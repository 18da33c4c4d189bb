#pragma once
// A problem file read, its robot loaded, its q and stance checked against the robot: what
// `project`, `check` and `generate` start from.

#include <iostream>
#include <string>

#include "nspg/collision/robot.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg::cli {

struct LoadedProblem {
  explicit LoadedProblem(const std::string& path)
      : file(readProblemFile(path)), robot(file.robot), q(problemConfiguration(file, robot)) {
    validateProblemStance(file, robot);
    for (const auto& w : stanceWarnings(file.stance, robot))
      std::cerr << "nspg: warning: " << path << ": " << w << "\n";
  }

  ProblemFile file;
  Robot robot;
  Eigen::VectorXd q;
};

}  // namespace nspg::cli
