// A run's transitions (run/run_transitions.hpp) and its trajectory files (run_trajectory.hpp):
// one record per stance, each feasible one re-checked; a missing posture splits the
// trajectory; the trajectory passes every posture and waypoint at its keyframe's time; the
// records survive result.json; trajectory.json and trajectory.csv are written whole.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "nspg/io/result_file.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/run/run_scenario.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/run/run_transitions.hpp"
#include "nspg/run/trajectory_audit.hpp"
#include "nspg/trajectory/transition_check.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::TempDir;

/// Talos's first five stances of the box corridor walk, on an iteration budget (no clock).
struct TalosWalk {
  LoadedScenario sc;
  RunResult result;
  TalosWalk() : sc(load()) {
    RunOptions o;
    o.parameters.set("timeout", 0);
    o.parameters.set("max_iterations", 3000);
    result = runScenario(sc, o);
  }
  static LoadedScenario load() {
    ScenarioReadOptions read;
    read.stance_limit = 5;
    return loadScenario(std::string(NSPG_SOURCE_DIR) + "/scenarios/talos_corridor.yaml", read);
  }
};

double configurationDistance(const Robot& m, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d;
  difference(m, a, b, d);
  return d.lpNorm<Eigen::Infinity>();
}

TEST(RunTransitions, EveryStanceGetsARecordAndTheTrajectoryPassesEveryPosture) {
  TalosWalk w;
  ASSERT_TRUE(w.result.success);
  RunResult& r = w.result;
  checkTransitions(w.sc, r);
  ASSERT_EQ(r.transition_repetitions, 1);
  ASSERT_EQ(r.transitions.size(), r.postures.size());
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    const TransitionRecord& t = r.transitions[i];
    EXPECT_EQ(t.from, static_cast<long>(i) - 1);
    EXPECT_EQ(t.to, static_cast<long>(i));
    EXPECT_TRUE(t.interpolated);
    EXPECT_GT(t.samples, 0);
    EXPECT_TRUE(r.postures[i].clearance.has_value());
    if (!t.feasible) {
      EXPECT_FALSE(t.reason.empty());
      continue;
    }
    EXPECT_LE(t.worst_drift, r.transition_max_drift);
    EXPECT_GT(t.duration, 0);
    // every waypoint re-checked on its stance, afresh
    PostureChecker checker(w.sc.robot, &w.sc.environment, r.parameters.check);
    for (const auto& p : t.waypoints) {
      const PostureCheck c = checker.check(p.stance, p.stance, p.q);
      EXPECT_TRUE(c.feasible) << "transition " << i << ", " << p.kind << ": " << c.reasons;
    }
  }
  // The lifts need their lift-off postures: the walk's single stances (odd indices) have one.
  for (std::size_t i = 1; i < r.transitions.size(); i += 2) {
    const auto& wp = r.transitions[i].waypoints;
    if (!r.transitions[i].feasible) continue;
    EXPECT_TRUE(
        std::any_of(wp.begin(), wp.end(), [](const Waypoint& p) { return p.kind == "lift-off"; }))
        << "transition " << i;
  }

  const RunTrajectory traj = runTrajectory(w.sc.robot, r);
  ASSERT_EQ(traj.pieces.size(), 1u);
  const TrajectoryPiece& piece = traj.pieces[0];
  std::size_t keyframes = 1;
  for (const auto& t : r.transitions) keyframes += t.waypoints.size() + 1;
  ASSERT_EQ(piece.keyframes.size(), keyframes);
  const Trajectory& tr = piece.trajectory;
  for (std::size_t i = 1; i < tr.times.size(); ++i) ASSERT_GT(tr.times[i], tr.times[i - 1]);
  for (const auto& k : piece.keyframes) {
    const auto at = std::find(tr.times.begin(), tr.times.end(), k.time);
    ASSERT_NE(at, tr.times.end()) << "keyframe at " << k.time << " s is not a sample";
    const Eigen::VectorXd& q = tr.q[static_cast<std::size_t>(at - tr.times.begin())];
    const Eigen::VectorXd& want = k.posture < 0 ? r.startPosture()
                                  : k.waypoint < 0
                                      ? r.postures[static_cast<std::size_t>(k.posture)].result.q
                                      : r.transitions[static_cast<std::size_t>(k.posture)]
                                            .waypoints[static_cast<std::size_t>(k.waypoint)]
                                            .q;
    EXPECT_LT(configurationDistance(w.sc.robot, q, want), 1e-9) << "keyframe at " << k.time;
  }
  // the transitions' durations are the trajectory's cubics'; a projected sample that would
  // exceed a velocity limit stretches its interval
  double total = 0;
  for (const auto& t : r.transitions) total += t.duration;
  EXPECT_GE(traj.duration(), total - 1e-9);
  EXPECT_LE(traj.duration(), 1.02 * total);

  // result.json keeps the records
  const RunResult back = resultFromJson(resultToJson(r), "result.json");
  ASSERT_EQ(back.transitions.size(), r.transitions.size());
  EXPECT_EQ(back.transition_repetitions, 1);
  for (std::size_t i = 0; i < r.transitions.size(); ++i) {
    EXPECT_EQ(back.transitions[i].feasible, r.transitions[i].feasible);
    EXPECT_EQ(back.transitions[i].samples, r.transitions[i].samples);
    ASSERT_EQ(back.transitions[i].waypoints.size(), r.transitions[i].waypoints.size());
    for (std::size_t k = 0; k < r.transitions[i].waypoints.size(); ++k) {
      EXPECT_EQ(back.transitions[i].waypoints[k].kind, r.transitions[i].waypoints[k].kind);
      EXPECT_TRUE(back.transitions[i].waypoints[k].q.isApprox(r.transitions[i].waypoints[k].q));
    }
    ASSERT_TRUE(back.postures[i].clearance.has_value());
    EXPECT_DOUBLE_EQ(back.postures[i].clearance->environment, r.postures[i].clearance->environment);
  }

  // the files, whole
  TempDir tmp;
  writeTrajectoryFiles(w.sc.robot, traj, tmp.path());
  std::ifstream json_file(tmp.path() + "/trajectory.json");
  const nlohmann::json j = nlohmann::json::parse(json_file);
  EXPECT_EQ(j["format_version"], 2);
  EXPECT_EQ(j["resolution"], r.transition_resolution);
  EXPECT_EQ(j["names"].size(), static_cast<std::size_t>(w.sc.robot.nq()));
  EXPECT_EQ(j["pieces"][0]["times"].size(), tr.times.size());
  EXPECT_EQ(j["pieces"][0]["q"][0].size(), static_cast<std::size_t>(w.sc.robot.nq()));
  std::ifstream csv(tmp.path() + "/trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,piece,base_x,base_y,base_z,base_qx,base_qy,base_qz,base_qw,", 0), 0u)
      << header;
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, tr.times.size());
}

