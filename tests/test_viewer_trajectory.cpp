// The viewer of a run with transitions: the trajectory's samples thinned out (keyframes and
// piece ends kept, the step budget and the rate respected), placements equal to forward
// kinematics at the kept samples, and the page's scene.js (timeline, infeasible intervals,
// splits, clearance, its size against the posture timeline's). The transitions are made by
// hand on the shipped CENTAURO corridor: `nspg run` does not check them yet.
//
// NSPG_VIEWER_TRAJECTORY_OUT=DIR: the page of that run is also written into DIR, for the browser
// test (tests/viewer_test.sh); NSPG_VIEWER_TRAJECTORY_SCENARIO: another shipped scenario.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "nspg/robot/kinematics.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/viewer/trajectory_scene.hpp"
#include "nspg/viewer/viewer_page.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

using viewer::TrajectoryStep;

std::string scenarioPath() {
  const char* s = std::getenv("NSPG_VIEWER_TRAJECTORY_SCENARIO");
  return s && *s ? std::string(s) : sourceDir() + "/scenarios/centauro_corridor.yaml";
}

const LoadedScenario& scenario() {
  static const LoadedScenario sc = loadScenario(scenarioPath());
  return sc;
}

/// The posture a waypoint is made of here: halfway from a to b on the configuration manifold.
Eigen::VectorXd midway(const Robot& robot, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd v, q;
  difference(robot, a, b, v);
  integrate(robot, a, v, 0.5, q);
  return q;
}

/// The scenario's run (repetition 0), with transitions as a run that checks them would give:
/// posture 11 not found (a split), the transition into posture 6 infeasible, the one into
/// posture 3 repaired by a midpoint waypoint, and a clearance for every found posture.
const RunResult& runWithTransitions() {
  static const RunResult r = [] {
    RunOptions options;
    options.repetitions = 1;
    options.parameters.set("timeout", 0.0);
    options.parameters.set("max_iterations", 2000);
    RunResult run = runScenario(scenario(), options);
    if (run.postures.size() < 14) throw Error("the test needs 14 postures");
    run.postures[10].result.success = false;
    run.postures[10].result.message = "test: no posture found";
    const Robot& robot = scenario().robot;
    for (std::size_t i = 0; i < run.postures.size(); ++i) {
      PostureRecord& p = run.postures[i];
      if (p.result.success)
        p.clearance = Clearance{0.1 + 0.001 * static_cast<double>(i), "wheel_1", "wall_left", 0.05,
                                "pelvis/knee_1"};
      TransitionRecord t;
      t.from = static_cast<long>(i) - 1;
      t.to = static_cast<long>(i);
      t.interpolated = p.result.success && (i == 0 || run.postures[i - 1].result.success);
      t.feasible = t.interpolated && i != 5;
      t.duration = 0.8;
      t.samples = 32;
      t.worst_drift = 2e-4;
      t.min_clearance = 0.04;
      if (!t.feasible && t.interpolated) t.reason = "in collision: test";
      if (i == 2) {
        const Eigen::VectorXd& a = run.postures[1].result.q;
        t.waypoints.push_back({midway(robot, a, p.result.q), "midpoint", p.stance});
      }
      run.transitions.push_back(std::move(t));
    }
    run.transition_repetitions = 1;
    return run;
  }();
  return r;
}

const RunTrajectory& trajectory() {
  static const RunTrajectory t = runTrajectory(scenario().robot, runWithTransitions(), 0);
  return t;
}

std::size_t sampleOf(const TrajectoryPiece& piece, double time) {
  const auto& ts = piece.trajectory.times;
  for (std::size_t i = 0; i < ts.size(); ++i)
    if (std::abs(ts[i] - time) < 1e-9) return i;
  ADD_FAILURE() << "no sample at " << time;
  return 0;
}

bool kept(const std::vector<TrajectoryStep>& steps, int piece, std::size_t sample) {
  for (const auto& s : steps)
    if (s.piece == piece && s.sample == sample) return true;
  return false;
}

TEST(ViewerTrajectory, TheHandMadeRunSplitsAndMarksItsInfeasibleTransition) {
  const RunTrajectory& t = trajectory();
  ASSERT_EQ(t.pieces.size(), 2u);
  EXPECT_EQ(t.pieces[0].infeasible.size(), 1u);
  EXPECT_GT(t.duration(), 1.0);
}

