#include "nspg/run/result_file.hpp"

#include <fstream>
#include <limits>
#include <sstream>

#include "nspg/error.hpp"
#include "nspg/io/atomic_file.hpp"
#include "run/result_json.hpp"
#include "util/numeric.hpp"

namespace nspg {

namespace result_json {

Json pose(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vector(T.translation())}, {"quaternion", vector(q.coeffs())}};
}

Json stance(const Stance& s) {
  auto a = Json::array();
  for (const auto& c : s.contacts) {
    a.push_back({{"frame", c.frame},
                 {"type", toString(c.type)},
                 {"position", vector(c.position)},
                 {"quaternion", vector(c.orientation.coeffs())},
                 {"friction", c.friction},
                 {"half_size", vector(c.half_size)},
                 {"min_normal_force", c.min_normal_force},
                 {"max_normal_force", number(c.max_normal_force)}});
    if (c.upright) a.back()["upright"] = true;
  }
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

Json parameters(const NSPGParameters& p) {
  return {{"dt", p.dt},
          {"reset_every", p.reset_every},
          {"timeout", p.timeout},
          {"max_iterations", p.max_iterations},
          {"base_velocity_bound", vector(p.base_velocity_bound)},
          {"ik_backend", toString(p.ik.backend)},
          {"statics_backend", toString(p.check.statics.backend)},
          {"eps_ik_position", p.check.eps_position},
          {"eps_ik_orientation", p.check.eps_orientation},
          {"eps_cs_force", p.check.statics.eps_force},
          {"eps_cs_moment", p.check.statics.eps_moment},
          {"touch_tolerance", p.check.collision.touch_tolerance},
          {"ik_max_iterations", p.ik.max_iterations},
          {"strategy", toString(p.strategy)},
          {"chains", toString(p.chains)}};
}

Json clearance(const Clearance& c) {
  return {{"environment", number(c.environment)},
          {"link", c.environment_link},
          {"obstacle", c.obstacle},
          {"self", number(c.self)},
          {"self_pair", c.self_pair}};
}

Json transition(const TransitionRecord& t) {
  auto waypoints = Json::array();
  for (const auto& w : t.waypoints)
    waypoints.push_back({{"kind", w.kind}, {"q", vector(w.q)}, {"stance", stance(w.stance)}});
  return {{"repetition", t.repetition},
          {"from", t.from},
          {"to", t.to},
          {"interpolated", t.interpolated},
          {"feasible", t.feasible},
          {"duration", t.duration},
          {"samples", t.samples},
          {"worst_drift", t.worst_drift},
          {"min_clearance", number(t.min_clearance)},
          {"repairs", t.waypoints.size()},
          {"reason", t.reason},
          {"waypoints", std::move(waypoints)}};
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
  const PostureResult& r = rec.result;
  const PostureCheck& c = r.check;
  auto wrenches = Json::array();
  if (c.statics.solved)
    for (const auto& w : c.statics.wrenches) wrenches.push_back(vector(w));
  auto collisions = Json::array();
  for (const auto& p : c.collisions.pairs)
    collisions.push_back({{"first", p.first}, {"second", p.second}, {"self", p.self}});
  return {{"index", rec.index},
          {"repetition", rec.repetition},
          {"seed", rec.seed},
          {"stance", stance(rec.stance)},
          {"stability_stance", stance(rec.stability_stance)},
          {"success", r.success},
          {"message", r.success ? std::string() : r.message},
          {"q", vector(r.q)},
          {"wrenches", wrenches},
          {"com", vector(c.com)},
          {"time_s", r.time_s},
          {"iterations", r.iterations},
          {"ik_residual",
           {{"position", number(c.worst_position)}, {"orientation", number(c.worst_orientation)}}},
          {"statics_residual",
           {{"force", number(c.statics.force_residual)},
            {"moment", number(c.statics.moment_residual)}}},
          {"displacement", number(rec.displacement)},
          {"clearance", rec.clearance ? clearance(*rec.clearance) : Json(nullptr)},
          {"collisions", collisions},
          {"failures",
           {{"collision", r.failures.collision},
            {"stability", r.failures.stability},
            {"ik", r.failures.ik},
            {"failed_candidates", r.failures.failed_candidates}}},
          {"timing",
           {{"ik_calls", r.ik_calls},
            {"cs_calls", r.cs_calls},
            {"cc_calls", r.cc_calls},
            {"ik_time_s", r.ik_time_s},
            {"cs_time_s", r.cs_time_s},
            {"cc_time_s", r.cc_time_s}}}};
}

Json stats(const SequenceStats& s) {
  return {{"calls", s.calls},
          {"t_mean_s", s.t_mean_s},
          {"t_success_mean_s", s.t_success_mean_s},
          {"t_hik_ms", s.t_hik_ms},
          {"t_cs_ms", s.t_cs_ms},
          {"t_cc_ms", s.t_cc_ms},
          {"iterations_mean", s.iterations_mean},
          {"iterations_eq23", s.iterations_eq23},
          {"iterations_per_s", s.iterations_per_s},
          {"success_rate", s.success_rate},
          {"fail_cc_pct", s.fail_cc_pct},
          {"fail_cs_pct", s.fail_cs_pct}};
}

/// `nspg plan`'s section: the planner, its goal and budgets, one record per plan, and the
/// statistics over every NSPG call.
Json planner(const PlannerSummary& p) {
  auto runs = Json::array();
  for (const auto& r : p.runs) {
    const PlannerStats& s = r.stats;
    runs.push_back(
        {{"repetition", r.repetition},
         {"seed", r.seed},
         {"goal_reached", s.goal_reached},
         {"message", s.message},
         {"states_sampled", s.states_sampled},
         {"motions_checked", s.motions_checked},
         {"nspg_calls", s.nspg_calls},
         {"nspg_successes", s.nspg_successes},
         {"nspg_success_rate", s.nspg_calls ? 100.0 * static_cast<double>(s.nspg_successes) /
                                                  static_cast<double>(s.nspg_calls)
                                            : 0.0},
         {"tree_size", s.tree_size},
         {"planning_time_s", s.planning_time_s},
         {"goal_distance", number(s.goal_distance)},
         {"path_postures", r.path_postures}});
  }
  return {{"name", p.planner},
          {"motion", p.motion},
          {"goal",
           {{"of", toString(p.goal.of)}, {"min", vector(p.goal.min)}, {"max", vector(p.goal.max)}}},
          {"max_calls", p.max_calls},
          {"time_limit", p.time_limit},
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

namespace {

using result_json::Json;

/// Reads a result.json value, naming the key at fault: "FILE: key 'postures[3].q': ...".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": key '" + key + "': " + what);
  }

  const Json& at(const Json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(path, key), "missing");
    return *it;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  std::string str(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_string()) fail(join(path, key), "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false");
    return v.get<bool>();
  }
  /// A finite number; null reads as `null_value` when it is given (±∞, "not solved").
  double num(const Json& v, const std::string& key,
             double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    if (v.is_null() && !std::isnan(null_value)) return null_value;
    if (!v.is_number()) fail(key, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "not a finite number");
    return x;
  }
  double num(const Json& j, const std::string& key, const std::string& path,
             double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    return num(at(j, key, path), join(path, key), null_value);
  }
  template <class Int>
  Int integer(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    const std::string k = join(path, key);
    if (!v.is_number_integer()) fail(k, "expected an integer");
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) fail(k, "out of range");
      return static_cast<Int>(u);
    }
    const auto s = v.get<std::int64_t>();
    if (s < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        (s > 0 && static_cast<std::uint64_t>(s) >
                      static_cast<std::uint64_t>(std::numeric_limits<Int>::max())))
      fail(k, "out of range");
    return static_cast<Int>(s);
  }
  Eigen::VectorXd vec(const Json& j, const std::string& key, const std::string& path,
                      long size = -1,
                      double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    const Json& v = at(j, key, path);
    const std::string k = join(path, key);
    if (!v.is_array()) fail(k, "expected an array of numbers");
    if (size >= 0 && static_cast<long>(v.size()) != size)
      fail(k, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      out[static_cast<Eigen::Index>(i)] = num(v[i], index(k, i), null_value);
    return out;
  }
  const Json& array(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_array()) fail(join(path, key), "expected an array");
    return v;
  }

  Eigen::Isometry3d pose(const Json& j, const std::string& key, const std::string& path) const {
    const Json& p = at(j, key, path);
    const std::string k = join(path, key);
    const Eigen::VectorXd x = vec(p, "position", k, 3), q = vec(p, "quaternion", k, 4);
    if (std::abs(q.norm() - 1) > 1e-6) fail(join(k, "quaternion"), "not of unit norm");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    T.translation() = x;
    return T;
  }

  Stance stance(const Json& j, const std::string& key, const std::string& path) const {
    Stance s;
    const Json& a = array(j, key, path);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string k = index(join(path, key), i);
      const Json& c = a[i];
      Contact ct;
      ct.frame = str(c, "frame", k);
      const std::string type = str(c, "type", k);
      if (type == "point")
        ct.type = ContactType::Point;
      else if (type == "surface")
        ct.type = ContactType::Surface;
      else
        fail(join(k, "type"), "'" + type + "' is not a contact type (point, surface)");
      ct.position = vec(c, "position", k, 3);
      const Eigen::VectorXd q = vec(c, "quaternion", k, 4);
      ct.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
      ct.friction = num(c, "friction", k);
      ct.half_size = vec(c, "half_size", k, 2);
      ct.min_normal_force = num(c, "min_normal_force", k);
      ct.max_normal_force = num(c, "max_normal_force", k, std::numeric_limits<double>::infinity());
      if (c.contains("upright")) ct.upright = boolean(c, "upright", k);
      s.contacts.push_back(std::move(ct));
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
    rec.index = integer<std::size_t>(p, "index", k);
    rec.repetition = integer<int>(p, "repetition", k);
    rec.seed = integer<std::uint64_t>(p, "seed", k);
    rec.stance = stance(p, "stance", k);
    rec.stability_stance = stance(p, "stability_stance", k);
    PostureResult& r = rec.result;
    r.success = boolean(p, "success", k);
    r.message = str(p, "message", k);
    r.q = vec(p, "q", k, nq);
    PostureCheck& c = r.check;
    const Json& wrenches = array(p, "wrenches", k);
    for (std::size_t i = 0; i < wrenches.size(); ++i) {
      const std::string wk = index(join(k, "wrenches"), i);
      if (!wrenches[i].is_array()) fail(wk, "expected an array of numbers");
      Eigen::VectorXd w(static_cast<Eigen::Index>(wrenches[i].size()));
      for (std::size_t a = 0; a < wrenches[i].size(); ++a)
        w[static_cast<Eigen::Index>(a)] = num(wrenches[i][a], index(wk, a));
      c.statics.wrenches.push_back(std::move(w));
    }
    c.statics.solved = !c.statics.wrenches.empty();
    c.com = vec(p, "com", k, 3);
    r.time_s = num(p, "time_s", k);
    r.iterations = integer<long>(p, "iterations", k);
    const Json& ik = at(p, "ik_residual", k);
    c.worst_position = num(ik, "position", join(k, "ik_residual"), kInf);
    c.worst_orientation = num(ik, "orientation", join(k, "ik_residual"), kInf);
    const Json& cs = at(p, "statics_residual", k);
    c.statics.force_residual = num(cs, "force", join(k, "statics_residual"), kInf);
    c.statics.moment_residual = num(cs, "moment", join(k, "statics_residual"), kInf);
    rec.displacement = num(p, "displacement", k, kInf);
    if (p.contains("clearance") && !p["clearance"].is_null()) {
      const Json& c = p["clearance"];
      const std::string ck = join(k, "clearance");
      Clearance cl;
      cl.environment = num(c, "environment", ck, kInf);
      cl.environment_link = str(c, "link", ck);
      cl.obstacle = str(c, "obstacle", ck);
      cl.self = num(c, "self", ck, kInf);
      cl.self_pair = str(c, "self_pair", ck);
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
    const Json& f = at(p, "failures", k);
    const std::string fk = join(k, "failures");
    r.failures.collision = integer<long>(f, "collision", fk);
    r.failures.stability = integer<long>(f, "stability", fk);
    r.failures.ik = integer<long>(f, "ik", fk);
    r.failures.failed_candidates = integer<long>(f, "failed_candidates", fk);
    const Json& t = at(p, "timing", k);
    const std::string tk = join(k, "timing");
    r.ik_calls = integer<long>(t, "ik_calls", tk);
    r.cs_calls = integer<long>(t, "cs_calls", tk);
    r.cc_calls = integer<long>(t, "cc_calls", tk);
    r.ik_time_s = num(t, "ik_time_s", tk);
    r.cs_time_s = num(t, "cs_time_s", tk);
    r.cc_time_s = num(t, "cc_time_s", tk);
    c.feasible = r.success;
    return rec;
  }

 private:
  std::string source_;
};

}  // namespace

