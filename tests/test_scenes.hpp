#pragma once
// Shared builders of the tests' scenes: obstacles and NSPG parameter budgets.

#include <cstdint>
#include <string>

#include "nspg/collision/environment.hpp"
#include "nspg/posture_generator.hpp"

namespace nspg::test {

inline Obstacle box(const std::string& name, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& size) {
  Obstacle o;
  o.name = name;
  o.type = ObstacleType::Box;
  o.pose.translation() = centre;
  o.size = size;
  return o;
}

/// The half-space z ≤ 0.
inline Obstacle floorPlane(const std::string& name = "floor") {
  Obstacle o;
  o.name = name;
  o.type = ObstacleType::HalfSpace;
  return o;
}

/// An iteration budget and no timeout: runs repeat bit for bit.
inline NSPGParameters budget(long iterations, std::uint64_t seed = 1) {
  NSPGParameters p;
  p.max_iterations = iterations;
  p.timeout = 0;
  p.seed = seed;
  return p;
}

}  // namespace nspg::test
