#pragma once
// Private: checks of a problem or scenario file's content against the loaded robot, with
// errors naming the file, the line and the key.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg::io {

/// The obstacles with their geometry built; errors "FILE: key 'environment', obstacle 'X': ...".
Environment buildEnvironment(const std::string& file, const std::vector<Obstacle>& obstacles);

/// A posture by name, or nq numbers checked (unit quaternion); errors prefixed by `where`.
Eigen::VectorXd configuration(const std::string& where, const std::string& posture,
                              const Eigen::VectorXd& values, const RobotModel& robot);

/// validateStance, its error prefixed by "FILE:LINE: key 'KEY'NOTE: " with the line of the
/// contact at fault (`contact_lines`, when known).
void validateStanceAt(const Stance& stance, const RobotModel& robot, const std::string& file,
                      const std::string& key, const std::vector<int>& contact_lines,
                      const std::string& note = "");

}  // namespace nspg::io
