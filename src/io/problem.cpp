#include "nspg/io/problem.hpp"

#include <filesystem>

#include "io/input_checks.hpp"
#include "io/yaml_reader.hpp"

namespace fs = std::filesystem;

namespace nspg {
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
    p.q_values = q.lengths();
  const yaml::Field stance = root.child("stance");
  p.stance = yaml::readStance(stance, &p.contact_lines);
  if (p.stance.contacts.empty()) stance.fail("a stance needs at least one contact");
  const std::string dir = fs::path(p.path).parent_path().string();
  if (root.has("environment")) p.obstacles = yaml::readEnvironment(root.child("environment"), dir);
  if (root.has("parameters")) {
    yaml::readParameters(root.child("parameters"), p.parameters);
    p.warnings = yaml::budgetWarnings(root.child("parameters"), p.parameters);
  }
  return p;
}

Environment problemEnvironment(const ProblemFile& p) {
  return io::buildEnvironment(p.path, p.obstacles);
}

Eigen::VectorXd problemConfiguration(const ProblemFile& p, const RobotModel& robot) {
  return io::configuration(p.path + ":" + std::to_string(p.q_line) + ": key 'q'", p.q_posture,
                           p.q_values, robot);
}

void validateProblemStance(const ProblemFile& p, const RobotModel& robot) {
  io::validateStanceAt(p.stance, robot, p.path, "stance", p.contact_lines);
}

}  // namespace nspg
