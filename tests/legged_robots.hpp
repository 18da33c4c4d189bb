#pragma once
// The legged robots of example-robot-data, and a scanned floor to stand them on, as a user's
// Lidar gives it (for test_every_robot and bench_robots).

#include <Eigen/Core>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "nspg/collision/robot.hpp"

namespace nspg::test {

/// The legged robots of example-robot-data by name. Left out, with the reason the tool gives
/// (docs/robots.md): Cassie (SDF files only, closed kinematic loops), simple_humanoid and
/// alexander (no collision geometry on their legs: no contact frame is found).
inline const char* const kLeggedRobots[] = {
    "a1",      "anymal", "anymal_c_simple", "b1",   "go1",   "go2",   "hyq",  "laikago",
    "solo",    "solo12", "quadruped",       "bolt", "talos", "romeo", "icub", "g1_29dof_rev_1_0",
    "centauro"};

/// COMAN+ from its files in `dir` (robots/cogimon), as a user names them.
inline RobotSource comanSource(const std::string& dir) {
  RobotSource s;
  s.urdf = dir + "/cogimon_urdf/urdf/cogimon.urdf";
  s.srdf = dir + "/cogimon_srdf/srdf/cogimon.srdf";
  s.package_dirs = {dir};
  return s;
}

/// Random samples over [lo, hi] (x, y) at height z, `per_cell` per `cell` × `cell` square on
/// average, noise σ on z; returns `path`.
inline std::string writeScannedFloor(const std::string& path, const Eigen::Vector2d& lo,
                                     const Eigen::Vector2d& hi, double z, unsigned seed,
                                     double sigma = 0.003, double cell = 0.02, int per_cell = 10) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y());
  std::normal_distribution<double> noise(0.0, sigma);
  const auto n = static_cast<long>((hi - lo).prod() / (cell * cell) * per_cell);
  std::ofstream out(path);
  char line[96];
  for (long i = 0; i < n; ++i) {
    const double x = ux(rng), y = uy(rng);
    std::snprintf(line, sizeof line, "%.5f %.5f %.5f\n", x, y, z + noise(rng));
    out << line;
  }
  return path;
}

}  // namespace nspg::test
