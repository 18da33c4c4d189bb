#pragma once
/// \file io/problem.hpp
/// Problem files (YAML): a robot, a configuration and a stance, the input of `nspg project`
/// and `nspg check`. The format is in docs/problem-format.md; the `stance` part is the one
/// scenario files reuse. Every error names the file, the line and the key at fault.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

struct ProblemFile {
  std::string path;   ///< absolute
  RobotSource robot;  ///< by name (catalog) or by paths (relative to the file)
  /// `q`: a reference posture's name, or nq numbers (checked once the robot is loaded).
  std::string q_posture;
  Eigen::VectorXd q_values;
  int q_line = 0;
  Stance stance;
  std::vector<int> contact_lines;  ///< line of each contact, for messages
  /// `environment`: the obstacles (files absolute); empty when the key is absent.
  std::vector<Obstacle> obstacles;
  /// `parameters`: NSPG parameters (defaults for the keys absent).
  NSPGParameters parameters;
  /// "FILE:LINE: key '...': ..." for what is valid but likely a mistake (no timeout and no
  /// iteration budget); the library prints nothing, the caller shows them.
  std::vector<std::string> warnings;
};

/// Reads and checks the file's syntax, types and ranges (core/input_limits.hpp), a key given
/// twice and an empty stance; throws nspg::Error "FILE:LINE: key '...': ...".
ProblemFile readProblemFile(const std::string& path);

/// The obstacles of a problem, with their geometry built (files read now).
Environment problemEnvironment(const ProblemFile& problem);

/// The file's configuration for a loaded robot (a posture name or nq numbers; a unit
/// quaternion); throws nspg::Error naming the file, the line and `q`.
Eigen::VectorXd problemConfiguration(const ProblemFile& problem, const RobotModel& robot);

/// validateStance against the robot, with errors prefixed by the file and the contact's line.
void validateProblemStance(const ProblemFile& problem, const RobotModel& robot);

}  // namespace nspg
