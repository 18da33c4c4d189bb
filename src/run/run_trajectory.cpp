#include "nspg/run/run_trajectory.hpp"

#include <filesystem>
#include <set>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/wheel.hpp"

namespace nspg {
namespace {

struct PieceInput {
  std::vector<Eigen::VectorXd> q;
  std::vector<TrajectoryKeyframe> keyframes;  // times filled in after interpolation
  std::vector<std::pair<std::size_t, std::size_t>> infeasible;  // keyframe ranges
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

RunTrajectory runTrajectory(const RobotModel& robot, const RunResult& r, int repetition,
                            const TrajectoryOptions& options) {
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
  const std::vector<int> rolling = rollingCoordinates(robot, r, out.rolling_joints);

  // The rolling joints turn only along the rolls: a waypoint turns them by its change from the
  // posture before it (as the repair made it), a posture not at all (unbounded joints the NSPG
  // leaves anywhere).
  std::vector<PieceInput> inputs;
  Eigen::VectorXd raw;  // the previous keyframe's q as stored in the result
  auto push = [&](PieceInput& piece, const Eigen::VectorXd& q, long posture, int waypoint) {
    validateConfiguration(robot, q,
                          "trajectory: posture " + std::to_string(posture) +
                              (waypoint >= 0 ? ", waypoint " + std::to_string(waypoint) : ""));
    Eigen::VectorXd x = q;
    if (!piece.q.empty())
      for (int k : rolling) x[k] = piece.q.back()[k] + (waypoint >= 0 ? q[k] - raw[k] : 0.0);
    raw = q;
    piece.q.push_back(std::move(x));
    piece.keyframes.push_back({0.0, posture, waypoint});
  };
  bool open = false;
  for (const auto& t : r.transitions) {
    if (t.repetition != repetition) continue;
    if (!t.interpolated) {
      open = false;
      continue;
    }
    const Eigen::VectorXd& q_from = t.from < 0 ? r.start : r.postures.at(t.from).result.q;
    if (!open) {
      inputs.emplace_back();
      push(inputs.back(), q_from, t.from, -1);
      open = true;
    }
    PieceInput& piece = inputs.back();
    const std::size_t k0 = piece.keyframes.size() - 1;
    for (std::size_t w = 0; w < t.waypoints.size(); ++w)
      push(piece, t.waypoints[w].q, t.to, static_cast<int>(w));
    push(piece, r.postures.at(t.to).result.q, t.to, -1);
    if (!t.feasible) piece.infeasible.emplace_back(k0, piece.keyframes.size() - 1);
  }

  double clock = 0;
  for (auto& in : inputs) {
    TrajectoryPiece piece;
    piece.trajectory = interpolatePostures(robot, in.q, options);
    for (auto& t : piece.trajectory.times) t += clock;
    for (auto& t : piece.trajectory.posture_times) t += clock;
    for (std::size_t k = 0; k < in.keyframes.size(); ++k) {
      in.keyframes[k].time = piece.trajectory.posture_times[k];
      piece.keyframes.push_back(in.keyframes[k]);
    }
    for (const auto& [a, b] : in.infeasible)
      piece.infeasible.emplace_back(piece.keyframes[a].time, piece.keyframes[b].time);
    clock = piece.trajectory.times.back();
    out.pieces.push_back(std::move(piece));
  }
  return out;
}

}  // namespace nspg