TEST(ViewerTrajectory, DecimationKeepsKeyframesEndsAndTheBudget) {
  const RunTrajectory& t = trajectory();
  std::size_t samples = 0, keyframes = 0;
  for (const auto& p : t.pieces) {
    samples += p.trajectory.times.size();
    keyframes += p.keyframes.size();
  }
  for (const auto& [rate, budget] :
       {std::pair{25.0, std::size_t{120}}, {25.0, std::size_t{1500}}, {5.0, std::size_t{100000}}}) {
    SCOPED_TRACE(std::to_string(rate) + " Hz, " + std::to_string(budget) + " steps");
    const auto steps = viewer::decimateTrajectory(t, rate, budget);
    EXPECT_LE(steps.size(), budget);
    EXPECT_LT(steps.size(), samples);
    EXPECT_GE(steps.size(), keyframes);
    for (std::size_t p = 0; p < t.pieces.size(); ++p) {
      const TrajectoryPiece& piece = t.pieces[p];
      const int pi = static_cast<int>(p);
      EXPECT_TRUE(kept(steps, pi, 0));
      EXPECT_TRUE(kept(steps, pi, piece.trajectory.times.size() - 1));
      for (const auto& k : piece.keyframes)
        EXPECT_TRUE(kept(steps, pi, sampleOf(piece, k.time))) << "keyframe at " << k.time;
    }
    // In time order, no sample twice, and no gap wider than the rate asks (where there is room).
    const double effective = std::min(rate, static_cast<double>(budget - keyframes) / t.duration());
    for (std::size_t i = 1; i < steps.size(); ++i) {
      ASSERT_GE(steps[i].time, steps[i - 1].time);
      if (steps[i].piece != steps[i - 1].piece) continue;
      EXPECT_GT(steps[i].sample, steps[i - 1].sample);
      EXPECT_LE(steps[i].time - steps[i - 1].time, 1.0 / (0.5 * effective) + 0.02) << i;
    }
    if (budget >= 100000) {  // the rate alone decides: about `rate` steps a second
      const double n = rate * t.duration();
      EXPECT_LE(static_cast<double>(steps.size()), n + static_cast<double>(keyframes) + 1);
      EXPECT_GE(static_cast<double>(steps.size() + keyframes), n);
    }
  }
  expectError([&] { viewer::decimateTrajectory(t, 0.0, 100); }, {"rate", "> 0"});
}

TEST(ViewerTrajectory, PlacementsAreForwardKinematicsAtTheKeptSamples) {
  const Robot& robot = scenario().robot;
  const RunTrajectory& t = trajectory();
  viewer::TrajectorySceneOptions options;
  options.max_steps = 80;
  options.scene.frames = {"pelvis", "contact_1"};
  const viewer::TrajectoryScene scene = viewer::exportTrajectoryScene(robot, t, options);
  ASSERT_LE(scene.steps.size(), 80u);
  ASSERT_EQ(scene.robot.steps.size(), scene.steps.size());
  ASSERT_EQ(scene.robot.frame_placements.size(), scene.steps.size());
  RobotData data(robot);
  for (std::size_t i = 0; i < scene.steps.size(); ++i) {
    const TrajectoryStep& s = scene.steps[i];
    const Trajectory& tr = t.pieces[static_cast<std::size_t>(s.piece)].trajectory;
    EXPECT_DOUBLE_EQ(s.time, tr.times[s.sample]);
    const Eigen::VectorXd& q = tr.q[s.sample];
    forwardKinematics(robot, data, q);
    for (std::size_t f = 0; f < options.scene.frames.size(); ++f) {
      const Eigen::Isometry3d T =
          framePlacement(robot, data, robot.frameId(options.scene.frames[f]));
      EXPECT_LT((scene.robot.frame_placements[i][f].translation() - T.translation()).norm(), 1e-9);
      EXPECT_LT((scene.robot.frame_placements[i][f].linear() - T.linear()).norm(), 1e-9);
    }
    EXPECT_LT((scene.robot.com[i] - centerOfMass(robot, data, q)).norm(), 1e-9);
  }
  ASSERT_EQ(scene.keyframe_steps.size(), t.pieces.size());
  for (std::size_t p = 0; p < t.pieces.size(); ++p)
    for (std::size_t k = 0; k < t.pieces[p].keyframes.size(); ++k)
      EXPECT_DOUBLE_EQ(scene.steps[static_cast<std::size_t>(scene.keyframe_steps[p][k])].time,
                       t.pieces[p].keyframes[k].time);
}

/// scene.js's window.NSPG_SCENE as JSON.
nlohmann::json sceneOf(const std::string& dir) {
  std::string js = readFile(dir + "/scene.js");
  const std::string head = "window.NSPG_SCENE = ";
  EXPECT_EQ(js.rfind(head, 0), 0u);
  js = js.substr(head.size());
  js = js.substr(0, js.rfind(';'));
  return nlohmann::json::parse(js);
}

