#include "nspg/io/problem.hpp"

#include <filesystem>

#include "io/yaml_reader.hpp"
#include "nspg/error.hpp"
#include "nspg/kinematics.hpp"
#include "nspg/robot_catalog.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

std::string relativeTo(const std::string& base_dir, const std::string& p) {
  const fs::path path(p);
  return path.is_absolute() ? p : (fs::path(base_dir) / path).lexically_normal().string();
}

}  // namespace

namespace yaml {

/// `robot`: a name, or {urdf, srdf, package_dirs, name}; paths relative to the file.
RobotSource readRobot(const Field& f) {
  if (!f.node.IsDefined()) f.fail("missing (a robot name, or {urdf: ..., srdf: ...})");
  const std::string dir = fs::path(*f.file).parent_path().string();
  if (f.node.IsScalar()) {
    try {
      return robotSource(f.string());
    } catch (const Error& e) {
      f.fail(e.what());
    }
  }
  f.requireMap({"name", "urdf", "srdf", "package_dirs"});
  RobotSource s;
  s.urdf = relativeTo(dir, f.child("urdf").string());
  if (f.has("srdf")) s.srdf = relativeTo(dir, f.child("srdf").string());
  if (f.has("package_dirs"))
    for (const auto& d : f.child("package_dirs").strings())
      s.package_dirs.push_back(relativeTo(dir, d));
  if (f.has("name")) s.name = f.child("name").string();
  return s;
}

}  // namespace yaml

ProblemFile readProblemFile(const std::string& path) {
  ProblemFile p;
  p.path = fs::absolute(path).lexically_normal().string();
  std::string file;
  const yaml::Field root = yaml::loadFile(p.path, &file);
  root.requireMap({"robot", "q", "stance", "environment", "parameters"});
  p.robot = yaml::readRobot(root.child("robot"));
  const yaml::Field q = root.child("q");
  if (!q.node.IsDefined()) q.fail("missing (an SRDF posture name, or a list of nq numbers)");
  p.q_line = q.line();
  if (q.node.IsScalar())
    p.q_posture = q.string();
  else
    p.q_values = q.vector();
  p.stance = yaml::readStance(root.child("stance"), &p.contact_lines);
  const std::string dir = fs::path(p.path).parent_path().string();
  if (root.has("environment")) p.obstacles = yaml::readEnvironment(root.child("environment"), dir);
  if (root.has("parameters")) yaml::readParameters(root.child("parameters"), p.parameters);
  return p;
}

Environment problemEnvironment(const ProblemFile& p) {
  Environment env;
  for (const auto& o : p.obstacles) {
    try {
      env.add(o);
    } catch (const Error& e) {
      throw Error(p.path + ": key 'environment', obstacle '" + o.name + "': " + e.what());
    }
  }
  return env;
}

Eigen::VectorXd problemConfiguration(const ProblemFile& p, const RobotModel& robot) {
  const std::string where = p.path + ":" + std::to_string(p.q_line) + ": key 'q'";
  try {
    if (!p.q_posture.empty()) return robot.referencePosture(p.q_posture);
    validateConfiguration(robot, p.q_values, where);
  } catch (const Error& e) {
    const std::string msg = e.what();
    throw Error(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
  }
  return p.q_values;
}

void validateProblemStance(const ProblemFile& p, const RobotModel& robot) {
  try {
    validateStance(p.stance, robot);
  } catch (const Error& e) {
    // "contact N (frame ...)": point at that contact's line
    const std::string msg = e.what();
    int line = 0;
    const auto at = msg.find("contact ");
    if (at != std::string::npos) {
      const std::size_t idx = std::strtoul(msg.c_str() + at + 8, nullptr, 10);
      if (idx < p.contact_lines.size()) line = p.contact_lines[idx];
    }
    throw Error(p.path + (line ? ":" + std::to_string(line) : "") + ": key 'stance': " + msg);
  }
}

}  // namespace nspg
