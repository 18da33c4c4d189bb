// The hybrid search strategy (the default, parameters.strategy: hybrid): the paper's search
// bit for bit until it has run stuck_after iterations, then the directed pushes; a walk
// solved within a budget, deterministically (the hard problems: test_directed_search); and the
// distances the directed pushes read (CollisionChecker::collidingDistances, the colliding
// links' only, on the check's placements) against the full distance queries on random
// postures in a scanned corridor.

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/ik/joint_limits.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/run/problem_run.hpp"
#include "nspg/run/run_scenario.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

std::string source(const std::string& relative) {
  return std::string(NSPG_SOURCE_DIR) + "/" + relative;
}

NSPGParameters withStrategy(NSPGParameters p, SearchStrategy s, long stuck_after = 1000) {
  p.strategy = s;
  p.stuck_after = stuck_after;
  return p;
}

TEST(HybridSearch, IsTheDefault) {
  EXPECT_EQ(NSPGParameters{}.strategy, SearchStrategy::Hybrid);
  EXPECT_EQ(searchStrategyFromString("hybrid"), SearchStrategy::Hybrid);
  EXPECT_STREQ(toString(SearchStrategy::Hybrid), "hybrid");
}

TEST(HybridSearch, IsThePapersSearchUntilStuck) {
  // COMAN+'s corridor walk, its first stances, 60 iterations per call (~200 IK steps, under
  // the default stuck_after): the hybrid search is the paper's, bit for bit.
  const LoadedScenario l = loadScenario(source("scenarios/coman_corridor.yaml"), [] {
    ScenarioReadOptions o;
    o.stance_limit = 8;
    return o;
  }());
  const long stuck = 60;
  const auto& stances = l.scenario.stances;
  PostureGenerator paper(l.robot, &l.environment,
                         withStrategy(budget(stuck), SearchStrategy::Paper));
  PostureGenerator hybrid(l.robot, &l.environment,
                          withStrategy(budget(stuck), SearchStrategy::Hybrid));
  Eigen::VectorXd q = l.q_start;
  int compared = 0;
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const PostureResult a = paper.generate(stances[i], q);
    const PostureResult b = hybrid.generate(stances[i], q);
    EXPECT_EQ(a.success, b.success) << "stance " << i;
    EXPECT_EQ(a.iterations, b.iterations) << "stance " << i;
    EXPECT_EQ(a.q, b.q) << "stance " << i;
    ++compared;
    if (a.success) q = a.q;
  }
  EXPECT_EQ(compared, static_cast<int>(stances.size()));
}

TEST(HybridSearch, WalksTheCorridorDeterministically) {
  // The default strategy on COMAN+'s corridor walk, its first 12 stances, 1000 iterations per
  // call: every posture found, re-checked on its own, the same run twice bit for bit.
  const LoadedScenario l = loadScenario(source("scenarios/coman_corridor.yaml"), [] {
    ScenarioReadOptions o;
    o.stance_limit = 12;
    return o;
  }());
  RunOptions o;
  o.parameters.set("timeout", 0.0);
  o.parameters.set("max_iterations", 1000LL);
  const RunResult a = runScenario(l, o);
  const RunResult b = runScenario(l, o);
  EXPECT_EQ(a.parameters.strategy, SearchStrategy::Hybrid);
  ASSERT_EQ(a.postures.size(), 12u);
  ASSERT_EQ(b.postures.size(), a.postures.size());
  for (std::size_t k = 0; k < a.postures.size(); ++k) {
    const PostureRecord& p = a.postures[k];
    expectFeasibleOnItsOwn(l.robot, l.environment, p.stance, p.result);
    EXPECT_EQ(b.postures[k].result.q, p.result.q);
    EXPECT_EQ(b.postures[k].result.iterations, p.result.iterations);
  }
}