TEST(ViewerTrajectory, PageOfARunWithTransitions) {
  const RunResult& r = runWithTransitions();
  const LoadedScenario& sc = scenario();
  TempDir dir;
  const std::string with = dir.path() + "/trajectory", without = dir.path() + "/postures";
  std::filesystem::create_directories(with);
  std::filesystem::create_directories(without);
  const auto files = viewer::writeViewer(r, sc.robot, sc.environment, with);
  RunResult plain = r;
  plain.transitions.clear();
  plain.transition_repetitions = 0;
  const auto plain_files = viewer::writeViewer(plain, sc.robot, sc.environment, without);

  const auto s = sceneOf(with);
  ASSERT_TRUE(s.contains("trajectory"));
  const auto& t = s["trajectory"];
  EXPECT_NEAR(t["duration"].get<double>(), trajectory().duration(), 1e-9);
  EXPECT_EQ(t["infeasible"].size(), 1u);
  ASSERT_EQ(t["splits"].size(), 1u);
  EXPECT_EQ(t["splits"][0]["skipped"], nlohmann::json::array({10}));
  EXPECT_EQ(t["transitions"].size(), r.postures.size());
  EXPECT_LE(s["steps"]["count"].get<std::size_t>(), viewer::TrajectorySceneOptions{}.max_steps);
  // At most 25 Hz between keyframes, each keyframe on top.
  EXPECT_LE(s["steps"]["count"].get<double>(),
            25.0 * trajectory().duration() + static_cast<double>(s["keyframes"].size()) + 1);
  // The keyframes: the start, every found posture, the waypoint, in time order.
  const auto& keys = s["keyframes"];
  std::size_t found = 0;
  for (const auto& p : r.postures) found += p.result.success;
  ASSERT_EQ(keys.size(), 1 + found + 1);
  EXPECT_EQ(keys[0]["label"], "start");
  EXPECT_EQ(keys[1]["label"], "posture 1");
  EXPECT_EQ(keys[2]["label"], "posture 2");
  EXPECT_EQ(keys[3]["label"], "waypoint 1/1 (midpoint) → posture 3");
  EXPECT_EQ(keys[3]["kind"], "midpoint");
  for (std::size_t k = 1; k < keys.size(); ++k)
    EXPECT_GE(keys[k]["time"].get<double>(), keys[k - 1]["time"].get<double>());
  EXPECT_EQ(s["postures"][0]["label"], "posture 1");
  EXPECT_NEAR(s["postures"][0]["clearance"]["environment"].get<double>(), 0.1, 1e-12);
  EXPECT_EQ(s["postures"][0]["clearance"]["self_pair"], "pelvis/knee_1");
  EXPECT_TRUE(s["postures"][10]["clearance"].is_null());

  // The posture timeline, as before: no trajectory; the start and each posture.
  const auto p = sceneOf(without);
  EXPECT_FALSE(p.contains("trajectory"));
  EXPECT_EQ(p["keyframes"].size(), r.postures.size() + 1);
  EXPECT_EQ(p["keyframes"][1]["label"], "posture 1");
  // The trajectory's page stays within twice the posture timeline's.
  const auto size = [](const std::string& d) {
    return std::filesystem::file_size(d + "/scene.js");
  };
  std::printf("scene.js: %zu bytes (trajectory, %zu steps), %zu bytes (postures, %zu steps)\n",
              static_cast<std::size_t>(size(with)), s["steps"]["count"].get<std::size_t>(),
              static_cast<std::size_t>(size(without)), p["steps"]["count"].get<std::size_t>());
  EXPECT_LT(size(with), 2 * size(without));
  EXPECT_GT(files.bytes, plain_files.bytes / 2);

  if (const char* out = std::getenv("NSPG_VIEWER_TRAJECTORY_OUT"); out && *out) {
    std::filesystem::create_directories(out);
    viewer::writeViewer(r, sc.robot, sc.environment, out);
  }
}

TEST(ViewerTrajectory, ATrajectoryThatCantBeDrawnLeavesThePostures) {
  RunResult r = runWithTransitions();
  r.transitions[3].waypoints.push_back({Eigen::VectorXd::Zero(3), "midpoint", {}});
  const LoadedScenario& sc = scenario();
  TempDir dir;
  const auto files = viewer::writeViewer(r, sc.robot, sc.environment, dir.path());
  ASSERT_EQ(files.warnings.size(), 1u);
  EXPECT_NE(files.warnings[0].find("the trajectory is not drawn"), std::string::npos);
  EXPECT_NE(files.warnings[0].find("trajectory: posture"), std::string::npos) << files.warnings[0];
  const auto s = sceneOf(dir.path());
  EXPECT_FALSE(s.contains("trajectory"));
  EXPECT_EQ(s["keyframes"].size(), r.postures.size() + 1);
  EXPECT_EQ(s["warnings"][0], files.warnings[0]);
}

// The figures of `python -m nspg.plot` beside the page are linked from it; other files are not.
TEST(ViewerTrajectory, ThePlotsBesideThePageAreLinked) {
  const RunResult& r = runWithTransitions();
  const LoadedScenario& sc = scenario();
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/plots");
  for (const char* f : {"plots/table3.png", "plots/table3.svg", "plots/failures_x_T0.5.png",
                        "iterations.png", "photo.png"})
    std::ofstream(dir.path() + "/" + f) << "png";
  viewer::writeViewer(r, sc.robot, sc.environment, dir.path());
  EXPECT_EQ(
      sceneOf(dir.path())["plots"],
      nlohmann::json::array({"iterations.png", "plots/failures_x_T0.5.png", "plots/table3.png"}));
  TempDir none;
  viewer::writeViewer(r, sc.robot, sc.environment, none.path());
  EXPECT_TRUE(sceneOf(none.path())["plots"].empty());
}

}  // namespace
}  // namespace nspg::test
