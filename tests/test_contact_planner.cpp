// The contact planner (§6.2) on small scenes that plan in seconds: the goal reached with every
// state's posture re-checked feasible, one contact per transition when stepping, the same plan
// for the same seed (budgets, no clock), an unreachable goal failing with its reason within
// the budget, result.json's planner section read back, malformed keys naming file, line, key.

#include <gtest/gtest.h>
#include <cstdio>

#include <filesystem>
#include <sstream>
#include <string>

#include "nspg/generator/posture_check.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/planning/contact_planner.hpp"
#include "nspg/planning/support_surface.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::TempDir;

using test::centauroScene;

RunResult plan(const std::string& file, const PlanOptions& o = {}) {
  return planScenario(loadScenario(file), o);
}

/// Every path posture re-checked afresh against its stance and stability stance.
void expectFeasiblePath(const LoadedScenario& sc, const RunResult& r) {
  PostureChecker checker(sc.robot, &sc.environment, r.parameters.check);
  for (const auto& p : r.postures) {
    ASSERT_TRUE(p.result.success) << p.index << ": " << p.result.message;
    const PostureCheck c = checker.check(p.stance, p.stability_stance, p.result.q);
    EXPECT_TRUE(c.feasible) << "posture " << p.index << ": " << c.reasons;
  }
}

TEST(ContactPlanner, RollsToTheGoalWithEveryPostureFeasible) {
  TempDir tmp;
  const std::string file = tmp.write("scene.yaml", centauroScene(0.4));
  const LoadedScenario sc = loadScenario(file);
  const RunResult r = planScenario(sc);
  ASSERT_TRUE(r.planner.has_value());
  ASSERT_EQ(r.planner->runs.size(), 1u);
  const PlannerStats& s = r.planner->runs[0].stats;
  EXPECT_TRUE(s.goal_reached) << s.message;
  EXPECT_TRUE(r.success);
  EXPECT_EQ(s.goal_distance, 0.0);
  EXPECT_GE(r.postures.size(), 2u);  // the start stance, then at least one motion
  // It stops at the first state in the goal region, before its budget of 40 calls is spent
  // (OMPL's GoalRegion is satisfied strictly below its threshold: a goal of distance 0 needs
  // our own test, or the plan runs to its limit).
  EXPECT_LT(s.nspg_calls, 40);
  EXPECT_EQ(r.planner->calls.calls, s.nspg_calls);
  expectFeasiblePath(sc, r);
  // the last stance's centroid is in the goal region
  EXPECT_GE(test::centroid(r.postures.back().stance).x(), 0.4 - 1e-9);
  // every contact on the floor, wheels upright
  for (const auto& p : r.postures)
    for (const auto& k : p.stance.contacts) {
      EXPECT_NEAR(k.position.z(), 0.0, 1e-12);
      EXPECT_TRUE(k.upright);
    }
}

TEST(ContactPlanner, SameSeedSamePlan) {
  TempDir tmp;
  const std::string file = tmp.write("scene.yaml", centauroScene(0.4));
  const RunResult a = plan(file), b = plan(file);
  ASSERT_EQ(a.postures.size(), b.postures.size());
  for (std::size_t i = 0; i < a.postures.size(); ++i) {
    EXPECT_EQ(a.postures[i].result.q, b.postures[i].result.q) << i;
    EXPECT_EQ(a.postures[i].result.iterations, b.postures[i].result.iterations) << i;
  }
  EXPECT_EQ(a.planner->runs[0].stats.nspg_calls, b.planner->runs[0].stats.nspg_calls);
  EXPECT_EQ(a.planner->runs[0].stats.tree_size, b.planner->runs[0].stats.tree_size);
  EXPECT_EQ(a.planner->runs[0].stats.states_sampled, b.planner->runs[0].stats.states_sampled);
  // and another seed is another plan, reproducible too (repetition 2 = seed 4)
  PlanOptions o;
  o.run.repetitions = 2;
  const RunResult c = plan(file, o);
  ASSERT_EQ(c.planner->runs.size(), 2u);
  EXPECT_EQ(c.planner->runs[1].seed, 4u);
  std::size_t first = 0;
  while (first < c.postures.size() && c.postures[first].repetition == 0) ++first;
  ASSERT_EQ(first, a.postures.size());
  for (std::size_t i = 0; i < first; ++i) EXPECT_EQ(c.postures[i].result.q, a.postures[i].result.q);
}

