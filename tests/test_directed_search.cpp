// The directed search strategy (parameters.strategy: directed) and the hybrid default: the hard
// problems of examples/hard/ solved within an iteration budget and re-checked, their witnesses
// feasible, determinism; the witness points it pushes apart (CollisionChecker::distances on a
// RobotData, selfDistances).

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/run/problem_run.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace nspg::test {
namespace {

std::vector<std::string> hardProblems() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(std::string(NSPG_SOURCE_DIR) + "/examples/hard")) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".yaml" && n.find(".witness.") == std::string::npos)
      out.push_back(e.path().stem().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string hardFile(const std::string& name, const std::string& suffix = ".yaml") {
  return std::string(NSPG_SOURCE_DIR) + "/examples/hard/" + name + suffix;
}

class HardProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(HardProblem, TheWitnessIsFeasibleAndTheStartIsNot) {
  const LoadedProblem witness = loadProblem(hardFile(GetParam(), ".witness.yaml"));
  const PostureCheck w = checkPosture(*witness.robot, witness.environment.get(),
                                      witness.file.stance, witness.file.stance, witness.q);
  EXPECT_TRUE(w.feasible) << w.reasons;
  const LoadedProblem start = loadProblem(hardFile(GetParam()));
  const PostureCheck s = checkPosture(*start.robot, start.environment.get(), start.file.stance,
                                      start.file.stance, start.q);
  EXPECT_FALSE(s.feasible) << "the start posture is already feasible: not a hard problem";
}

/// The problem solved within `iterations` by `strategy`, re-checked, and again bit for bit.
void expectSolvedDeterministically(const std::string& name, SearchStrategy strategy,
                                   long iterations) {
  const LoadedProblem l = loadProblem(hardFile(name));
  NSPGParameters p = budget(iterations);
  p.strategy = strategy;
  PostureGenerator gen(*l.robot, l.environment.get(), p);
  const PostureResult r = gen.generate(l.file.stance, l.q);
  expectFeasibleOnItsOwn(*l.robot, *l.environment, l.file.stance, r);
  // Deterministic: the same seed and budget give the same posture, bit for bit.
  const PostureResult again = gen.generate(l.file.stance, l.q);
  EXPECT_EQ(again.iterations, r.iterations);
  EXPECT_EQ(again.q, r.q);
}

TEST_P(HardProblem, DirectedSolvesItWithinABudget) {
  expectSolvedDeterministically(GetParam(), SearchStrategy::Directed, 500);
}

TEST_P(HardProblem, TheHybridDefaultSolvesItWithinABudget) {
  // The default stuck_after (1000 IK steps of the paper's alone), then the pushes.
  ASSERT_EQ(NSPGParameters{}.strategy, SearchStrategy::Hybrid);
  expectSolvedDeterministically(GetParam(), SearchStrategy::Hybrid, 2000);
}

INSTANTIATE_TEST_SUITE_P(Examples, HardProblem, ::testing::ValuesIn(hardProblems()),
                         [](const auto& info) { return info.param; });

TEST(DirectedSearch, ThePaperStrategyStillFailsTheCeilingsWithinTheSameBudget) {
  // What the directed strategy adds: under a ceiling the paper's random base velocity does not
  // find the crouch in 500 iterations (the same budget the directed search needs 14 of).
  const LoadedProblem l = loadProblem(hardFile("go1_low_ceiling"));
  NSPGParameters p = budget(500);
  p.strategy = SearchStrategy::Paper;
  PostureGenerator gen(*l.robot, l.environment.get(), p);
  const PostureResult r = gen.generate(l.file.stance, l.q);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 500);
}

TEST(DirectedSearch, StrategyIsReadFromProblemFilesAndNamedWhenUnknown) {
  TempDir tmp;
  const std::string base = R"(robot: centauro
q: homing_nominal
stance:
  - {frame: contact_1, type: point, position: [0.5, 0.3, 0], friction: 0.7}
)";
  const ProblemFile p =
      readProblemFile(tmp.write("p.yaml", base + "parameters: {strategy: directed}\n"));
  EXPECT_EQ(p.parameters.strategy, SearchStrategy::Directed);
  EXPECT_EQ(readProblemFile(tmp.write("q.yaml", base)).parameters.strategy, SearchStrategy::Hybrid);
  const ProblemFile h = readProblemFile(
      tmp.write("h.yaml", base + "parameters: {strategy: hybrid, stuck_after: 50}\n"));
  EXPECT_EQ(h.parameters.strategy, SearchStrategy::Hybrid);
  EXPECT_EQ(h.parameters.stuck_after, 50);
  const std::string negative = tmp.write("n.yaml", base + "parameters: {stuck_after: -1}\n");
  expectError([&] { readProblemFile(negative); }, {negative + ":5", "stuck_after"});
  const std::string bad = tmp.write("bad.yaml", base + "parameters: {strategy: smart}\n");
  expectError(
      [&] { readProblemFile(bad); },
      {bad + ":5", "strategy", "unknown search strategy 'smart'", "paper, directed or hybrid"});
}

TEST(DirectedSearch, DistancesOnRobotDataAgreeWithDistancesAtQ) {
  const Robot& m = centauro();
  Environment env;
  env.add(box("wall", Eigen::Vector3d(0.3, 0.45, 0.9), Eigen::Vector3d(2, 0.2, 1.8)));
  CollisionChecker checker(m, env);
  Eigen::VectorXd q = m.referencePosture("homing_nominal");
  q[2] = 0.8;
  RobotData d(m);
  computeFrameJacobians(m, d, q);
  const auto at_q = checker.distances(q, Stance{}, 0.5);
  const auto on_data = checker.distances(d, Stance{}, 0.5);
  ASSERT_EQ(at_q.size(), on_data.size());
  ASSERT_FALSE(at_q.empty());
  for (std::size_t k = 0; k < at_q.size(); ++k) {
    EXPECT_EQ(at_q[k].link, on_data[k].link);
    EXPECT_DOUBLE_EQ(at_q[k].distance, on_data[k].distance);
  }
}

TEST(DirectedSearch, SelfDistancesAreSignedWithWitnessPointsThatSeparate) {
  const Robot& m = centauro();
  const Environment env;
  CollisionChecker checker(m, env);
  Eigen::VectorXd q = m.referencePosture("homing_nominal");
  // The arm folded into the torso (test_collision_checker's posture).
  const auto set = [&](const std::string& j, double v) { q[m.jointIdxQ()[m.jointIndex(j)]] = v; };
  set("j_arm1_1", -1.0);
  set("j_arm1_2", 0.3);
  set("j_arm1_3", -1.5);
  set("j_arm1_4", -1.8);
  RobotData d(m);
  computeFrameJacobians(m, d, q);
  const auto& self = checker.selfDistances(d, 1e-3);
  ASSERT_FALSE(self.empty());
  const auto deepest = std::min_element(self.begin(), self.end(), [](const auto& a, const auto& b) {
    return a.distance < b.distance;
  });
  EXPECT_LT(deepest->distance, 0) << "the folded arm penetrates the torso";
  // The witness points span the penetration: |on_first − on_second| = depth.
  EXPECT_NEAR((deepest->on_first - deepest->on_second).norm(), -deepest->distance, 1e-6);
  // At the reference posture no checked pair penetrates.
  computeFrameJacobians(m, d, m.referencePosture("homing_nominal"));
  for (const auto& e : checker.selfDistances(d, 1e-3)) EXPECT_GE(e.distance, 0);
}

}  // namespace
}  // namespace nspg::test