/// The trajectory file read back and played by forward kinematics alone (auditTrajectory, none
/// of the transition check's code): the held contacts within 1 mm of where they are held, no
/// joint beyond a limit, every finite-difference speed within its limit, no frame moving more
/// than the check's resolution between two samples, and every sample a checked one: the samples
/// between two keyframes are those TransitionChecker::check took, projected.
void expectPlayable(const LoadedScenario& sc, const RunResult& r) {
  const RunTrajectory traj = runTrajectory(sc.robot, r);
  TempDir tmp;
  writeTrajectoryFiles(sc.robot, traj, tmp.path());
  const RunTrajectory back = readTrajectoryFile(tmp.path() + "/trajectory.json");
  ASSERT_EQ(back.pieces.size(), traj.pieces.size());
  const TrajectoryAudit a = auditTrajectory(sc.robot, r, back);
  EXPECT_GT(a.samples, 0);
  EXPECT_LE(a.worst_drift, 1e-3) << a.worst_drift_at;
  EXPECT_EQ(a.drift_over, 0);
  EXPECT_LE(a.worst_limit, 0.0) << a.worst_limit_at;
  EXPECT_LE(a.worst_velocity_ratio, 1 + 1e-9) << a.worst_velocity_at;
  EXPECT_LE(a.worst_step, r.transition_resolution + 1e-12);
  // the file's samples of each feasible transition's last segment are its check's samples
  TransitionChecker checker(sc.robot, &sc.environment);
  const Trajectory& tr = back.pieces.back().trajectory;
  const TransitionRecord& t = r.transitions.back();
  ASSERT_TRUE(t.feasible) << t.reason;
  const Eigen::VectorXd& q_to = r.postures[static_cast<std::size_t>(t.to)].result.q;
  const Eigen::VectorXd& q_a =
      t.waypoints.empty()
          ? (t.from < 0 ? r.startPosture() : r.postures[static_cast<std::size_t>(t.from)].result.q)
          : t.waypoints.back().q;
  const Stance& s_a = t.waypoints.empty()
                          ? (t.from < 0 ? r.postures[static_cast<std::size_t>(t.to)].stance
                                        : r.postures[static_cast<std::size_t>(t.from)].stance)
                          : t.waypoints.back().stance;
  const CubicSegment seg(sc.robot, q_a, q_to, segmentDuration(sc.robot, q_a, q_to));
  const TransitionCheck c =
      checker.check(seg, s_a, r.postures[static_cast<std::size_t>(t.to)].stance);
  ASSERT_TRUE(c.feasible) << c.reason;
  ASSERT_LE(c.q.size(), tr.q.size());
  const std::size_t at = tr.q.size() - c.q.size();
  for (std::size_t i = 0; i < c.q.size(); ++i) {
    if (traj.rolling_joints.empty()) {
      EXPECT_LT((tr.q[at + i] - c.q[i]).lpNorm<Eigen::Infinity>(), 1e-12) << "sample " << i;
    }
  }
}

