#pragma once
/// \file pinocchio.hpp
/// The Pinocchio model and data behind a RobotModel and a RobotData, for Pinocchio's own
/// algorithms (dynamics, derivatives, other frames) on nspg's robots and postures. This is
/// the one public header that includes Pinocchio: the rest of nspg's API is Eigen and nspg
/// types. Build against the same Pinocchio as nspg (the venv's wheel) to include it.

#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <string>

#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

/// The kinematic tree: joint 0 is the universe, joint k + 1 is RobotModel::jointNames()[k].
const pinocchio::Model& pinocchioModel(const RobotModel& model);
/// The placements, Jacobians and CoM the kinematics functions of kinematics.hpp computed last.
pinocchio::Data& pinocchioData(RobotData& data);
const pinocchio::Data& pinocchioData(const RobotData& data);

/// The joint that moves link `link` (its body frame's parent joint).
inline int jointOfLink(const pinocchio::Model& m, const std::string& link) {
  return static_cast<int>(m.frames[m.getFrameId(link, pinocchio::BODY)].parentJoint);
}

}  // namespace nspg
