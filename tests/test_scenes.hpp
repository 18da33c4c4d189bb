#pragma once
// Shared builders of the tests' scenes: obstacles, NSPG parameter budgets, and the check of
// a generator's success.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "nspg/collision/environment.hpp"
#include "nspg/posture_check.hpp"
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

/// A generator's success, re-checked afresh by checkPosture against `s` alone.
inline void expectFeasibleOnItsOwn(const RobotModel& m, const Environment& env, const Stance& s,
                                   const PostureResult& r) {
  ASSERT_TRUE(r.success) << r.message << "\nfirst check: " << r.check.reasons;
  const PostureCheck c = checkPosture(m, &env, s, s, r.q);
  EXPECT_TRUE(c.feasible) << c.reasons;
  EXPECT_TRUE(c.contacts_met);
  EXPECT_TRUE(c.joint_limits_ok);
  EXPECT_TRUE(c.statics.stable);
  EXPECT_TRUE(c.collision_free);
}

}  // namespace nspg::test
