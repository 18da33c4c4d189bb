// One collision check (CollisionChecker::isFree, report null: stops at the first collision)
// on CENTAURO in the paper's narrow corridor (§6.2): two walls 1.8 m high along x with inner
// faces at y = ±0.35 m and the floor, as boxes + a half-space or as one 100 000-point cloud
// (the two wall planes and the floor, 5 mm noise, octree resolution 0.02 m). The robot stands
// on its four wheel contacts, in a posture that fits the corridor (free: every pair checked)
// and at homing_balanced (its legs and arms cross the walls: colliding). Also self-collision
// only and environment only. Counters per check: narrow-phase tests and octree nodes visited.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace {

using nspg::CollisionChecker;
using nspg::CollisionOptions;
using nspg::Environment;
using nspg::Obstacle;
using nspg::ObstacleType;
using nspg::Robot;
using nspg::Stance;

const Robot& centauro() {
  static const Robot m(nspg::robotSource("centauro"));
  return m;
}

void setJoint(Eigen::VectorXd& q, const std::string& joint, double value) {
  const auto& m = centauro();
  q[m.jointIdxQ()[m.jointIndex(joint)]] = value;
}
double joint(const Eigen::VectorXd& q, const std::string& joint) {
  const auto& m = centauro();
  return q[m.jointIdxQ()[m.jointIndex(joint)]];
}

/// q stood on the floor: the IK puts each wheel upright (its lowest point at its contact
/// frame) with its contact frame where q has it in x and y, 1 mm under the floor (z = 0).
/// homing_balanced is not level: with the base at 0.780628 m its front contact frames are
/// 4.8 and 5.6 mm below z = 0, its rear ones 11.6 mm, beyond the sink tolerance (1 cm).
Eigen::VectorXd onTheFloor(const Eigen::VectorXd& q) {
  const auto& m = centauro();
  nspg::RobotData d(m);
  nspg::forwardKinematics(m, d, q);
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    nspg::Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = nspg::framePlacement(m, d, m.frameId(c.frame)).translation();
    c.position.z() = -0.001;
    c.upright = true;
    s.contacts.push_back(c);
  }
  nspg::HierarchicalIK ik(m);
  const nspg::IKResult& r = ik.solve(s, q, q);
  if (!r.contacts_met) throw std::runtime_error("onTheFloor: " + r.message);
  return r.q;
}

/// homing_balanced with the base raised onto the floor: the colliding posture.
Eigen::VectorXd homing() {
  static const Eigen::VectorXd q = [] {
    Eigen::VectorXd q0 = centauro().referencePosture("homing_balanced");
    q0[2] = 0.780628;
    return onTheFloor(q0);
  }();
  return q;
}

/// A posture that fits the corridor (about 6 cm from the walls): legs turned to point
/// forward and back (hip yaw ±0.2 rad, the wheels kept rolling along x), arms raised in.
Eigen::VectorXd narrowedHoming() {
  Eigen::VectorXd q = homing();
  const double yaw[4] = {0.2, -0.2, -0.2, 0.2};
  for (int i = 0; i < 4; ++i) {
    const std::string s = std::to_string(i + 1);
    const double turn = yaw[i] - joint(q, "hip_yaw_" + s);
    setJoint(q, "hip_yaw_" + s, yaw[i]);
    setJoint(q, "ankle_yaw_" + s, joint(q, "ankle_yaw_" + s) - turn);
  }
  const double arm[4] = {-2.16, 0.30, 1.82, -0.31}, mirror[4] = {1, -1, -1, 1};
  for (int j = 0; j < 4; ++j) {
    setJoint(q, "j_arm1_" + std::to_string(j + 1), arm[j]);
    setJoint(q, "j_arm2_" + std::to_string(j + 1), mirror[j] * arm[j]);
  }
  return q;
}

/// The narrowed posture stood on the floor.
Eigen::VectorXd narrow() {
  static const Eigen::VectorXd q = onTheFloor(narrowedHoming());
  return q;
}

/// The four wheel point contacts under the wheels, on the floor.
Stance wheels(const Eigen::VectorXd& q) {
  const auto& m = centauro();
  nspg::RobotData d(m);
  nspg::forwardKinematics(m, d, q);
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    nspg::Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = nspg::framePlacement(m, d, m.frameId(c.frame)).translation();
    c.position.z() = 0;
    s.contacts.push_back(c);
  }
  return s;
}

