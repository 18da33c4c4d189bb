// Forward kinematics with all frame Jacobians and the CoM Jacobian, and one full
// self-collision check, on CENTAURO and Talos.

#include <benchmark/benchmark.h>

#include <random>

#include "nspg/collision/self_collision.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace {

const nspg::Robot& robot(const std::string& name) {
  static const nspg::Robot centauro(nspg::robotSource("centauro"));
  static const nspg::Robot talos(nspg::robotSource("talos"));
  return name == "centauro" ? centauro : talos;
}

std::vector<Eigen::VectorXd> samples(const nspg::RobotModel& m, int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < n; ++i) qs.push_back(nspg::randomConfiguration(m, [&] { return u(rng); }));
  return qs;
}

/// computeKinematics (placements, joint Jacobians, CoM and J_CoM) + every frame's Jacobian
/// of the contact-relevant links (all frames of type link: 6 x nv each).
void BM_KinematicsAndJacobians(benchmark::State& state, const std::string& name,
                               std::vector<std::string> frames) {
  const auto& m = robot(name);
  nspg::RobotData d(m);
  const auto qs = samples(m, 64);
  std::vector<int> ids;
  for (const auto& f : frames) ids.push_back(m.frameId(f));
  nspg::Matrix6Xd J(6, m.nv());
  nspg::Matrix3Xd Jc(3, m.nv());
  std::size_t i = 0;
  for (auto _ : state) {
    nspg::computeKinematics(m, d, qs[i++ % qs.size()]);
    for (int id : ids) nspg::frameJacobian(m, d, id, J);
    nspg::centerOfMassJacobian(d, Jc);
    benchmark::DoNotOptimize(J.data());
    benchmark::DoNotOptimize(Jc.data());
  }
  state.counters["frames"] = static_cast<double>(ids.size());
}

void BM_SelfCollisionCheck(benchmark::State& state, const std::string& name, bool reference) {
  const auto& m = robot(name);
  nspg::RobotData d(m);
  const auto qs = reference ? std::vector<Eigen::VectorXd>{m.defaultPosture()} : samples(m, 64);
  std::size_t i = 0, colliding = 0;
  for (auto _ : state) {
    // all checked pairs, not stopping at the first collision
    colliding += nspg::selfCollisions(m, d, qs[i++ % qs.size()]).size();
  }
  state.counters["pairs"] = static_cast<double>(m.collision().pairs().size());
  state.counters["colliding/check"] = static_cast<double>(colliding) / static_cast<double>(i);
}

BENCHMARK_CAPTURE(BM_KinematicsAndJacobians, centauro_4_wheels_2_hands, std::string("centauro"),
                  std::vector<std::string>{"contact_1", "contact_2", "contact_3", "contact_4",
                                           "arm1_8", "arm2_8"});
BENCHMARK_CAPTURE(BM_KinematicsAndJacobians, talos_2_feet_2_hands, std::string("talos"),
                  std::vector<std::string>{"left_sole_link", "right_sole_link",
                                           "gripper_left_base_link", "gripper_right_base_link"});
BENCHMARK_CAPTURE(BM_SelfCollisionCheck, centauro_reference, std::string("centauro"), true);
BENCHMARK_CAPTURE(BM_SelfCollisionCheck, centauro_random, std::string("centauro"), false);
BENCHMARK_CAPTURE(BM_SelfCollisionCheck, talos_reference, std::string("talos"), true);
BENCHMARK_CAPTURE(BM_SelfCollisionCheck, talos_random, std::string("talos"), false);

}  // namespace

BENCHMARK_MAIN();
