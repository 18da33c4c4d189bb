#include "io/input_checks.hpp"

#include <cstdlib>

#include "nspg/core/error.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg::io {

Environment buildEnvironment(const std::string& file, const std::vector<Obstacle>& obstacles) {
  return loadEnvironment(obstacles, file + ": key 'environment'");
}

Eigen::VectorXd configuration(const std::string& where, const std::string& posture,
                              const Eigen::VectorXd& values, const RobotModel& robot) {
  try {
    if (!posture.empty()) return robot.referencePosture(posture);
    validateConfiguration(robot, values, where);
  } catch (const Error& e) {
    const std::string msg = e.what();
    throw Error(msg.rfind(where, 0) == 0 ? msg : where + ": " + msg);
  }
  return values;
}

void validateStanceAt(const Stance& stance, const RobotModel& robot, const std::string& file,
                      const std::string& key, const std::vector<int>& contact_lines,
                      const std::string& note) {
  try {
    validateStance(stance, robot);
  } catch (const Error& e) {
    // "contact N (frame ...)": point at that contact's line
    const std::string msg = e.what();
    int line = 0;
    const auto at = msg.find("contact ");
    if (at != std::string::npos) {
      const std::size_t idx = std::strtoul(msg.c_str() + at + 8, nullptr, 10);
      if (idx < contact_lines.size()) line = contact_lines[idx];
    }
    throw Error(file + (line ? ":" + std::to_string(line) : "") + ": key '" + key + "'" + note +
                ": " + msg);
  }
}

}  // namespace nspg::io