TEST(HybridSearch, DiffersFromThePaperOnlyOnceStuck) {
  // Under go1_low_ceiling's ceiling the paper's search never finds the crouch: a hybrid search
  // that is never stuck (stuck_after beyond the budget's IK steps) is it, bit for bit; with
  // the default stuck_after the directed pushes take over and find it.
  const LoadedProblem l = loadProblem(source("examples/hard/go1_low_ceiling.yaml"));
  PostureGenerator paper(*l.robot, l.environment.get(),
                         withStrategy(budget(40), SearchStrategy::Paper));
  PostureGenerator never(*l.robot, l.environment.get(),
                         withStrategy(budget(40), SearchStrategy::Hybrid, 1000000));
  const PostureResult a = paper.generate(l.file.stance, l.q);
  const PostureResult b = never.generate(l.file.stance, l.q);
  ASSERT_FALSE(a.success);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.q, b.q);
  PostureGenerator hybrid(*l.robot, l.environment.get(), budget(1000));
  const PostureResult c = hybrid.generate(l.file.stance, l.q);
  expectFeasibleOnItsOwn(*l.robot, *l.environment, l.file.stance, c);
}

TEST(CollidingDistances, AreTheFullQueriesOnTheCollidingLinks) {
  // Talos in its scanned corridor (an octree of the shipped scan), random postures about its
  // start: after a reported check, collidingDistances / collidingSelfDistances are exactly
  // the entries of distances / selfDistances whose links that check found colliding.
  const LoadedScenario l = loadScenario(source("scenarios/talos_corridor_cloud.yaml"), [] {
    ScenarioReadOptions o;
    o.stance_limit = 1;
    return o;
  }());
  const Robot& m = l.robot;
  CollisionChecker checker(m, l.environment);
  const Stance& stance = l.scenario.stances.front();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  RobotData d(m);
  CollisionReport report;
  report.with_pairs = false;
  int colliding_postures = 0, entries = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q = l.q_start;
    q[1] += 0.25 * u(rng);  // toward either wall
    for (int k = 7; k < m.nq(); ++k) q[k] += 0.6 * u(rng);
    JointLimitsConstraint::clampIntoLimits(m, q);
    computeFrameJacobians(m, d, q);
    if (checker.isFree(d, stance, &report)) continue;
    ++colliding_postures;
    std::vector<char> hit(m.collision().links().size(), 0);
    // The colliding links, from the full pair report of the same posture.
    CollisionReport pairs;
    ASSERT_FALSE(checker.isFree(d, stance, &pairs));
    for (const auto& pr : pairs.pairs) {
      const auto& links = m.collision().links();
      for (const auto& name : {pr.first, pr.second}) {
        const auto it = std::find(links.begin(), links.end(), name);
        if (it != links.end()) hit[static_cast<std::size_t>(it - links.begin())] = 1;
      }
    }
    const auto all = checker.distances(d, stance, 1e-3);  // copies: the next call reuses them
    const auto self_all = checker.selfDistances(d, 1e-3);
    ASSERT_FALSE(checker.isFree(d, stance, &report));
    const auto some = checker.collidingDistances(stance, 1e-3);
    const auto self_some = checker.collidingSelfDistances(1e-3);
    std::vector<LinkObstacleDistance> want;
    for (const auto& e : all)
      if (hit[static_cast<std::size_t>(e.link)]) want.push_back(e);
    ASSERT_EQ(some.size(), want.size()) << "trial " << trial;
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(some[k].link, want[k].link);
      EXPECT_EQ(some[k].obstacle, want[k].obstacle);
      EXPECT_DOUBLE_EQ(some[k].distance, want[k].distance);
      EXPECT_EQ(some[k].on_link, want[k].on_link);
    }
    std::vector<LinkLinkDistance> self_want;
    for (const auto& e : self_all)
      if (hit[static_cast<std::size_t>(e.first)] && hit[static_cast<std::size_t>(e.second)])
        self_want.push_back(e);
    ASSERT_EQ(self_some.size(), self_want.size()) << "trial " << trial;
    for (std::size_t k = 0; k < self_want.size(); ++k) {
      EXPECT_EQ(self_some[k].first, self_want[k].first);
      EXPECT_EQ(self_some[k].second, self_want[k].second);
      EXPECT_DOUBLE_EQ(self_some[k].distance, self_want[k].distance);
    }
    entries += static_cast<int>(want.size() + self_want.size());
  }
  EXPECT_GE(colliding_postures, 10);
  EXPECT_GT(entries, 0);
}

}  // namespace
}  // namespace nspg::test
