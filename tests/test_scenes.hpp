#pragma once
// Shared builders of the tests' scenes: obstacles, NSPG parameter budgets, and the check of
// a generator's success.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "nspg/collision/environment.hpp"
#include "nspg/generator/posture_check.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg::test {

/// CENTAURO from homing_balanced on an open floor, rolling to a goal `goal_x` ahead (the planner
/// tests' scene); `planner_keys`: more lines of its `planner:` block.
inline std::string centauroScene(double goal_x, const std::string& extra_environment = "",
                                 const std::string& supports = "",
                                 const std::string& planner_keys = "") {
  return R"(name: planner_test
description: CENTAURO rolls on an open floor (a test scene).
robot: centauro
start: {posture: homing_balanced, base_position: [0, 0, 0.810849885]}
environment:
  - {name: floor, type: halfspace}
)" + extra_environment +
         R"(planner:
  name: rrt
  motion: roll
  reach: [0.05, 0.05]
  contacts:
    - {frame: contact_1, type: point, friction: 0.7, upright: true}
    - {frame: contact_2, type: point, friction: 0.7, upright: true}
    - {frame: contact_3, type: point, friction: 0.7, upright: true}
    - {frame: contact_4, type: point, friction: 0.7, upright: true}
)" + supports +
         R"(  bounds: {min: [-0.2, -0.05], max: [)" + std::to_string(goal_x + 0.3) + R"(, 0.05]}
  range: 0.15
  goal_bias: 0.2
)" + planner_keys +
         R"(  max_calls: 40
  time_limit: 0
goal: {of: contacts, min: [)" +
         std::to_string(goal_x) + R"(, -0.1], max: [)" + std::to_string(goal_x + 0.3) +
         R"(, 0.1]}
parameters: {timeout: 0, max_iterations: 200}
seed: 3
)";
}

/// The contacts' centroid, world (x, y).
inline Eigen::Vector2d centroid(const Stance& s) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& contact : s.contacts) c += contact.position.head<2>();
  return c / static_cast<double>(s.size());
}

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

/// CENTAURO's homing_balanced with its wheels on z = 0 (the base 0.780628 m high).
inline Eigen::VectorXd centauroOnFloor(const Robot& centauro) {
  Eigen::VectorXd q = centauro.referencePosture("homing_balanced");
  q[2] = 0.780628;
  return q;
}

/// Point contacts (μ = 0.7) at CENTAURO's wheel frames contact_1..4 where they are at q.
inline Stance wheelContacts(const Robot& centauro, const Eigen::VectorXd& q) {
  RobotData d(centauro);
  forwardKinematics(centauro, d, q);
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = framePlacement(centauro, d, centauro.frameId(c.frame)).translation();
    c.friction = 0.7;
    s.contacts.push_back(c);
  }
  return s;
}

/// wheelContacts projected onto z = 0.
inline Stance wheelStance(const Robot& centauro, const Eigen::VectorXd& q) {
  Stance s = wheelContacts(centauro, q);
  for (auto& c : s.contacts) c.position.z() = 0.0;
  return s;
}

/// q projected onto the stance: a previous posture that meets its contacts exactly.
inline Eigen::VectorXd projected(const Robot& m, const Stance& s, const Eigen::VectorXd& q) {
  const IKResult r = solveIK(m, s, q, q);
  EXPECT_TRUE(r.converged) << r.message;
  return r.q;
}

/// A generator's success, re-checked afresh by checkPosture against `s` alone.
/// Surface contacts where `frames` are at q (the soles of a standing robot).
inline Stance solesAt(const Robot& m, const Eigen::VectorXd& q,
                      std::initializer_list<const char*> frames) {
  RobotData d(m);
  forwardKinematics(m, d, q);
  Stance s;
  for (const char* f : frames) {
    const Eigen::Isometry3d T = framePlacement(m, d, m.frameId(f));
    Contact c;
    c.frame = f;
    c.type = ContactType::Surface;
    c.position = T.translation();
    c.orientation = Eigen::Quaterniond(T.linear());
    c.friction = 0.8;
    c.half_size = Eigen::Vector2d(0.1, 0.05);
    s.contacts.push_back(c);
  }
  return s;
}

inline void expectFeasibleOnItsOwn(const Robot& m, const Environment& env, const Stance& s,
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
