#include "viewer/trajectory_json.hpp"

#include <cstdint>
#include <string>

#include "nspg/io/result_file.hpp"
#include "viewer/scene_json.hpp"

namespace nspg::viewer {
namespace {

using json::Json;
using json::number;

std::string keyLabel(const RunResult& r, long posture) {
  return posture < 0 ? std::string("start")
                     : postureLabel(r, r.postures.at(static_cast<std::size_t>(posture)));
}

/// The time the trajectory reaches a posture itself (not a waypoint), or null.
Json timeOf(const RunTrajectory& trajectory, long posture) {
  for (const auto& piece : trajectory.pieces)
    for (const auto& k : piece.keyframes)
      if (k.posture == posture && k.waypoint < 0) return k.time;
  return nullptr;
}

Json transitionJson(const RunResult& r, const RunTrajectory& trajectory,
                    const TransitionRecord& t) {
  Json j = Json::parse(transitionJson(t));
  for (auto& w : j["waypoints"]) w.erase("q");  // drawn from the placements
  j["label"] = keyLabel(r, t.from) + " → " + keyLabel(r, t.to);
  j["t0"] = t.interpolated ? timeOf(trajectory, t.from) : Json(nullptr);
  j["t1"] = t.interpolated ? timeOf(trajectory, t.to) : Json(nullptr);
  return j;
}

/// The transition of a repetition into a posture, or null.
const TransitionRecord* transitionInto(const RunResult& r, int repetition, long posture) {
  for (const auto& t : r.transitions)
    if (t.repetition == repetition && t.to == posture) return &t;
  return nullptr;
}

/// Where one piece ends and the next begins: the postures between them, which the trajectory
/// does not pass through.
Json splitJson(const TrajectoryPiece& a, const TrajectoryPiece& b) {
  const long after = a.keyframes.back().posture, before = b.keyframes.front().posture;
  auto skipped = Json::array();
  for (long i = after + 1; i < before; ++i) skipped.push_back(i);
  return {{"time", a.trajectory.times.back()},
          {"after", after},
          {"before", before},
          {"skipped", std::move(skipped)}};
}

}  // namespace

std::string postureLabel(const RunResult& result, const PostureRecord& posture) {
  std::string label = "posture " + std::to_string(posture.index + 1);
  if (result.repetitions > 1)
    label += " (repetition " + std::to_string(posture.repetition + 1) + "/" +
             std::to_string(result.repetitions) + ")";
  return label;
}

TrajectorySceneJson trajectorySceneJson(const RunResult& r, const RunTrajectory& trajectory,
                                        const TrajectoryScene& scene) {
  TrajectorySceneJson out;
  out.keyframes = Json::array();
  auto infeasible = Json::array(), splits = Json::array(), pieces = Json::array();
  for (std::size_t p = 0; p < trajectory.pieces.size(); ++p) {
    const TrajectoryPiece& piece = trajectory.pieces[p];
    for (std::size_t k = 0; k < piece.keyframes.size(); ++k) {
      const TrajectoryKeyframe& key = piece.keyframes[k];
      Json j = {{"label", keyLabel(r, key.posture)},
                {"time", key.time},
                {"step", scene.keyframe_steps[p][k]},
                {"piece", p},
                {"posture", key.posture},
                {"waypoint", key.waypoint}};
      const TransitionRecord* t =
          key.waypoint >= 0 ? transitionInto(r, trajectory.repetition, key.posture) : nullptr;
      if (t && static_cast<std::size_t>(key.waypoint) < t->waypoints.size()) {
        const Waypoint& w = t->waypoints[static_cast<std::size_t>(key.waypoint)];
        j["kind"] = w.kind;
        j["label"] = "waypoint " + std::to_string(key.waypoint + 1) + "/" +
                     std::to_string(t->waypoints.size()) + " (" + w.kind + ") → " +
                     keyLabel(r, key.posture);
      }
      out.keyframes.push_back(std::move(j));
    }
    for (const auto& [t0, t1] : piece.infeasible) infeasible.push_back(Json::array({t0, t1}));
    pieces.push_back(
        {{"t0", piece.trajectory.times.front()}, {"t1", piece.trajectory.times.back()}});
    if (p > 0) splits.push_back(splitJson(trajectory.pieces[p - 1], piece));
  }
  auto transitions = Json::array();
  for (const auto& t : r.transitions)
    if (t.repetition == trajectory.repetition)
      transitions.push_back(transitionJson(r, trajectory, t));

  out.trajectory = {
      {"repetition", trajectory.repetition},
      {"repetitions", r.repetitions},
      {"duration", trajectory.duration()},
      {"resolution", trajectory.resolution},
      {"mean_step_rate", scene.steps.size() > 1 && trajectory.duration() > 0
                             ? static_cast<double>(scene.steps.size() - 1) / trajectory.duration()
                             : 0.0},
      {"rolling_joints", trajectory.rolling_joints},
      {"pieces", std::move(pieces)},
      {"transitions", std::move(transitions)},
      {"infeasible", std::move(infeasible)},
      {"splits", std::move(splits)}};

  std::vector<double> time;
  std::vector<std::int32_t> piece;
  for (const auto& s : scene.steps) {
    time.push_back(s.time);
    piece.push_back(s.piece);
  }
  out.steps = placementsJson(scene.robot);
  out.steps["time"] = base64(time);
  out.steps["piece"] = base64(piece);
  return out;
}

}  // namespace nspg::viewer
