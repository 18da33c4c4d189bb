#pragma once
/// \file robot.hpp
/// A robot as nspg loads it: its kinematic model and its collision model, built together
/// from one RobotSource (as Pinocchio's RobotWrapper holds Model and GeometryModel). Every
/// RobotModel function takes a Robot; what checks collisions takes a Robot.

#include <map>
#include <string>
#include <vector>

#include "nspg/collision/collision_model.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/contact.hpp"

namespace nspg {

class Robot : public RobotModel {
 public:
  /// Loads the robot, then its collision geometry; throws nspg::Error naming the file and
  /// element at fault.
  explicit Robot(const RobotSource& source, const CollisionModelOptions& options = {});

  const CollisionModel& collision() const { return collision_; }
  /// How deep a frame's origin lies inside its link's collision geometry, m (0 outside it): a
  /// point contact at a frame this deep reaches its link that far below the contact's plane in
  /// every posture (unless the frame is a ball foot's).
  double frameDepth(int frame_id) const {
    return frame_depth_.at(static_cast<std::size_t>(frame_id));
  }

  /// What a contact should be told (empty: nothing): no link moving with its frame has
  /// collision geometry (contactFrameWarning), or, a point contact (not a wheel's), its frame
  /// is a foot's that stands more than 5 mm above its link's lowest point at the default
  /// posture and is not a ball foot (contactCandidateWarnings): what `nspg robot info` says.
  std::string contactWarning(const Contact& contact) const;

  /// The robot model's warnings, then the collision model's.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  CollisionModel collision_;
  std::vector<std::string> warnings_;
  std::vector<double> frame_depth_;
  std::map<std::string, std::string> foot_warnings_;  ///< per candidate frame
};

}  // namespace nspg
