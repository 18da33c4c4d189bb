#pragma once
// Private: what RobotModel and RobotData hold. Only nspg's own sources include this.

#include <coal/collision_data.h>

#include <map>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/geometry.hpp>
#include <pinocchio/multibody.hpp>

#include "nspg/kinematics.hpp"
#include "nspg/robot_model.hpp"

namespace nspg {

/// A self-collision pair at the level of geometry objects.
struct GeometryPair {
  int first;      ///< geometry index
  int second;     ///< geometry index
  int link_pair;  ///< index in RobotModel::collisionPairs()
};

struct RobotModel::Impl {
  std::string name, urdf, srdf;
  std::vector<std::string> package_dirs;
  RootJoint root = RootJoint::FreeFlyer;
  std::string root_link;

  pinocchio::Model model;
  pinocchio::GeometryModel geom;  ///< convex hulls (and primitive shapes) of the links

  double mass = 0;
  std::vector<std::string> joint_names;
  std::vector<int> idx_q, nq_j, idx_v, nv_j;
  Eigen::VectorXd lower, upper, vlimit;
  std::vector<std::string> unbounded_revolute;

  std::vector<ReferencePosture> postures;
  std::vector<Chain> chains;
  bool chains_from_srdf = false;

  std::vector<std::string> collision_links;
  std::vector<int> geom_link;                ///< geometry index -> index in collision_links
  std::vector<Eigen::Vector3d> geom_center;  ///< bounding sphere centre, geometry frame
  std::vector<double> geom_radius;           ///< bounding sphere radius
  std::vector<int> link_joint;               ///< collision link -> Pinocchio joint it moves with
  std::vector<LinkPair> pairs;
  std::vector<DisabledPair> disabled;
  std::vector<GeometryPair> geom_pairs;
  std::string disabled_source;
  bool lenient_srdf = false;
  std::vector<std::string> warnings;
};

struct RobotData::Impl {
  explicit Impl(const RobotModel::Impl& m);
  pinocchio::Data data;
  pinocchio::GeometryData geom_data;
  coal::CollisionRequest request;
  coal::CollisionResult result;
  Eigen::VectorXd q_tmp;
};

/// q uniform within the position limits from nq uniform [0,1) numbers u (unbounded joints
/// in [-π, π], the free-flyer at the origin with identity orientation).
void randomConfigurationFromUniform(const RobotModel::Impl& robot, const double* u,
                                    Eigen::VectorXd& q);

}  // namespace nspg