constexpr double kLength = 4.0;  // corridor along x, centred on the robot

const Environment& boxCorridor() {
  static const Environment env = [] {
    Environment e;
    Obstacle floor;
    floor.name = "floor";
    floor.type = ObstacleType::HalfSpace;
    e.add(floor);
    for (int side : {1, -1}) {
      Obstacle wall;
      wall.name = side > 0 ? "wall_left" : "wall_right";
      wall.type = ObstacleType::Box;
      wall.size = {kLength, 0.2, 1.8};
      wall.pose.translation() << 0, side * (0.35 + 0.1), 0.9;
      e.add(wall);
    }
    return e;
  }();
  return env;
}

/// 100 000 points on the walls' inner planes and the floor between them, 5 mm noise.
const Environment& cloudCorridor() {
  static const Environment env = [] {
    const auto path = std::filesystem::temp_directory_path() / "nspg_bench_corridor.xyz";
    {
      std::ofstream out(path);
      std::mt19937 rng(7);
      std::normal_distribution<double> noise(0, 0.005);
      std::uniform_real_distribution<double> u(0, 1);
      const double wall = kLength * 1.8, floor = kLength * 0.7;
      for (int i = 0; i < 100000; ++i) {
        const double pick = u(rng) * (2 * wall + floor), x = kLength * (u(rng) - 0.5);
        if (pick < 2 * wall)
          out << x << ' ' << (pick < wall ? 0.35 : -0.35) + noise(rng) << ' ' << 1.8 * u(rng)
              << '\n';
        else
          out << x << ' ' << 0.7 * (u(rng) - 0.5) << ' ' << noise(rng) << '\n';
      }
    }
    Environment e;
    Obstacle cloud;
    cloud.name = "lidar";
    cloud.type = ObstacleType::PointCloud;
    cloud.file = path.string();
    cloud.resolution = 0.02;
    e.add(withPointCloud(cloud));
    std::filesystem::remove(path);
    return e;
  }();
  return env;
}

void check(benchmark::State& state, const Environment& env, const Eigen::VectorXd& q,
           bool expect_free, CollisionOptions options = {}) {
  CollisionChecker checker(centauro(), env, options);
  const Stance stance = wheels(q);
  nspg::CollisionReport report;
  if (checker.isFree(q, stance, &report) != expect_free) {
    std::string pairs;
    for (const auto& p : report.pairs) pairs += " " + p.first + "/" + p.second;
    state.SkipWithError(("unexpected verdict:" + pairs).c_str());
    return;
  }
  checker.resetStats();
  for (auto _ : state) benchmark::DoNotOptimize(checker.isFree(q, stance));
  const auto& s = checker.stats();
  const double n = static_cast<double>(s.checks);
  state.counters["narrow/check"] = static_cast<double>(s.self_narrow + s.environment_narrow) / n;
  state.counters["self_narrow"] = static_cast<double>(s.self_narrow) / n;
  state.counters["env_narrow"] = static_cast<double>(s.environment_narrow) / n;
  state.counters["octree_nodes"] = static_cast<double>(s.octree_nodes) / n;
  state.counters["touch_tests"] = static_cast<double>(s.touch_tests) / n;
}

CollisionOptions only(bool self) {
  CollisionOptions o;
  o.check_self = self;
  o.check_environment = !self;
  return o;
}

void BM_BoxCorridorFree(benchmark::State& s) { check(s, boxCorridor(), narrow(), true); }
void BM_BoxCorridorColliding(benchmark::State& s) { check(s, boxCorridor(), homing(), false); }
void BM_CloudCorridorFree(benchmark::State& s) { check(s, cloudCorridor(), narrow(), true); }
void BM_CloudCorridorColliding(benchmark::State& s) { check(s, cloudCorridor(), homing(), false); }
void BM_SelfOnly(benchmark::State& s) { check(s, boxCorridor(), narrow(), true, only(true)); }
void BM_BoxEnvironmentOnly(benchmark::State& s) {
  check(s, boxCorridor(), narrow(), true, only(false));
}
void BM_CloudEnvironmentOnly(benchmark::State& s) {
  check(s, cloudCorridor(), narrow(), true, only(false));
}

BENCHMARK(BM_BoxCorridorFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxCorridorColliding)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CloudCorridorFree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CloudCorridorColliding)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SelfOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BoxEnvironmentOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CloudEnvironmentOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
