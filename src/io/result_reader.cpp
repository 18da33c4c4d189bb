#include <fstream>
#include <limits>
#include <sstream>

#include "io/json_reader.hpp"
#include "io/record_io.hpp"
#include "io/result_json.hpp"
#include "nspg/core/error.hpp"
#include "nspg/io/result_file.hpp"
#include "util/numeric.hpp"

namespace nspg {
namespace {

using result_json::Json;

/// The result's records read from their JSON (result_writer.cpp writes them).
class Reader : public io::JsonReader {
 public:
  using JsonReader::JsonReader;

  Stance stance(const Json& j, const std::string& key, const std::string& path) const {
    Stance s;
    const Json& a = array(j, key, path);
    for (std::size_t i = 0; i < a.size(); ++i) {
      Contact c;
      schema::readJson(*this, a[i], index(join(path, key), i), schema::contact(), c);
      s.contacts.push_back(std::move(c));
    }
    try {
      validateStance(s);
    } catch (const Error& e) {
      fail(join(path, key), e.what());
    }
    return s;
  }

  PostureRecord posture(const Json& p, const std::string& k, int nq) const {
    PostureRecord rec;
    schema::readJson(*this, p, k, schema::posture(), rec);
    if (rec.result.q.size() != nq)
      fail(join(k, "q"), "expected " + std::to_string(nq) + " numbers, got " +
                             std::to_string(rec.result.q.size()));
    rec.stance = stance(p, "stance", k);
    rec.stability_stance = stance(p, "stability_stance", k);
    PostureCheck& c = rec.result.check;
    const Json& wrenches = array(p, "wrenches", k);
    for (std::size_t i = 0; i < wrenches.size(); ++i) {
      c.statics.wrenches.push_back(numbers(wrenches[i], index(join(k, "wrenches"), i)));
    }
    c.statics.solved = !c.statics.wrenches.empty();
    if (p.contains("clearance") && !p["clearance"].is_null()) {
      Clearance cl;
      schema::readJson(*this, p["clearance"], join(k, "clearance"), schema::clearance(), cl);
      rec.clearance = cl;
    }
    const Json& collisions = array(p, "collisions", k);
    for (std::size_t i = 0; i < collisions.size(); ++i) {
      const std::string ck = index(join(k, "collisions"), i);
      c.collisions.pairs.push_back({str(collisions[i], "first", ck),
                                    str(collisions[i], "second", ck),
                                    boolean(collisions[i], "self", ck)});
    }
    c.collisions.free = c.collisions.pairs.empty();
    c.collision_free = c.collisions.free;
    c.feasible = rec.result.success;
    return rec;
  }
};

SequenceStats readStats(const Reader& in, const Json& s, const std::string& k) {
  SequenceStats st;
  schema::readJson(in, s, k, schema::stats(), st);
  return st;
}

void readTransitions(const Reader& in, const Json& t, RunResult& r) {
  const std::string k = "transitions";
  r.transition_repetitions = in.integer<int>(t, "repetitions", k);
  r.transition_resolution = in.num(t, "resolution", k);
  r.transition_max_drift = in.num(t, "max_contact_drift", k);
  const Json& segments = in.array(t, "segments", k);
  const long n = static_cast<long>(r.postures.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string sk = Reader::index(Reader::join(k, "segments"), i);
    const Json& s = segments[i];
    TransitionRecord rec;
    schema::readJson(in, s, sk, schema::transition(), rec);
    if (rec.from < -1 || rec.from >= n || rec.to < 0 || rec.to >= n)
      in.fail(sk, "'from' or 'to' is not a posture of the result");
    const Json& w = in.array(s, "waypoints", sk);
    for (std::size_t a = 0; a < w.size(); ++a) {
      const std::string wk = Reader::index(Reader::join(sk, "waypoints"), a);
      rec.waypoints.push_back({in.vec(w[a], "q", wk, r.robot.nq), in.str(w[a], "kind", wk),
                               in.stance(w[a], "stance", wk)});
    }
    r.transitions.push_back(std::move(rec));
  }
}

PlannerSummary readPlanner(const Reader& in, const Json& p) {
  PlannerSummary out;
  const std::string k = "planner";
  out.planner = in.str(p, "name", k);
  out.motion = in.str(p, "motion", k);
  try {
    contactMotionFromString(out.motion);
  } catch (const Error& e) {
    in.fail(k + ".motion", e.what());
  }
  const Json& g = in.at(p, "goal", k);
  const std::string of = in.str(g, "of", k + ".goal");
  if (of != "contacts" && of != "base") in.fail(k + ".goal.of", "expected contacts or base");
  out.goal.of = of == "base" ? PlanGoal::Of::Base : PlanGoal::Of::Contacts;
  out.goal.min = in.vec(g, "min", k + ".goal", 2);
  out.goal.max = in.vec(g, "max", k + ".goal", 2);
  out.max_calls = in.integer<long>(p, "max_calls", k);
  out.time_limit = in.num(p, "time_limit", k);
  // Absent from results written before it existed: those had no budget of their own.
  if (p.contains("call_iterations"))
    out.call_iterations = in.integer<long>(p, "call_iterations", k);
  const Json& runs = in.array(p, "runs", k);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    PlannerRun r;
    const std::string where = Reader::index(k + ".runs", i);
    schema::readJson(in, runs[i], where, schema::plannerRun(), r);
    // Absent from results written before 2026-12-25.
    if (runs[i].contains("tree")) {
      const Json& tree = in.array(runs[i], "tree", where);
      for (std::size_t t = 0; t < tree.size(); ++t) {
        PlanTreeState state;
        schema::readJson(in, tree[t], Reader::index(where + ".tree", t), schema::planTreeState(),
                         state);
        r.tree.push_back(state);
      }
    }
    out.runs.push_back(std::move(r));
  }
  out.calls = readStats(in, in.at(p, "calls", k), k + ".calls");
  return out;
}

}  // namespace