std::string resultToJson(const RunResult& result) {
  return result_json::result(result).dump(1) + "\n";
}

namespace {

SequenceStats readStats(const Reader& in, const Json& s, const std::string& k) {
  SequenceStats st;
  st.calls = in.integer<int>(s, "calls", k);
  st.t_mean_s = in.num(s, "t_mean_s", k);
  st.t_success_mean_s = in.num(s, "t_success_mean_s", k);
  st.t_hik_ms = in.num(s, "t_hik_ms", k);
  st.t_cs_ms = in.num(s, "t_cs_ms", k);
  st.t_cc_ms = in.num(s, "t_cc_ms", k);
  st.iterations_mean = in.num(s, "iterations_mean", k);
  st.iterations_eq23 = in.num(s, "iterations_eq23", k);
  st.iterations_per_s = in.num(s, "iterations_per_s", k);
  st.success_rate = in.num(s, "success_rate", k);
  st.fail_cc_pct = in.num(s, "fail_cc_pct", k);
  st.fail_cs_pct = in.num(s, "fail_cs_pct", k);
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
    rec.repetition = in.integer<int>(s, "repetition", sk);
    rec.from = in.integer<long>(s, "from", sk);
    rec.to = in.integer<long>(s, "to", sk);
    if (rec.from < -1 || rec.from >= n || rec.to < 0 || rec.to >= n)
      in.fail(sk, "'from' or 'to' is not a posture of the result");
    rec.interpolated = in.boolean(s, "interpolated", sk);
    rec.feasible = in.boolean(s, "feasible", sk);
    rec.duration = in.num(s, "duration", sk);
    rec.samples = in.integer<int>(s, "samples", sk);
    rec.worst_drift = in.num(s, "worst_drift", sk);
    rec.min_clearance = in.num(s, "min_clearance", sk, kInf);
    rec.reason = in.str(s, "reason", sk);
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
  const Json& runs = in.array(p, "runs", k);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string rk = Reader::index(k + ".runs", i);
    PlannerRun r;
    r.repetition = in.integer<int>(runs[i], "repetition", rk);
    r.seed = in.integer<std::uint64_t>(runs[i], "seed", rk);
    PlannerStats& s = r.stats;
    s.goal_reached = in.boolean(runs[i], "goal_reached", rk);
    s.message = in.str(runs[i], "message", rk);
    s.states_sampled = in.integer<long>(runs[i], "states_sampled", rk);
    s.motions_checked = in.integer<long>(runs[i], "motions_checked", rk);
    s.nspg_calls = in.integer<long>(runs[i], "nspg_calls", rk);
    s.nspg_successes = in.integer<long>(runs[i], "nspg_successes", rk);
    s.tree_size = in.integer<long>(runs[i], "tree_size", rk);
    s.planning_time_s = in.num(runs[i], "planning_time_s", rk);
    s.goal_distance = in.num(runs[i], "goal_distance", rk, std::numeric_limits<double>::infinity());
    r.path_postures = in.integer<std::size_t>(runs[i], "path_postures", rk);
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

  const Json& p = in.at(j, "parameters", "");
  NSPGParameters& np = r.parameters;
  np.dt = in.num(p, "dt", "parameters");
  np.reset_every = in.integer<int>(p, "reset_every", "parameters");
  np.timeout = in.num(p, "timeout", "parameters");
  np.max_iterations = in.integer<long>(p, "max_iterations", "parameters");
  np.base_velocity_bound = in.vec(p, "base_velocity_bound", "parameters", 3);
  try {
    np.ik.backend = qpBackendFromString(in.str(p, "ik_backend", "parameters"));
    np.check.statics.backend = qpBackendFromString(in.str(p, "statics_backend", "parameters"));
  } catch (const Error& e) {
    in.fail("parameters", e.what());
  }
  np.check.eps_position = in.num(p, "eps_ik_position", "parameters");
  np.check.eps_orientation = in.num(p, "eps_ik_orientation", "parameters");
  np.check.statics.eps_force = in.num(p, "eps_cs_force", "parameters");
  np.check.statics.eps_moment = in.num(p, "eps_cs_moment", "parameters");
  np.check.collision.touch_tolerance = in.num(p, "touch_tolerance", "parameters");
  np.ik.max_iterations = in.integer<int>(p, "ik_max_iterations", "parameters");
  if (p.contains("strategy")) {  // absent from results written before it existed
    try {
      np.strategy = searchStrategyFromString(in.str(p, "strategy", "parameters"));
    } catch (const Error& e) {
      in.fail("parameters", e.what());
    }
  }
  // Absent from results written before it existed: those ran the SRDF's chains.
  np.chains = ChainReading::Srdf;
  if (p.contains("chains")) {
    try {
      np.chains = chainReadingFromString(in.str(p, "chains", "parameters"));
    } catch (const Error& e) {
      in.fail("parameters", e.what());
    }
  }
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

void writeResultFile(const RunResult& result, const std::string& path) {
  writeFileAtomically(path, resultToJson(result));
}

RunResult readResultFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the result file");
  std::ostringstream text;
  text << in.rdbuf();
  return resultFromJson(text.str(), path);
}

}  // namespace nspg
