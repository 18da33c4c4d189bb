#pragma once
/// \file robot.hpp
/// A robot as nspg loads it: its kinematic model and its collision model, built together
/// from one RobotSource (as Pinocchio's RobotWrapper holds Model and GeometryModel). Every
/// RobotModel function takes a Robot; what checks collisions takes a Robot.

#include <string>
#include <vector>

#include "nspg/collision/collision_model.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

class Robot : public RobotModel {
 public:
  /// Loads the robot, then its collision geometry; throws nspg::Error naming the file and
  /// element at fault.
  explicit Robot(const RobotSource& source, const CollisionModelOptions& options = {});

  const CollisionModel& collision() const { return collision_; }
  /// The robot model's warnings, then the collision model's.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  CollisionModel collision_;
  std::vector<std::string> warnings_;
};

}  // namespace nspg