RunResult resultFromJson(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const std::exception& e) {
    throw Error(source + ": not JSON: " + e.what());
  }
  const Reader in(source);
  if (!j.is_object()) throw Error(source + ": not an nspg result (docs/result-format.md)");
  if (!j.contains("format_version"))
    throw Error(source +
                ": no 'format_version': not an nspg result, or one written by nspg 0.1 "
                "before the format was versioned (this nspg reads version " +
                std::to_string(kResultFormatVersion) + "); run the scenario again");
  const int version = in.integer<int>(j, "format_version", "");
  if (version != kResultFormatVersion)
    throw Error(source + ": result format_version " + std::to_string(version) +
                " is not known to this nspg, which reads version " +
                std::to_string(kResultFormatVersion));
  RunResult r;
  r.nspg_version = in.str(j, "nspg_version", "");
  const Json& sc = in.at(j, "scenario", "");
  r.scenario_name = in.str(sc, "name", "scenario");
  r.scenario_file = in.str(sc, "file", "scenario");
  r.scenario_description = in.str(sc, "description", "scenario");
  r.method = in.str(j, "method", "");
  if (r.method != "nspg" && r.method != "constrained-ik")
    in.fail("method", "'" + r.method + "' is not a method (nspg, constrained-ik)");
  const Json& rb = in.at(j, "robot", "");
  r.robot.name = in.str(rb, "name", "robot");
  r.robot.urdf = in.str(rb, "urdf", "robot");
  r.robot.srdf = in.str(rb, "srdf", "robot");
  const Json& dirs = in.array(rb, "package_dirs", "robot");
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    if (!dirs[i].is_string()) in.fail(Reader::index("robot.package_dirs", i), "expected a string");
    r.robot.package_dirs.push_back(dirs[i].get<std::string>());
  }
  r.robot.root_joint = in.str(rb, "root_joint", "robot");
  const Json& names = in.array(rb, "joint_names", "robot");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!names[i].is_string()) in.fail(Reader::index("robot.joint_names", i), "expected a string");
    r.robot.joint_names.push_back(names[i].get<std::string>());
  }
  r.robot.nq = in.integer<int>(rb, "nq", "robot");
  r.robot.nv = in.integer<int>(rb, "nv", "robot");
  if (r.robot.nq < 7 || r.robot.nv < 6) in.fail("robot.nq", "too small for a floating base");
  r.robot.mass = in.num(rb, "mass", "robot");

  const Json& env = in.at(j, "environment", "");
  const Json& obstacles = in.array(env, "obstacles", "environment");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string k = Reader::index("environment.obstacles", i);
    Obstacle o;
    o.name = in.str(obstacles[i], "name", k);
    try {
      o.type = obstacleTypeFromString(in.str(obstacles[i], "type", k));
    } catch (const Error& e) {
      in.fail(k + ".type", e.what());
    }
    if (o.type == ObstacleType::PointCloud)
      in.fail(k + ".type", "point clouds are in point_clouds");
    o.pose = in.pose(obstacles[i], "pose", k);
    if (o.type == ObstacleType::Box) o.size = in.vec(obstacles[i], "size", k, 3);
    if (o.type == ObstacleType::Mesh) {
      o.file = in.str(obstacles[i], "file", k);
      o.scale = in.vec(obstacles[i], "scale", k, 3);
    }
    r.obstacles.push_back(std::move(o));
  }
  const Json& clouds = in.array(env, "point_clouds", "environment");
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    const std::string k = Reader::index("environment.point_clouds", i);
    Obstacle o;
    o.type = ObstacleType::PointCloud;
    o.name = in.str(clouds[i], "name", k);
    o.file = in.str(clouds[i], "file", k);
    o.resolution = in.num(clouds[i], "resolution", k);
    o.pose = in.pose(clouds[i], "pose", k);
    r.obstacles.push_back(std::move(o));
  }
  r.start = in.vec(j, "start", "", r.robot.nq);
  if (j.contains("start_placed")) {  // absent before 2026-12-25: those began from `start`
    const Json& s = in.at(j, "start_placed", "");
    StartPlacement placed;
    placed.q = in.vec(s, "q", "start_placed", r.robot.nq);
    placed.feasible = in.boolean(s, "feasible", "start_placed");
    placed.reasons = in.str(s, "reasons", "start_placed");
    placed.worst_position = in.num(s, "worst_position", "start_placed");
    placed.moved = in.num(s, "moved", "start_placed");
    r.start_placed = std::move(placed);
  }

  const Json& p = in.at(j, "parameters", "");
  NSPGParameters& np = r.parameters;
  // Absent from results written before it existed: those ran the SRDF's chains.
  np.chains = ChainReading::Srdf;
  // Absent from results written before it existed: those moved a constrained chain by the base.
  np.reshape_constrained = false;
  // Absent from results written before it existed: those ran the paper's search.
  np.strategy = SearchStrategy::Paper;
  schema::readJson(in, p, "parameters", schema::parameters(), np);
  r.seed = in.integer<std::uint64_t>(j, "seed", "");
  np.seed = r.seed;
  r.repetitions = in.integer<int>(j, "repetitions", "");

  const Json& postures = in.array(j, "postures", "");
  for (std::size_t i = 0; i < postures.size(); ++i)
    r.postures.push_back(in.posture(postures[i], Reader::index("postures", i), r.robot.nq));

  r.stats = readStats(in, in.at(j, "stats", ""), "stats");
  if (j.contains("planner")) r.planner = readPlanner(in, in.at(j, "planner", ""));
  if (j.contains("transitions")) readTransitions(in, in.at(j, "transitions", ""), r);
  r.success = in.boolean(j, "success", "");
  r.created = in.str(j, "created", "");
  return r;
}

RunResult readResultFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the result file");
  std::ostringstream text;
  text << in.rdbuf();
  return resultFromJson(text.str(), path);
}

}  // namespace nspg