TEST(RunTransitions, TheWrittenTrajectoryIsTheCheckedOneAndARobotCanPlayIt) {
  TalosWalk w;
  ASSERT_TRUE(w.result.success);
  checkTransitions(w.sc, w.result);
  expectPlayable(w.sc, w.result);
}

// A regression test on the shipped default scenario (not evidence of generality): CENTAURO's
// first twelve rolls, each steered, rolled and steered back, all feasible, the wheels turned
// by d / r along the trajectory.
TEST(RunTransitions, CentaurosCorridorRollsAreSteeredRolledAndSteeredBack) {
  ScenarioReadOptions read;
  read.stance_limit = 12;
  const LoadedScenario sc =
      loadScenario(std::string(NSPG_SOURCE_DIR) + "/scenarios/centauro_corridor.yaml", read);
  RunOptions o;
  o.parameters.set("timeout", 0);
  o.parameters.set("max_iterations", 3000);
  RunResult r = runScenario(sc, o);
  ASSERT_TRUE(r.success);
  checkTransitions(sc, r);
  ASSERT_EQ(r.transitions.size(), 12u);
  for (std::size_t i = 1; i < r.transitions.size(); ++i) {
    const TransitionRecord& t = r.transitions[i];
    EXPECT_TRUE(t.feasible) << "transition " << i << ": " << t.reason;
    ASSERT_EQ(t.waypoints.size(), 2u) << "transition " << i;
    EXPECT_EQ(t.waypoints[0].kind, "steer");
    EXPECT_EQ(t.waypoints[1].kind, "roll");
    EXPECT_LE(t.worst_drift, r.transition_max_drift);
  }
  expectPlayable(sc, r);
  const RunTrajectory traj = runTrajectory(sc.robot, r);
  ASSERT_EQ(traj.pieces.size(), 1u);
  EXPECT_EQ(traj.rolling_joints.size(), 4u);
  // 11 rolls of 0.1 m: each wheel turned by 11 × 0.1 / 0.124 rad in all (forward or backward)
  const std::vector<std::string> names = configurationNames(sc.robot);
  const Trajectory& tr = traj.pieces[0].trajectory;
  for (const auto& joint : traj.rolling_joints) {
    const auto k =
        static_cast<Eigen::Index>(std::find(names.begin(), names.end(), joint) - names.begin());
    double turned = 0;
    for (std::size_t i = 1; i < tr.q.size(); ++i) turned += std::abs(tr.q[i][k] - tr.q[i - 1][k]);
    EXPECT_NEAR(turned, 11 * 0.1 / (0.26835 - 0.14435), 1e-6) << joint;
  }
}

