#include "nspg/io/trajectory_file.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/result_json.hpp"
#include "nspg/core/error.hpp"
#include "nspg/io/atomic_file.hpp"

namespace nspg {

std::string trajectoryCsv(const RobotModel& robot, const Trajectory& trajectory) {
  std::string out = "t";
  for (const auto& n : configurationNames(robot)) out += "," + n;
  out += "\n";
  appendTrajectoryCsvRows(out, trajectory);
  return out;
}

void appendTrajectoryCsvRows(std::string& out, const Trajectory& trajectory,
                             const std::string& column) {
  char buffer[32];
  auto put = [&](double v) {
    const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
    out.append(buffer, r.ptr);
  };
  for (std::size_t i = 0; i < trajectory.times.size(); ++i) {
    put(trajectory.times[i]);
    if (!column.empty()) out += ',' + column;
    for (int k = 0; k < trajectory.q[i].size(); ++k) {
      out += ',';
      put(trajectory.q[i][k]);
    }
    out += '\n';
  }
}

std::string trajectoryJson(const RobotModel& robot, const RunTrajectory& t) {
  using result_json::Json;
  Json pieces = Json::array();
  for (const auto& p : t.pieces) {
    Json q = Json::array(), keys = Json::array(), bad = Json::array();
    for (const auto& x : p.trajectory.q) q.push_back(result_json::vector(x));
    for (const auto& k : p.keyframes) {
      Json key = {{"t", k.time}, {"posture", k.posture}};
      if (k.waypoint >= 0) key["waypoint"] = k.waypoint;
      keys.push_back(std::move(key));
    }
    for (const auto& [a, b] : p.infeasible) bad.push_back(Json::array({a, b}));
    pieces.push_back({{"times", p.trajectory.times},
                      {"q", std::move(q)},
                      {"keyframes", std::move(keys)},
                      {"infeasible", std::move(bad)}});
  }
  Json j = {{"format_version", 2},
            {"robot", robot.name()},
            {"repetition", t.repetition},
            {"resolution", t.resolution},
            {"duration_factor", t.options.duration_factor},
            {"base_linear_velocity", t.options.base_linear_velocity},
            {"base_angular_velocity", t.options.base_angular_velocity},
            {"duration", t.duration()},
            {"names", configurationNames(robot)},
            {"rolling_joints", t.rolling_joints},
            {"pieces", std::move(pieces)}};
  return j.dump() + "\n";
}

std::string trajectoryCsvText(const RobotModel& robot, const RunTrajectory& t) {
  std::string out = "t,piece";
  for (const auto& n : configurationNames(robot)) out += "," + n;
  out += "\n";
  for (std::size_t p = 0; p < t.pieces.size(); ++p)
    appendTrajectoryCsvRows(out, t.pieces[p].trajectory, std::to_string(p));
  return out;
}

RunTrajectory readTrajectoryFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the trajectory file");
  std::ostringstream text;
  text << in.rdbuf();
  using result_json::Json;
  Json j;
  try {
    j = Json::parse(text.str());
  } catch (const std::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
  std::string key;
  try {
    auto at = [&](const Json& o, const std::string& k, const std::string& where) -> const Json& {
      key = where + k;
      if (!o.is_object() || !o.contains(k)) throw Error("missing");
      return o.at(k);
    };
    if (at(j, "format_version", "").get<int>() != 2)
      throw Error("format_version " + j.at("format_version").dump() + " is not 2");
    RunTrajectory t;
    t.repetition = at(j, "repetition", "").get<int>();
    t.resolution = at(j, "resolution", "").get<double>();
    t.options.duration_factor = at(j, "duration_factor", "").get<double>();
    t.options.base_linear_velocity = at(j, "base_linear_velocity", "").get<double>();
    t.options.base_angular_velocity = at(j, "base_angular_velocity", "").get<double>();
    t.rolling_joints = at(j, "rolling_joints", "").get<std::vector<std::string>>();
    const Json& pieces = at(j, "pieces", "");
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const std::string where = "pieces[" + std::to_string(p) + "].";
      TrajectoryPiece piece;
      piece.trajectory.times = at(pieces[p], "times", where).get<std::vector<double>>();
      for (const auto& q : at(pieces[p], "q", where)) {
        const auto v = q.get<std::vector<double>>();
        piece.trajectory.q.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), v.size()));
      }
      if (piece.trajectory.q.size() != piece.trajectory.times.size())
        throw Error("as many q as times, got " + std::to_string(piece.trajectory.q.size()) +
                    " and " + std::to_string(piece.trajectory.times.size()));
      for (const auto& k : at(pieces[p], "keyframes", where)) {
        TrajectoryKeyframe f;
        f.time = at(k, "t", where + "keyframes[].").get<double>();
        f.posture = at(k, "posture", where + "keyframes[].").get<long>();
        f.waypoint = k.contains("waypoint") ? k.at("waypoint").get<int>() : -1;
        piece.keyframes.push_back(f);
        piece.trajectory.posture_times.push_back(f.time);
      }
      for (const auto& b : at(pieces[p], "infeasible", where))
        piece.infeasible.emplace_back(b.at(0).get<double>(), b.at(1).get<double>());
      t.pieces.push_back(std::move(piece));
    }
    return t;
  } catch (const Error& e) {
    throw Error(path + ": key '" + key + "': " + e.what());
  } catch (const std::exception& e) {
    throw Error(path + ": key '" + key + "': " + e.what());
  }
}

void writeTrajectoryFiles(const RobotModel& robot, const RunTrajectory& t, const std::string& dir) {
  const std::filesystem::path d(dir);
  writeFileAtomically((d / "trajectory.json").string(), trajectoryJson(robot, t));
  writeFileAtomically((d / "trajectory.csv").string(), trajectoryCsvText(robot, t));
}

}  // namespace nspg
