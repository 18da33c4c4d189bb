#include "nspg/run/run_transitions.hpp"

#include <algorithm>
#include <mutex>

#include "nspg/collision/clearance.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/trajectory.hpp"
#include "util/parallel_for.hpp"

namespace nspg {
namespace {

TransitionRecord split(int rep, long from, long to, const std::string& why) {
  TransitionRecord t;
  t.repetition = rep;
  t.from = from;
  t.to = to;
  t.interpolated = false;
  t.reason = why + ": the trajectory splits here";
  return t;
}

TransitionRecord record(const RobotModel& robot, int rep, long from, long to,
                        const Eigen::VectorXd& q_from, const RepairedTransition& r,
                        const TrajectoryOptions& timing) {
  TransitionRecord t;
  t.repetition = rep;
  t.from = from;
  t.to = to;
  t.feasible = r.feasible;
  t.reason = r.reason;
  for (const auto& c : r.checks) {
    t.samples += c.samples;
    t.worst_drift = std::max(t.worst_drift, c.worst_drift);
    t.min_clearance = std::min(t.min_clearance, c.min_clearance);
  }
  const Eigen::VectorXd* a = &q_from;
  for (const auto& q : r.q) {
    t.duration += segmentDuration(robot, *a, q, timing);
    a = &q;
  }
  if (r.feasible)
    for (std::size_t k = 0; k + 1 < r.q.size(); ++k)
      t.waypoints.push_back({r.q[k], r.kinds[k], r.stances[k]});
  return t;
}

}  // namespace

TransitionSummary summarizeTransitions(const RunResult& result) {
  TransitionSummary s;
  for (const auto& t : result.transitions) {
    if (!t.interpolated) {
      ++s.splits;
      continue;
    }
    ++s.interpolated;
    s.feasible += t.feasible ? 1 : 0;
    s.waypoints += t.waypoints.size();
    s.worst_drift = std::max(s.worst_drift, t.worst_drift);
  }
  return s;
}

void checkTransitions(const LoadedScenario& ls, RunResult& result,
                      const TransitionRunOptions& options, const TransitionProgress& progress,
                      const CancellationToken* cancel) {
  const Robot& robot = ls.robot;
  const int reps = std::clamp(options.repetitions, 0, result.repetitions);
  result.transitions.clear();
  result.transition_repetitions = 0;
  if (reps == 0) return;
  std::vector<std::vector<std::size_t>> of(static_cast<std::size_t>(reps));
  for (std::size_t i = 0; i < result.postures.size(); ++i)
    if (result.postures[i].repetition < reps)
      of[static_cast<std::size_t>(result.postures[i].repetition)].push_back(i);
  std::size_t total = 0, done = 0;
  for (const auto& v : of) total += v.size();

  // Repetitions are independent: each its own checkers and generator (its seed), at once.
  std::vector<std::vector<TransitionRecord>> per(static_cast<std::size_t>(reps));
  std::mutex progress_lock;
  parallelFor(static_cast<std::size_t>(reps), options.jobs, [&](std::size_t r, int) {
    const int rep = static_cast<int>(r);
    CollisionChecker collisions(robot, ls.environment);
    RobotData data(robot);
    TransitionChecker checker(robot, &ls.environment, options.check);
    NSPGParameters p = result.parameters;
    p.seed = result.seed + static_cast<std::uint64_t>(rep);
    PostureGenerator generator(robot, &ls.environment, p);
    TransitionRepairOptions repair_options = options.repair;
    repair_options.timing = options.trajectory;  // the segments the trajectory writes
    TransitionRepair repair(checker, generator, repair_options);
    std::vector<TransitionRecord>& out = per[r];
    long previous = -1;  // q_start, on the first stance
    bool previous_found = true;
    for (const std::size_t i : of[r]) {
      PostureRecord& to = result.postures[i];
      if (cancel && cancel->cancelled()) throw Cancelled(cancel->signal());
      if (to.result.success)
        to.clearance =
            measureClearance(collisions, data, to.result.q, to.stance, options.clearance_range);
      const long here = static_cast<long>(i);
      if (!previous_found || !to.result.success) {
        const long missing = previous_found ? here : previous;
        out.push_back(
            split(rep, previous, here,
                  "stance " + std::to_string(result.postures[missing].index) + " has no posture"));
      } else {
        const Eigen::VectorXd& q_from =
            previous < 0 ? result.startPosture() : result.postures[previous].result.q;
        const Stance& from = previous < 0 ? to.stance : result.postures[previous].stance;
        const RepairedTransition repaired =
            repair.repair(q_from, from, to.result.q, to.stance, cancel);
        out.push_back(record(robot, rep, previous, here, q_from, repaired, options.trajectory));
        // q_start itself failing its first sample: the scenario's start is not on σ_0
        if (previous < 0 && !repaired.feasible && !repaired.checks.empty() &&
            repaired.checks.front().first_failure == 0)
          out.back().reason = "the start posture does not stand on stance 0: " + out.back().reason;
      }
      previous = here;
      previous_found = to.result.success;
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_lock);
        progress(++done, total, out.back());
      }
    }
  });
  std::vector<TransitionRecord> out;
  for (auto& v : per)
    for (auto& t : v) out.push_back(std::move(t));
  result.transitions = std::move(out);
  result.transition_repetitions = reps;
  result.transition_resolution = options.check.resolution;
  result.transition_max_drift = options.check.max_contact_drift;
}

}  // namespace nspg