TEST(ContactPlanner, TheConstrainedIKBaselineValidatesTheStancesToo) {
  TempDir tmp;
  const std::string file = tmp.write("scene.yaml", centauroScene(0.2));
  const LoadedScenario sc = loadScenario(file);
  PlanOptions o;
  o.run.method = Method::ConstrainedIK;
  // a failing call of the baseline costs ~0.1 s per iteration here
  o.run.parameters.set("max_iterations", 20);
  // eiquadprog: the baseline's default qpOASES does not meet the start stance's contacts here
  // (its factorisation fails; docs/planning.md).
  o.run.parameters.set("ik_backend", "eiquadprog");
  const RunResult r = planScenario(sc, o);
  EXPECT_EQ(r.method, "constrained-ik");
  ASSERT_TRUE(r.planner.has_value());
  const PlannerStats& s = r.planner->runs[0].stats;
  EXPECT_TRUE(s.goal_reached) << s.message;
  EXPECT_GE(r.postures.size(), 2u);
  std::printf("baseline plan: %ld calls, %zu path postures, %.1f s\n", s.nspg_calls,
              r.postures.size(), s.planning_time_s);
  expectFeasiblePath(sc, r);
}

TEST(ContactPlanner, UnreachableGoalFailsWithItsReasonWithinTheBudget) {
  TempDir tmp;
  // the floor's region ends at x = 0.7: the goal (centroid x >= 1) can't be stood on
  const std::string file = tmp.write(
      "scene.yaml",
      centauroScene(
          1.0, "",
          "  supports:\n    - {obstacle: floor, region: {min: [-5, -5], max: [0.7, 5]}}\n"));
  const RunResult r = plan(file);
  const PlannerStats& s = r.planner->runs[0].stats;
  EXPECT_FALSE(s.goal_reached);
  EXPECT_FALSE(r.success);
  EXPECT_LE(s.nspg_calls, 40);
  EXPECT_NE(s.message.find("goal not reached"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("m from the goal region"), std::string::npos) << s.message;
  EXPECT_GT(s.goal_distance, 0.0);
  EXPECT_FALSE(r.postures.empty());  // the partial path to the nearest state
  // a start over no support is an error naming the file and the contact
  const std::string off = tmp.write(
      "off.yaml",
      centauroScene(
          1.0, "",
          "  supports:\n    - {obstacle: floor, region: {min: [-5, -5], max: [0.3, 5]}}\n"));
  test::expectError([&] { plan(off); }, {off, "contact_1", "over no support"});
  // the CLI exits 1 with the reason, and writes the result with goal_reached false
  const test::CliRun cli = test::runCli("plan " + file + " --out " + tmp.path() + " --quiet");
  EXPECT_EQ(cli.status, 1) << cli.out;
  EXPECT_NE(cli.out.find("goal not reached"), std::string::npos) << cli.out;
  const RunResult back = readResultFile(tmp.path() + "/result.json");
  ASSERT_TRUE(back.planner.has_value());
  EXPECT_FALSE(back.planner->runs[0].stats.goal_reached);
  EXPECT_EQ(back.planner->runs[0].stats.message, s.message);
}

TEST(ContactPlanner, ResultFileKeepsThePlannerSection) {
  TempDir tmp;
  const std::string file = tmp.write("scene.yaml", centauroScene(0.4));
  const test::CliRun cli = test::runCli("plan " + file + " --out " + tmp.path() + " --quiet");
  ASSERT_EQ(cli.status, 0) << cli.out;
  const test::CliRun v = test::validate("result.schema.json", tmp.path() + "/result.json");
  EXPECT_EQ(v.status, 0) << v.out;
  const RunResult r = readResultFile(tmp.path() + "/result.json");
  ASSERT_TRUE(r.planner.has_value());
  EXPECT_EQ(r.planner->planner, "rrt");
  EXPECT_EQ(r.planner->motion, "roll");
  EXPECT_TRUE(r.planner->goalReached());
  EXPECT_EQ(r.planner->runs[0].path_postures, r.postures.size());
  EXPECT_GT(r.planner->calls.calls, 0);
  // The tree: the start first, parents before children, every call of the plan accounted for
  // (roll: one call per sub-step, so each success made a state and each failure is its
  // parent's), the path's last state in the goal region and on the start's branch.
  const PlannerRun& run = r.planner->runs[0];
  ASSERT_EQ(static_cast<long>(run.tree.size()), run.stats.tree_size);
  ASSERT_GE(run.tree.size(), 2u);
  EXPECT_EQ(run.tree[0].parent, -1);
  long calls = 0, failed = 0;
  int at_goal = -1;
  for (std::size_t i = 0; i < run.tree.size(); ++i) {
    const PlanTreeState& t = run.tree[i];
    if (i > 0) {
      EXPECT_GE(t.parent, 0) << i;
      EXPECT_LT(t.parent, static_cast<int>(i)) << i;
    }
    EXPECT_EQ(t.calls, 1) << i;
    calls += t.calls;
    failed += t.failed_calls;
    if (t.goal_distance == 0) at_goal = static_cast<int>(i);
  }
  EXPECT_EQ(calls, run.stats.nspg_successes);
  EXPECT_EQ(failed, run.stats.nspg_calls - run.stats.nspg_successes);
  ASSERT_GE(at_goal, 0);
  std::size_t depth = 0;
  for (int i = at_goal; i >= 0; i = run.tree[static_cast<std::size_t>(i)].parent) ++depth;
  EXPECT_EQ(depth, r.postures.size());  // one posture per state of the path, the start's first
  EXPECT_LT((run.tree[static_cast<std::size_t>(at_goal)].centroid -
             test::centroid(r.postures.back().stance))
                .norm(),
            1e-9);
  const RunResult again = resultFromJson(resultToJson(r), "again");
  EXPECT_EQ(resultToJson(again), resultToJson(r));
}

TEST(ContactPlanner, StepsMoveOneContactPerTransition) {
  TempDir tmp;
  const std::string file = tmp.write("walk.yaml", R"(name: talos_step_test
description: Talos steps forward on an open floor (a test scene).
robot: talos
start: half_sitting
environment:
  - {name: floor, type: halfspace}
planner:
  motion: step
  reach: [0.12, 0.04]
  contacts:
    - {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
  bounds: {min: [-0.1, -0.03], max: [0.4, 0.03]}
  range: 0.1
  goal_bias: 0.3
  max_calls: 60
  time_limit: 0
goal: {of: contacts, min: [0.15, -0.1], max: [0.4, 0.1]}
parameters: {timeout: 0, max_iterations: 300}
seed: 1
)");
  const LoadedScenario sc = loadScenario(file);
  const RunResult r = planScenario(sc);
  const PlannerStats& s = r.planner->runs[0].stats;
  EXPECT_TRUE(s.goal_reached) << s.message;
  expectFeasiblePath(sc, r);
  const Stance& start = r.postures[0].stance;
  const Eigen::Vector2d start_lr =
      start.contacts[0].position.head<2>() - start.contacts[1].position.head<2>();
  // after the start: single stance (one foot), double stance (stable on the single), ...
  for (std::size_t i = 1; i < r.postures.size(); ++i) {
    const PostureRecord& p = r.postures[i];
    if (i % 2 == 1) {
      EXPECT_EQ(p.stance.size(), 1) << i;
      EXPECT_EQ(p.stability_stance.size(), 1) << i;
    } else {
      EXPECT_EQ(p.stance.size(), 2) << i;
      EXPECT_EQ(p.stability_stance.size(), 1) << i;
      // the foot that stayed is where it stood
      const Stance& swing = p.stability_stance;
      bool kept = false;
      for (const auto& c : p.stance.contacts)
        kept = kept || (c.frame == swing.contacts[0].frame &&
                        (c.position - swing.contacts[0].position).norm() < 1e-12);
      EXPECT_TRUE(kept) << i;
      // each sole its own yaw, within yaw_reach (0.2) of the frame's heading, their mean; the
      // two offsets within their reach boxes: d_l − d_r within ±2·[0.12, 0.04] of the start's
      const auto yaw = [](const Contact& c) {
        return std::atan2(c.rotation()(1, 0), c.rotation()(0, 0));
      };
      const Contact &l = p.stance.contacts[0], &rgt = p.stance.contacts[1];
      const double psi = 0.5 * (yaw(l) + yaw(rgt));
      EXPECT_LE(std::abs(yaw(l) - yaw(rgt)), 0.4 + 1e-9) << i;
      const Eigen::Vector2d lr = l.position.head<2>() - rgt.position.head<2>();
      const Eigen::Vector2d d(std::cos(psi) * lr.x() + std::sin(psi) * lr.y(),
                              -std::sin(psi) * lr.x() + std::cos(psi) * lr.y());
      EXPECT_LE(std::abs(d.x() - start_lr.x()), 0.24 + 1e-9) << i;
      EXPECT_LE(std::abs(d.y() - start_lr.y()), 0.08 + 1e-9) << i;
    }
  }
}

TEST(ContactPlanner, ShippedPlanScenariosLoadAndValidate) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourceDir() + "/scenarios")) {
    const std::string file = e.path().string();
    if (e.path().extension() != ".yaml" || file.find("_plan") == std::string::npos) continue;
    SCOPED_TRACE(file);
    const test::CliRun v = test::validate("scenario.schema.json", file);
    EXPECT_EQ(v.status, 0) << v.out;
    const LoadedScenario sc = loadScenario(file);
    ASSERT_TRUE(sc.scenario.planner.has_value());
    ContactPlanner planner(sc.robot, &sc.environment, *sc.scenario.planner, sc.scenario.parameters);
    EXPECT_NO_THROW(planner.startStance(sc.q_start));  // every start contact over a support
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(ContactPlanner, SupportsAndTheirRegions) {
  Obstacle box;
  box.name = "step";
  box.type = ObstacleType::Box;
  box.pose.translation() << 1, 0, 0.05;
  box.size << 0.4, 1.0, 0.1;
  const SupportSurface top = supportFromObstacle(box);
  EXPECT_NEAR(top.point.z(), 0.1, 1e-12);
  EXPECT_NEAR(top.min.x(), 0.8, 1e-12);
  EXPECT_NEAR(top.max.y(), 0.5, 1e-12);
  Obstacle floor;
  floor.name = "floor";
  floor.type = ObstacleType::HalfSpace;
  const std::vector<SupportSurface> supports = {supportFromObstacle(floor), top};
  Eigen::Vector3d p;
  EXPECT_EQ(supportAt(supports, 1.0, 0.2, &p), 1);  // the box top is the higher
  EXPECT_NEAR(p.z(), 0.1, 1e-12);
  EXPECT_EQ(supportAt(supports, 0.5, 0.2, &p), 0);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  // a tilted plane: z along the plane, orientation's z the normal, x the heading on the plane
  SupportSurface ramp;
  ramp.normal = Eigen::Vector3d(-std::sin(0.2), 0, std::cos(0.2));
  EXPECT_NEAR(ramp.pointAt(1.0, 0)->z(), std::tan(0.2), 1e-12);
  const Eigen::Matrix3d R = supportOrientation(ramp, 0).toRotationMatrix();
  EXPECT_TRUE(R.col(2).isApprox(ramp.normal, 1e-12));
  EXPECT_NEAR(R.col(0).dot(ramp.normal), 0, 1e-12);
  EXPECT_GT(R(0, 0), 0.9);
  Obstacle mesh;
  mesh.name = "scan";
  mesh.type = ObstacleType::PointCloud;
  test::expectError([&] { supportFromObstacle(mesh); }, {"'scan'", "give a plane"});
}

struct Malformed {
  const char* what;
  std::string from, to;
  std::vector<std::string> parts;
};

TEST(ContactPlanner, MalformedKeysNameFileLineAndKey) {
  const std::string base = centauroScene(0.4);
  const std::vector<Malformed> cases = {
      {"unknown planner key",
       "  range: 0.15",
       "  rnage: 0.15",
       {"key 'planner.rnage'", "unknown key"}},
      {"unknown planner",
       "  name: rrt",
       "  name: rrtstar",
       {"key 'planner.name'", "'rrtstar' is not a contact planner",
        "rrt, rrt_prefix, est, kpiece1"}},
      {"bad motion", "  motion: roll", "  motion: fly", {"key 'planner.motion'", "roll, step"}},
      {"negative range", "  range: 0.15", "  range: -1", {"key 'planner.range'"}},
      {"bounds min > max",
       "bounds: {min: [-0.2, -0.05]",
       "bounds: {min: [9, -0.05]",
       {"key 'planner.bounds.max'"}},
      {"goal missing", "goal: {of: contacts", "#goal: {of: contacts", {"key 'goal'", "missing"}},
      {"goal of", "goal: {of: contacts", "goal: {of: wheels", {"key 'goal.of'", "contacts, base"}},
      {"goal bias", "  goal_bias: 0.2", "  goal_bias: 2", {"key 'planner.goal_bias'", "[0, 1]"}},
      {"reach key in contact",
       "{frame: contact_1, type: point",
       "{frame: contact_1, rech: 1, type: point",
       {"key 'planner.contacts[0].rech'"}},
      {"unknown frame", "frame: contact_1", "frame: contact_9", {"key 'planner'", "contact_9"}},
      {"support obstacle",
       "  range: 0.15",
       "  supports: [{obstacle: nowhere}]\n  range: 0.15",
       {"key 'planner.supports[0].obstacle'", "no obstacle 'nowhere'"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    std::string text = base;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    TempDir tmp;
    const std::string file = tmp.write("bad.yaml", text);
    std::vector<std::string> parts = c.parts;
    parts.push_back(file + ":");
    test::expectError([&] { loadScenario(file); }, parts);
  }
  // a goal without a planner, and `nspg run` on a scenario without stances
  TempDir tmp;
  const std::string file = tmp.write("plan.yaml", base);
  test::expectError([&] { runScenario(loadScenario(file)); }, {file, "no 'stances'", "nspg plan"});
  const test::CliRun cli = test::runCli("plan " + file + " --out " + tmp.path() + " --max-calls 0");
  EXPECT_NE(cli.status, 0);
  EXPECT_NE(cli.out.find("--max-calls"), std::string::npos) << cli.out;
}

// libompl brings Debian's Boost 1.74 beside the wheels' 1.90; both export the same symbols and
// the first loaded serves every library. Pinocchio and Coal must bind to the Boost they were
// built with (docs/design.md, "Contact planner"): resolve every symbol at start-up and read
// the dynamic linker's bindings.
TEST(ContactPlanner, PinocchioAndCoalBindToTheWheelsBoost) {
  TempDir dir;
  const test::CliRun r =
      test::runShell("LD_BIND_NOW=1 LD_DEBUG=bindings LD_DEBUG_OUTPUT=" + dir.path() + "/ld" + " " +
                     NSPG_CLI + " --version");
  ASSERT_EQ(r.status, 0) << r.out;
  std::string log;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    log += test::readFile(e.path().string());
  int checked = 0;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    const bool from_wheels = line.find("binding file") != std::string::npos &&
                             (line.find("libpinocchio") != std::string::npos ||
                              line.find("libcoal") != std::string::npos) &&
                             line.find("binding file /lib") == std::string::npos;
    const auto to = line.find("] to ");
    if (!from_wheels || to == std::string::npos) continue;
    const std::string target = line.substr(to, line.find(": normal symbol") - to);
    if (target.find("libboost_") == std::string::npos) continue;
    ++checked;
    EXPECT_EQ(target.find(".so.1.74"), std::string::npos) << line;
  }
  EXPECT_GT(checked, 0) << "no Boost binding of Pinocchio or Coal seen:\n" << log.substr(0, 2000);
}

}  // namespace
}  // namespace nspg
