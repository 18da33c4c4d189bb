#pragma once
// Private: narrow-phase tests between the robot's own geometry objects.

#include <Eigen/Core>

#include "robot/robot_model_impl.hpp"

namespace nspg {

/// Geometry placements at q (forward kinematics included).
void updateGeometryPlacements(const RobotModel::Impl& robot, RobotData::Impl& data,
                              const Eigen::VectorXd& q);

/// Do geometry objects a and b intersect at the placements last computed?
bool geometriesCollide(const RobotModel::Impl& robot, RobotData::Impl& data, int a, int b);

/// Does any geometry of link la intersect any geometry of link lb?
bool linksCollide(const RobotModel::Impl& robot, RobotData::Impl& data, int la, int lb);

}  // namespace nspg
