#pragma once
/// \file robot_catalog.hpp
/// Robots by name: the models shipped by example-robot-data, and those nspg ships itself
/// (COMAN+, `cogimon`).

#include <string>
#include <vector>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

/// The package directory that holds example-robot-data (its `share` folder), as found at
/// build time; $NSPG_ROBOT_DATA_DIR overrides it.
std::string robotDataDir();

/// The folder of the robots nspg ships (`robots/` of the source tree; `share/nspg/robots` of an
/// installed nspg); $NSPG_ROBOTS_DIR overrides it.
std::string ownRobotsDir();

/// Names of the robots robotSource() knows, sorted.
std::vector<std::string> knownRobots();

/// The URDF/SRDF/package directories of a robot by name (e.g. "centauro", "talos",
/// "anymal", "cogimon"...). Throws nspg::Error listing the known names when unknown.
RobotSource robotSource(const std::string& name);

}  // namespace nspg
