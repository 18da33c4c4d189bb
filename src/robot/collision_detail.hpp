#pragma once
// Private: the geometry placements of the robot's collision geometries.

#include <Eigen/Core>

#include "robot/robot_model_impl.hpp"

namespace nspg {

/// Geometry placements at q (forward kinematics included).
void updateGeometryPlacements(const RobotModel::Impl& robot, RobotData::Impl& data,
                              const Eigen::VectorXd& q);

}  // namespace nspg
