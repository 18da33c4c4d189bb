#pragma once
// Private to src/robot/: what RobotModel and RobotData hold. Other modules reach the
// Pinocchio model through nspg/robot/pinocchio.hpp.

#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

struct RobotModel::Impl {
  RobotSource source;
  std::string name, urdf, srdf;
  std::vector<std::string> package_dirs;
  std::vector<std::string> model_files;  ///< URDF, SRDF, collision meshes (resolved)
  RootJoint root = RootJoint::FreeFlyer;
  std::string root_link;

  pinocchio::Model model;

  double mass = 0;
  std::vector<std::string> joint_names;
  std::vector<int> idx_q, nq_j, idx_v, nv_j;
  Eigen::VectorXd lower, upper, vlimit;
  std::vector<std::string> unbounded_revolute;

  std::vector<ReferencePosture> postures;
  std::vector<Chain> chains;
  bool chains_from_srdf = false;

  std::vector<std::string> collision_element_links;
  std::vector<DisabledPair> srdf_disabled;
  bool lenient_srdf = false;
  std::vector<std::string> warnings;
  std::vector<BallFoot> ball_feet;
  std::vector<int> ball_of_frame;  ///< per frame: index in ball_feet, −1 for none
};

struct RobotData::Impl {
  explicit Impl(const RobotModel::Impl& m);
  pinocchio::Data data;
  Eigen::VectorXd q_tmp;
};

/// The one way into the pimpls, for the robot module's own sources.
struct RobotModelAccess {
  static const RobotModel::Impl& impl(const RobotModel& m) { return *m.impl_; }
  static RobotData::Impl& impl(RobotData& d) { return *d.impl_; }
  static const RobotData::Impl& impl(const RobotData& d) { return *d.impl_; }
};

/// q uniform within the position limits from nq uniform [0,1) numbers u (unbounded joints
/// in [-π, π], the free-flyer at the origin with identity orientation).
void randomConfigurationFromUniform(const RobotModel::Impl& robot, const double* u,
                                    Eigen::VectorXd& q);

}  // namespace nspg
