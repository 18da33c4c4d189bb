#pragma once
// Private: what RobotModel and RobotData hold. Only nspg's own sources include this.

#include <coal/collision_data.h>

#include <map>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/geometry.hpp>
#include <pinocchio/multibody.hpp>

#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

/// A self-collision pair at the level of geometry objects.
struct GeometryPair {
  int first;      ///< geometry index
  int second;     ///< geometry index
  int link_pair;  ///< index in RobotModel::collisionPairs()
};

/// The joint that moves link `link` (its body frame's parent joint).
inline int jointOfLink(const pinocchio::Model& m, const std::string& link) {
  return static_cast<int>(m.frames[m.getFrameId(link, pinocchio::BODY)].parentJoint);
}

struct RobotModel::Impl {
  std::string name, urdf, srdf;
  std::vector<std::string> package_dirs;
  RootJoint root = RootJoint::FreeFlyer;
  std::string root_link;

  pinocchio::Model model;
  pinocchio::GeometryModel geom;  ///< the checks' geometry: hulls, decomposition parts, meshes
  /// The links' collision elements as the URDF gives them (meshes as triangle meshes,
  /// primitives as they are): the truth the self-collision matrix and the geometry rule are
  /// decided on. One object per URDF <collision>; geom_source maps geom onto it.
  pinocchio::GeometryModel mesh_geom;
  std::vector<int> mesh_geom_link;  ///< mesh_geom index -> index in collision_links
  std::vector<int> geom_source;     ///< geom index -> mesh_geom index
  std::vector<CollisionGeometryInfo> geometry_info;  ///< per mesh_geom object
  std::vector<PostureCollision> posture_collisions;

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
/// The same robot with its geometry replaced by the URDF's own collision elements
/// (mesh_geom), for the self-collision matrix.
RobotModel::Impl meshView(const RobotModel::Impl& robot);

/// Are links la and lb (indices in collision_links) adjacent: rigidly attached or joined by
/// one joint?
bool adjacentLinks(const RobotModel::Impl& robot, int la, int lb);

void randomConfigurationFromUniform(const RobotModel::Impl& robot, const double* u,
                                    Eigen::VectorXd& q);

}  // namespace nspg
