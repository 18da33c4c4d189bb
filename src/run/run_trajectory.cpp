#include "nspg/run/run_trajectory.hpp"

#include <algorithm>
#include <set>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/cubic_segment.hpp"
#include "nspg/trajectory/transition_check.hpp"
#include "nspg/trajectory/wheel.hpp"

namespace nspg {
namespace {

/// A posture the trajectory passes through: as stored in the result (`raw`, what the check
/// sampled), as the trajectory holds it (`q`: the rolling joints integrated), and its stance.
struct Key {
  Eigen::VectorXd raw, q;
  const Stance* stance = nullptr;
  TrajectoryKeyframe frame;
};

struct PieceInput {
  std::vector<Key> keys;
  std::vector<std::pair<std::size_t, std::size_t>> infeasible;  // key ranges
};

std::vector<int> rollingCoordinates(const RobotModel& robot, const RunResult& r,
                                    std::vector<std::string>& names) {
  std::set<int> seen;
  std::vector<int> out;
  for (const auto& p : r.postures) {
    if (!p.result.success) continue;
    for (const auto& w : findWheels(robot, p.stance, p.result.q))
      if (seen.insert(w.rolling_q).second) {
        out.push_back(w.rolling_q);
        names.push_back(w.rolling_joint);
      }
    break;
  }
  return out;
}

}  // namespace

RunTrajectory runTrajectory(const Robot& robot, const RunResult& r, int repetition,
                            const TrajectoryOptions& options, const CancellationToken* cancel) {
  if (repetition < 0 || repetition >= r.repetitions)
    throw Error("trajectory: repetition " + std::to_string(repetition) + " is not in the run (" +
                std::to_string(r.repetitions) + " repetition(s))");
  if (repetition >= r.transition_repetitions)
    throw Error("trajectory: repetition " + std::to_string(repetition) +
                " has no transitions checked (the run checked the first " +
                std::to_string(r.transition_repetitions) + ")");
  RunTrajectory out;
  out.repetition = repetition;
  out.options = options;
  TransitionCheckOptions check;
  if (r.transition_resolution > 0) check.resolution = r.transition_resolution;
  if (r.transition_max_drift > 0) check.max_contact_drift = r.transition_max_drift;
  check.clearance_range = 0;
  out.resolution = check.resolution;
  const std::vector<int> rolling = rollingCoordinates(robot, r, out.rolling_joints);

  // The rolling joints turn only along the rolls: a waypoint turns them by its change from the
  // posture before it (as the repair made it), a posture not at all (unbounded joints the NSPG
  // leaves anywhere).
  std::vector<PieceInput> inputs;
  auto push = [&](PieceInput& piece, const Eigen::VectorXd& q, const Stance& stance, long posture,
                  int waypoint) {
    validateConfiguration(robot, q,
                          "trajectory: posture " + std::to_string(posture) +
                              (waypoint >= 0 ? ", waypoint " + std::to_string(waypoint) : ""));
    Key key{q, q, &stance, {0.0, posture, waypoint}};
    if (!piece.keys.empty()) {
      const Key& before = piece.keys.back();
      for (int k : rolling) key.q[k] = before.q[k] + (waypoint >= 0 ? q[k] - before.raw[k] : 0.0);
    }
    piece.keys.push_back(std::move(key));
  };
  bool open = false;
  for (const auto& t : r.transitions) {
    if (t.repetition != repetition) continue;
    if (!t.interpolated) {
      open = false;
      continue;
    }
    const PostureRecord& to = r.postures.at(static_cast<std::size_t>(t.to));
    if (!open) {
      // q_start is taken on the first stance (run_transitions.hpp)
      const bool start = t.from < 0;
      const PostureRecord* from =
          start ? nullptr : &r.postures.at(static_cast<std::size_t>(t.from));
      inputs.emplace_back();
      push(inputs.back(), start ? r.startPosture() : from->result.q,
           start ? to.stance : from->stance, t.from, -1);
      open = true;
    }
    PieceInput& piece = inputs.back();
    const std::size_t k0 = piece.keys.size() - 1;
    for (std::size_t w = 0; w < t.waypoints.size(); ++w)
      push(piece, t.waypoints[w].q, t.waypoints[w].stance, t.to, static_cast<int>(w));
    push(piece, to.result.q, to.stance, t.to, -1);
    if (!t.feasible) piece.infeasible.emplace_back(k0, piece.keys.size() - 1);
  }

  // Each segment written at the samples its check took (TransitionChecker::samples: the held
  // contacts projected), timed by its cubic and stretched where a projected sample would
  // exceed a velocity limit.
  TransitionChecker checker(robot, nullptr, check);
  double clock = 0;
  for (auto& in : inputs) {
    TrajectoryPiece piece;
    Trajectory& tr = piece.trajectory;
    tr.times.push_back(clock);
    tr.q.push_back(in.keys[0].q);
    tr.posture_times.push_back(clock);
    Eigen::VectorXd x;
    for (std::size_t k = 1; k < in.keys.size(); ++k) {
      if (cancel && cancel->cancelled()) throw Cancelled(cancel->signal());
      const Key &a = in.keys[k - 1], &b = in.keys[k];
      const CubicSegment raw(robot, a.raw, b.raw, segmentDuration(robot, a.raw, b.raw, options));
      const TransitionSamples s = checker.samples(raw, *a.stance, *b.stance);
      const double T = segmentDuration(robot, a.q, b.q, options);
      for (std::size_t i = 1; i < s.times.size(); ++i) {
        const double sigma = raw.progress(s.times[i]);
        x = i + 1 == s.times.size() ? b.q : s.q[i];
        for (int c : rolling) x[c] = a.q[c] + sigma * (b.q[c] - a.q[c]);
        const double dtau = raw.duration() > 0 ? (s.times[i] - s.times[i - 1]) / raw.duration() : 0;
        tr.times.push_back(tr.times.back() +
                           std::max(T * dtau, sampleInterval(robot, tr.q.back(), x, options)));
        tr.q.push_back(x);
      }
      tr.posture_times.push_back(tr.times.back());
    }
    for (std::size_t k = 0; k < in.keys.size(); ++k) {
      in.keys[k].frame.time = tr.posture_times[k];
      piece.keyframes.push_back(in.keys[k].frame);
    }
    for (const auto& [a, b] : in.infeasible)
      piece.infeasible.emplace_back(piece.keyframes[a].time, piece.keyframes[b].time);
    clock = tr.times.back();
    out.pieces.push_back(std::move(piece));
  }
  return out;
}

}  // namespace nspg
