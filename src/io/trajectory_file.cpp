#include "nspg/io/trajectory_file.hpp"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/json_reader.hpp"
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
  io::Json j;
  try {
    j = io::Json::parse(text.str());
  } catch (const std::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
  const io::JsonReader r(path);
  if (r.integer<int>(j, "format_version", "") != 2)
    r.fail("format_version", j.at("format_version").dump() + " is not 2");
  RunTrajectory t;
  t.repetition = r.integer<int>(j, "repetition", "");
  t.resolution = r.num(j, "resolution", "");
  t.options.duration_factor = r.num(j, "duration_factor", "");
  t.options.base_linear_velocity = r.num(j, "base_linear_velocity", "");
  t.options.base_angular_velocity = r.num(j, "base_angular_velocity", "");
  const io::Json& rolling = r.array(j, "rolling_joints", "");
  for (std::size_t i = 0; i < rolling.size(); ++i) {
    if (!rolling[i].is_string()) r.fail(r.index("rolling_joints", i), "expected a string");
    t.rolling_joints.push_back(rolling[i].get<std::string>());
  }
  const io::Json& pieces = r.array(j, "pieces", "");
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const std::string where = r.index("pieces", p);
    TrajectoryPiece piece;
    const Eigen::VectorXd times = r.vec(pieces[p], "times", where);
    piece.trajectory.times.assign(times.data(), times.data() + times.size());
    const io::Json& q = r.array(pieces[p], "q", where);
    if (q.size() != piece.trajectory.times.size())
      r.fail(r.join(where, "q"), "as many q as times, got " + std::to_string(q.size()) + " and " +
                                     std::to_string(piece.trajectory.times.size()));
    for (std::size_t i = 0; i < q.size(); ++i)
      piece.trajectory.q.push_back(r.numbers(q[i], r.index(r.join(where, "q"), i)));
    const io::Json& keys = r.array(pieces[p], "keyframes", where);
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const std::string k = r.index(r.join(where, "keyframes"), i);
      TrajectoryKeyframe f;
      f.time = r.num(keys[i], "t", k);
      f.posture = r.integer<long>(keys[i], "posture", k);
      f.waypoint = keys[i].contains("waypoint") ? r.integer<int>(keys[i], "waypoint", k) : -1;
      piece.keyframes.push_back(f);
      piece.trajectory.posture_times.push_back(f.time);
    }
    const io::Json& bad = r.array(pieces[p], "infeasible", where);
    for (std::size_t i = 0; i < bad.size(); ++i) {
      const std::string k = r.index(r.join(where, "infeasible"), i);
      const Eigen::VectorXd interval = r.numbers(bad[i], k, 2);
      piece.infeasible.emplace_back(interval[0], interval[1]);
    }
    t.pieces.push_back(std::move(piece));
  }
  return t;
}

void writeTrajectoryFiles(const RobotModel& robot, const RunTrajectory& t, const std::string& dir) {
  const std::filesystem::path d(dir);
  writeFileAtomically((d / "trajectory.json").string(), trajectoryJson(robot, t));
  writeFileAtomically((d / "trajectory.csv").string(), trajectoryCsvText(robot, t));
}

}  // namespace nspg
