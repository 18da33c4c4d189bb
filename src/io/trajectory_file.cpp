#include "nspg/io/trajectory_file.hpp"

#include <charconv>
#include <filesystem>

#include "io/result_json.hpp"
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
  Json j = {{"format_version", 1},
            {"robot", robot.name()},
            {"repetition", t.repetition},
            {"rate", t.options.rate},
            {"duration_factor", t.options.duration_factor},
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

void writeTrajectoryFiles(const RobotModel& robot, const RunTrajectory& t, const std::string& dir) {
  const std::filesystem::path d(dir);
  writeFileAtomically((d / "trajectory.json").string(), trajectoryJson(robot, t));
  writeFileAtomically((d / "trajectory.csv").string(), trajectoryCsvText(robot, t));
}

}  // namespace nspg