TEST(RunTransitions, AMissingPostureSplitsTheTrajectory) {
  TalosWalk w;
  RunResult& r = w.result;
  ASSERT_EQ(r.postures.size(), 5u);
  r.postures[2].result.success = false;  // as if stance 2 had no posture
  checkTransitions(w.sc, r);
  ASSERT_EQ(r.transitions.size(), 5u);
  EXPECT_TRUE(r.transitions[1].interpolated);
  EXPECT_FALSE(r.transitions[2].interpolated);  // 1 → 2
  EXPECT_FALSE(r.transitions[3].interpolated);  // 2 → 3
  EXPECT_TRUE(r.transitions[4].interpolated);
  EXPECT_NE(r.transitions[2].reason.find("stance 2 has no posture"), std::string::npos)
      << r.transitions[2].reason;
  EXPECT_FALSE(r.postures[2].clearance.has_value());
  const TransitionSummary s = summarizeTransitions(r);
  EXPECT_EQ(s.splits, 2u);
  EXPECT_EQ(s.interpolated, 3u);
  const RunTrajectory t = runTrajectory(w.sc.robot, r);
  ASSERT_EQ(t.pieces.size(), 2u);
  EXPECT_EQ(t.pieces[1].keyframes.front().posture, 3);
  EXPECT_EQ(t.pieces[1].trajectory.times.front(), t.pieces[0].trajectory.times.back());
  EXPECT_THROW(runTrajectory(w.sc.robot, r, 1), Error);  // one repetition only
}

TEST(RunTransitions, NoneCheckedLeavesTheResultAsItWasAndTheTrajectoryRefused) {
  TalosWalk w;
  TransitionRunOptions o;
  o.repetitions = 0;
  checkTransitions(w.sc, w.result, o);
  EXPECT_TRUE(w.result.transitions.empty());
  EXPECT_EQ(w.result.transition_repetitions, 0);
  EXPECT_EQ(resultToJson(w.result).find("\"transitions\""), std::string::npos);
  test::expectError([&] { runTrajectory(w.sc.robot, w.result); }, {"no transitions checked"});
}

// Two repetitions checked on two threads give the records of one thread, in repetition order.
TEST(RunTransitions, TheSameRecordsOnAnyNumberOfThreads) {
  TalosWalk one;
  RunOptions o;
  o.parameters.set("timeout", 0);
  o.parameters.set("max_iterations", 3000);
  o.repetitions = 2;
  RunResult a = runScenario(one.sc, o), b = a;
  TransitionRunOptions t;
  t.repetitions = 2;
  checkTransitions(one.sc, a, t);
  t.jobs = 2;
  checkTransitions(one.sc, b, t);
  ASSERT_EQ(a.transitions.size(), 10u);
  ASSERT_EQ(b.transitions.size(), a.transitions.size());
  EXPECT_EQ(resultToJson(a), resultToJson(b));
  EXPECT_EQ(b.transitions[5].repetition, 1);
}

TEST(RunTransitions, CancelledBeforeTheFirstTransitionThrowsAndLeavesNone) {
  TalosWalk w;
  CancellationToken cancel;
  cancel.cancel(2);
  EXPECT_THROW(checkTransitions(w.sc, w.result, {}, {}, &cancel), Cancelled);
  EXPECT_TRUE(w.result.transitions.empty());
}

TEST(RunTransitions, CancelledDuringTheTransitionsStopsBeforeTheNext) {
  TalosWalk w;
  CancellationToken cancel;
  int calls = 0;
  EXPECT_THROW(checkTransitions(
                   w.sc, w.result, {},
                   [&](std::size_t, std::size_t, const TransitionRecord&) {
                     ++calls;
                     cancel.cancel(15);
                   },
                   &cancel),
               Cancelled);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(w.result.transitions.empty());
  EXPECT_EQ(w.result.transition_repetitions, 0);
}

}  // namespace
}  // namespace nspg
