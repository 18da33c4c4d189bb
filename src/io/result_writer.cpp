#include "nspg/io/result_file.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include "io/record_io.hpp"
#include "io/result_json.hpp"
#include "nspg/core/error.hpp"
#include "nspg/io/atomic_file.hpp"
#include "util/numeric.hpp"

namespace nspg {

namespace result_json {

Json pose(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vector(T.translation())}, {"quaternion", vector(q.coeffs())}};
}

Json stance(const Stance& s) {
  auto a = Json::array();
  for (const auto& c : s.contacts) a.push_back(schema::writeJson(schema::contact(), c));
  return a;
}

Json robot(const RobotDescription& r) {
  return {{"name", r.name},
          {"urdf", r.urdf},
          {"srdf", r.srdf},
          {"package_dirs", r.package_dirs},
          {"root_joint", r.root_joint},
          {"joint_names", r.joint_names},
          {"nq", r.nq},
          {"nv", r.nv},
          {"mass", r.mass}};
}

Json environment(const std::vector<Obstacle>& obstacles) {
  auto list = Json::array(), clouds = Json::array();
  for (const auto& o : obstacles) {
    Json j = {{"name", o.name}};
    if (o.type == ObstacleType::PointCloud) {
      j["file"] = o.file;
      j["resolution"] = o.resolution;
      j["pose"] = pose(o.pose);
      clouds.push_back(j);
      continue;
    }
    j["type"] = toString(o.type);
    j["pose"] = pose(o.pose);
    if (o.type == ObstacleType::Box) j["size"] = vector(o.size);
    if (o.type == ObstacleType::Mesh) {
      j["file"] = o.file;
      j["scale"] = vector(o.scale);
    }
    list.push_back(j);
  }
  return {{"obstacles", list}, {"point_clouds", clouds}};
}

Json parameters(const NSPGParameters& p) { return schema::writeJson(schema::parameters(), p); }

Json clearance(const Clearance& c) { return schema::writeJson(schema::clearance(), c); }

Json transition(const TransitionRecord& t) {
  Json j = schema::writeJson(schema::transition(), t);
  auto waypoints = Json::array();
  for (const auto& w : t.waypoints)
    waypoints.push_back({{"kind", w.kind}, {"q", vector(w.q)}, {"stance", stance(w.stance)}});
  j["waypoints"] = std::move(waypoints);
  return j;
}

Json transitions(const RunResult& r) {
  auto segments = Json::array();
  for (const auto& t : r.transitions) segments.push_back(transition(t));
  return {{"repetitions", r.transition_repetitions},
          {"resolution", r.transition_resolution},
          {"max_contact_drift", r.transition_max_drift},
          {"segments", std::move(segments)}};
}

Json posture(const PostureRecord& rec) {
  const PostureCheck& c = rec.result.check;
  Json j = schema::writeJson(schema::posture(), rec);
  j["stance"] = stance(rec.stance);
  j["stability_stance"] = stance(rec.stability_stance);
  auto wrenches = Json::array();
  if (c.statics.solved)
    for (const auto& w : c.statics.wrenches) wrenches.push_back(vector(w));
  j["wrenches"] = std::move(wrenches);
  j["clearance"] = rec.clearance ? clearance(*rec.clearance) : Json(nullptr);
  auto collisions = Json::array();
  for (const auto& p : c.collisions.pairs)
    collisions.push_back({{"first", p.first}, {"second", p.second}, {"self", p.self}});
  j["collisions"] = std::move(collisions);
  return j;
}

Json stats(const SequenceStats& s) { return schema::writeJson(schema::stats(), s); }

/// `nspg plan`'s section: the planner, its goal and budgets, one record per plan, and the
/// statistics over every NSPG call.
Json planner(const PlannerSummary& p) {
  auto runs = Json::array();
  for (const auto& r : p.runs) {
    Json run = schema::writeJson(schema::plannerRun(), r);
    auto tree = Json::array();
    for (const auto& t : r.tree) tree.push_back(schema::writeJson(schema::planTreeState(), t));
    run["tree"] = std::move(tree);
    runs.push_back(std::move(run));
  }
  return {{"name", p.planner},
          {"motion", p.motion},
          {"goal",
           {{"of", toString(p.goal.of)}, {"min", vector(p.goal.min)}, {"max", vector(p.goal.max)}}},
          {"max_calls", p.max_calls},
          {"time_limit", p.time_limit},
          {"call_iterations", p.call_iterations},
          {"goal_reached", p.goalReached()},
          {"runs", std::move(runs)},
          {"calls", stats(p.calls)}};
}

Json result(const RunResult& r) {
  Json j;
  j["format_version"] = kResultFormatVersion;
  j["nspg_version"] = r.nspg_version;
  j["scenario"] = {{"name", r.scenario_name},
                   {"file", r.scenario_file},
                   {"description", r.scenario_description}};
  j["method"] = r.method;
  j["robot"] = robot(r.robot);
  j["environment"] = environment(r.obstacles);
  j["start"] = vector(r.start);
  if (r.start_placed)
    j["start_placed"] = {{"q", vector(r.start_placed->q)},
                         {"feasible", r.start_placed->feasible},
                         {"reasons", r.start_placed->reasons},
                         {"worst_position", r.start_placed->worst_position},
                         {"moved", r.start_placed->moved}};
  j["parameters"] = parameters(r.parameters);
  j["seed"] = r.seed;
  j["repetitions"] = r.repetitions;
  auto postures = Json::array();
  for (const auto& p : r.postures) postures.push_back(posture(p));
  j["postures"] = std::move(postures);
  j["stats"] = stats(r.stats);
  if (r.planner) j["planner"] = planner(*r.planner);
  if (r.transition_repetitions > 0) j["transitions"] = transitions(r);
  j["success"] = r.success;
  j["created"] = r.created;
  return j;
}

}  // namespace result_json

std::string resultToJson(const RunResult& result) {
  return result_json::result(result).dump(1) + "\n";
}

std::string robotJson(const RobotDescription& r) { return result_json::robot(r).dump(); }
std::string environmentJson(const std::vector<Obstacle>& o) {
  return result_json::environment(o).dump();
}
std::string parametersJson(const NSPGParameters& p) { return result_json::parameters(p).dump(); }
std::string postureJson(const PostureRecord& r) { return result_json::posture(r).dump(); }
std::string transitionJson(const TransitionRecord& t) { return result_json::transition(t).dump(); }
std::string statsJson(const SequenceStats& s) { return result_json::stats(s).dump(); }

void writeResultFile(const RunResult& result, const std::string& path) {
  writeFileAtomically(path, resultToJson(result));
}

}  // namespace nspg
