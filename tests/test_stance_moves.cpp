// Stance moves that narrow and widen on purpose (planner keys `mirror`, `goal_offsets`) and the
// planner calls' own iteration budget (`call_iterations`): CENTAURO's axles narrow their track
// together to roll onto a strip narrower than its homing track, every path posture re-checked.

#include <gtest/gtest.h>

#include <string>

#include "nspg/generator/posture_check.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

/// The floor before x = 0.6 and a strip |y| <= 0.33 after it: homing_balanced's wheels, at
/// |y| = 0.366 and x = ±0.49, must narrow to stand on the strip at the goal.
std::string narrowStrip(const std::string& planner_keys) {
  const std::string supports = R"(  supports:
    - {obstacle: floor, name: wide, region: {min: [-10, -10], max: [0.6, 10]}}
    - {obstacle: floor, name: strip, region: {min: [0.6, -0.33], max: [10, 0.33]}}
)";
  return test::centauroScene(1.15, "", supports, planner_keys);
}

Eigen::Vector2d xy(const Contact& c) { return c.position.head<2>(); }

TEST(StanceMoves, MirroredAxlesNarrowTheirTrackTogether) {
  test::TempDir tmp;
  const LoadedScenario sc = loadScenario(
      tmp.write("strip.yaml",
                narrowStrip("  mirror: [[contact_1, contact_2], [contact_3, contact_4]]\n"
                            "  substep: 0.03\n  goal_offsets: nearest\n  call_iterations: 100\n")));
  ASSERT_EQ(sc.scenario.planner->mirror.size(), 2u);
  PlanOptions o;
  o.planner.set("planner", std::string("rrt_prefix"));
  o.planner.set("max_calls", 3000LL);
  const RunResult r = planScenario(sc, o);
  const PlannerRun& run = r.planner->runs.at(0);
  ASSERT_TRUE(run.stats.goal_reached) << run.stats.message;
  ASSERT_GE(r.postures.size(), 2u);
  const Stance& start = r.postures.front().stance;
  // The stance frame's heading: the placed start's base yaw (its placement may turn it a little).
  ASSERT_TRUE(r.start_placed.has_value());
  const Eigen::Matrix3d R0 =
      Eigen::Quaterniond(r.start_placed->q.segment<4>(3)).normalized().toRotationMatrix();
  const Eigen::Rotation2Dd to_frame(-std::atan2(R0(1, 0), R0(0, 0)));
  PostureChecker checker(sc.robot, &sc.environment, r.parameters.check);
  for (const auto& p : r.postures) {
    const PostureCheck c = checker.check(p.stance, p.stability_stance, p.result.q);
    EXPECT_TRUE(c.feasible) << "posture " << p.index << ": " << c.reasons;
    EXPECT_LE(p.result.iterations, 100) << "posture " << p.index;
    // The heading is the start's (no `heading` key): with d_b = (d_a.x, -d_a.y) each pair
    // moves alike along x, and y_a + y_b moves by twice the frame's shift, the same for both.
    Eigen::Vector2d d[4];
    for (int k = 0; k < 4; ++k)
      d[k] = to_frame * (xy(p.stance.contacts[k]) - xy(start.contacts[k]));
    EXPECT_NEAR(d[0].x(), d[1].x(), 1e-6) << "posture " << p.index;
    EXPECT_NEAR(d[2].x(), d[3].x(), 1e-6) << "posture " << p.index;
    EXPECT_NEAR(d[0].y() + d[1].y(), d[2].y() + d[3].y(), 1e-6) << "posture " << p.index;
  }
  // On the strip: both axles narrower than at the start.
  const Stance& last = r.postures.back().stance;
  for (int a : {0, 2}) {
    const double before =
        std::abs(start.contacts[a].position.y() - start.contacts[a + 1].position.y());
    const double after =
        std::abs(last.contacts[a].position.y() - last.contacts[a + 1].position.y());
    EXPECT_LT(after, 0.66) << "axle " << a / 2;
    EXPECT_LT(after, before - 0.03) << "axle " << a / 2;
  }
  // The budget is in result.json and read back.
  const std::string out = tmp.path() + "/result.json";
  writeResultFile(r, out);
  EXPECT_EQ(readResultFile(out).planner->call_iterations, 100);
}

TEST(StanceMoves, MirrorPairsAreCheckedWithTheirLine) {
  test::TempDir tmp;
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"  mirror: [[contact_1, contact_9]]\n", {"planner.mirror[0]", "'contact_9'"}},
      {"  mirror: [[contact_1, contact_2], [contact_2, contact_3]]\n",
       {"planner.mirror[1]", "'contact_2' is in two pairs"}},
      {"  mirror: [[contact_1]]\n", {"planner.mirror[0]", "a pair"}},
      {"  mirror: [[contact_1, contact_1]]\n", {"planner.mirror[0]", "itself"}},
  };
  for (const auto& [keys, parts] : cases) {
    SCOPED_TRACE(keys);
    const std::string file = tmp.write("bad.yaml", narrowStrip(keys));
    std::vector<std::string> expected = parts;
    expected.push_back(file + ":");
    test::expectError([&] { loadScenario(file); }, expected);
  }
  // Boxes that don't mirror each other.
  std::string text = narrowStrip("  mirror: [[contact_1, contact_2]]\n");
  const std::string from = "{frame: contact_2, type: point";
  text.replace(text.find(from), from.size(),
               "{frame: contact_2, reach: {min: [-0.05, 0], max: [0.05, 0.05]}, type: point");
  const std::string file = tmp.write("boxes.yaml", text);
  test::expectError([&] { loadScenario(file); }, {file + ":", "not mirror images"});
}

}  // namespace
}  // namespace nspg
