// Edges that keep their valid prefix: a motion in sub-steps, each validated from the previous
// one's posture, stopping at the first failure with the states reached kept (planner key
// `substep`). A scripted stance space shows KPIECE1 growing from the last state a motion
// reached; CENTAURO on an open floor (RRT) shows a plan made of short sub-steps, every posture
// re-checked, the same for the same seed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "nspg/generator/posture_check.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "planning/stance_search.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

/// A strip x ∈ [0, 2], |y|, |ψ| ≤ 0.01 (the stance space's first three coordinates), from 0,
/// with a wall at x = 0.55: sub-steps of 0.1 are valid up to it.
class WalledStrip final : public planning::StanceSearchProblem {
 public:
  using State = std::vector<double>;
  int dimension() const override { return 3; }
  Eigen::VectorXd lowerBounds() const override { return Eigen::Vector3d(0, -0.01, -0.01); }
  Eigen::VectorXd upperBounds() const override { return Eigen::Vector3d(2, 0.01, 0.01); }
  const Eigen::VectorXd& start() const override { return start_; }
  void sampleUniform(double* v) override {
    for (int i = 0; i < 3; ++i) v[i] = uniform(lowerBounds()[i], upperBounds()[i]);
  }
  void sampleNear(double* v, const double* near, double d) override {
    for (int i = 0; i < 3; ++i)
      v[i] =
          uniform(std::max(lowerBounds()[i], near[i] - d), std::min(upperBounds()[i], near[i] + d));
  }
  void sampleGaussian(double* v, const double* mean, double sd) override {
    for (int i = 0; i < 3; ++i)
      v[i] = std::clamp(std::normal_distribution(mean[i], sd)(rng_), lowerBounds()[i],
                        upperBounds()[i]);
  }
  void sampleGoal(double* v) override { v[0] = 1.5, v[1] = v[2] = 0; }
  bool isValid(const double*) const override { return true; }
  double extend(const double* from, const double* to,
                std::vector<Eigen::VectorXd>* reached) override {
    ++calls;
    const State a(from, from + 3), b(to, to + 3);
    EXPECT_TRUE(tree.count(a)) << "a motion from a state not in the tree: " << a[0];
    if (partial.count(a)) ++from_partial;
    if (reached) reached->clear();
    const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                    (b[2] - a[2]) * (b[2] - a[2]));
    const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.1)));
    State last = a;
    for (int i = 1; i <= steps; ++i) {
      State x = b;
      if (i < steps)
        for (int k = 0; k < 3; ++k) x[k] = a[k] + (b[k] - a[k]) * i / steps;
      if (x[0] > kWall) {
        if (i > 1) partial.insert(last);
        return double(i - 1) / steps;
      }
      tree.insert(x);
      last = x;
      if (reached) reached->push_back(Eigen::Map<const Eigen::Vector3d>(x.data()));
    }
    return 1;
  }
  Eigen::Vector2d origin(const double* v) const override { return {v[0], v[1]}; }
  double goalDistance(const double* v) const override { return std::max(0.0, 1.0 - v[0]); }
  bool exhausted() const override { return calls >= 300; }

  static constexpr double kWall = 0.55;
  int calls = 0;
  int from_partial = 0;  ///< motions from a state a stopped motion reached
  std::set<State> tree{State{0, 0, 0}};
  std::set<State> partial;  ///< the last states of motions that stopped at the wall

 private:
  double uniform(double lo, double hi) {
    return lo >= hi ? lo : std::uniform_real_distribution(lo, hi)(rng_);
  }
  Eigen::VectorXd start_ = Eigen::Vector3d::Zero();
  std::mt19937_64 rng_{7};
};

/// The planners that keep a motion's valid prefix, on the walled strip.
class PrefixPlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(PrefixPlanners, GrowFromTheLastStateAMotionReached) {
  WalledStrip strip;
  planning::SearchSettings settings;
  settings.planner = GetParam();
  settings.range = 0.4;
  settings.goal_bias = 0.2;
  settings.seed = 11;
  EXPECT_FALSE(planning::omplSearch(strip, settings));  // the wall stops every path
  ASSERT_FALSE(strip.partial.empty()) << "no motion stopped part-way";
  // The planner kept the prefixes and grew from them (every `from` was in the tree: extend).
  EXPECT_GT(strip.from_partial, 0);
  double furthest = 0;
  for (const auto& x : strip.tree) furthest = std::max(furthest, x[0]);
  EXPECT_LE(furthest, WalledStrip::kWall);
  EXPECT_GT(furthest, WalledStrip::kWall - 0.1);  // up to the wall, sub-step by sub-step
}

// KPIECE1 through OMPL's last-valid motion check, rrt_prefix through the states extend reports.
INSTANTIATE_TEST_SUITE_P(Planners, PrefixPlanners, ::testing::Values("kpiece1", "rrt_prefix"));

/// Each planner on CENTAURO's open floor with sub-steps of 0.03.
class SubStepPlanners : public ::testing::TestWithParam<std::string> {};

TEST_P(SubStepPlanners, APlanIsMadeOfShortSubStepsEachReChecked) {
  test::TempDir tmp;
  const LoadedScenario sc =
      loadScenario(tmp.write("scene.yaml", test::centauroScene(0.4, "", "", "  substep: 0.03\n")));
  ASSERT_TRUE(sc.scenario.planner.has_value());
  EXPECT_EQ(sc.scenario.planner->substep, 0.03);
  PlanOptions o;
  o.planner.set("planner", GetParam());
  const RunResult r = planScenario(sc, o);
  ASSERT_TRUE(r.planner.has_value());
  EXPECT_TRUE(r.planner->runs.at(0).stats.goal_reached) << r.planner->runs[0].stats.message;
  ASSERT_GE(r.postures.size(), 2u);
  PostureChecker checker(sc.robot, &sc.environment, r.parameters.check);
  for (std::size_t i = 0; i < r.postures.size(); ++i) {
    const PostureRecord& p = r.postures[i];
    const PostureCheck c = checker.check(p.stance, p.stability_stance, p.result.q);
    EXPECT_TRUE(c.feasible) << "posture " << i << ": " << c.reasons;
    if (i == 0) continue;  // the start
    // The stance frame's origin moves at most one sub-step (the metric bounds it).
    EXPECT_LE((test::centroid(p.stance) - test::centroid(r.postures[i - 1].stance)).norm(),
              0.03 + 1e-9)
        << "posture " << i;
  }
  // The same seed, the same plan (budgets, no clock).
  const RunResult again = planScenario(sc, o);
  ASSERT_EQ(again.postures.size(), r.postures.size());
  for (std::size_t i = 0; i < r.postures.size(); ++i)
    EXPECT_EQ(again.postures[i].result.q, r.postures[i].result.q);
}

// KPIECE1 once made no motion at all here (its sample is also its last-valid buffer, which the
// motion overwrote with its start before reading it).
INSTANTIATE_TEST_SUITE_P(Planners, SubStepPlanners,
                         ::testing::Values("rrt", "rrt_prefix", "kpiece1"));

TEST(SubSteps, ASubStepIsALengthOfTheFile) {
  test::TempDir tmp;
  const std::string yaml = test::centauroScene(0.4, "", "", "  substep: -1\n");
  test::expectError([&] { loadScenario(tmp.write("bad.yaml", yaml)); },
                    {"bad.yaml", "planner.substep", ">= 0"});
}

}  // namespace
}  // namespace nspg
