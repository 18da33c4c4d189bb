#pragma once
// Private to src/collision/: what CollisionModel and CollisionData hold.

#include <pinocchio/multibody/geometry.hpp>
#include <pinocchio/multibody/model.hpp>

#include "nspg/collision/collision_model.hpp"

namespace nspg {

/// A self-collision pair at the level of geometry objects.
struct GeometryPair {
  int first;      ///< geometry index
  int second;     ///< geometry index
  int link_pair;  ///< index in CollisionModel::pairs()
};

struct CollisionModel::Impl {
  /// The robot's kinematic tree (its RobotModel's, which outlives this while it is built and
  /// whenever a caller passes that robot with this model).
  const pinocchio::Model* kinematics = nullptr;
  const pinocchio::Model& model() const { return *kinematics; }
  std::string urdf;                        ///< for messages
  std::vector<ReferencePosture> postures;  ///< the robot's, or its neutral configuration

  pinocchio::GeometryModel geom;  ///< the checks' geometry: hulls, decomposition parts, meshes
  /// The links' collision elements as the URDF gives them (meshes as triangle meshes,
  /// primitives as they are): the truth the self-collision matrix and the geometry rule are
  /// decided on. One object per URDF <collision>; geom_source maps geom onto it.
  pinocchio::GeometryModel mesh_geom;
  std::vector<int> mesh_geom_link;  ///< mesh_geom index -> index in collision_links
  std::vector<int> geom_source;     ///< geom index -> mesh_geom index
  std::vector<CollisionGeometryInfo> geometry_info;  ///< per mesh_geom object
  std::vector<PostureCollision> posture_collisions;

  std::vector<std::string> collision_links;
  std::vector<int> geom_link;                ///< geometry index -> index in collision_links
  std::vector<Eigen::Vector3d> geom_center;  ///< bounding sphere centre, geometry frame
  std::vector<double> geom_radius;           ///< bounding sphere radius
  std::vector<int> link_joint;               ///< collision link -> Pinocchio joint it moves with
  std::vector<LinkPair> pairs;
  std::vector<DisabledPair> disabled;
  std::vector<GeometryPair> geom_pairs;
  std::string disabled_source;
  std::vector<std::string> warnings;
};

struct CollisionData::Impl {
  explicit Impl(const CollisionModel::Impl& m) : geom_data(m.geom) {}
  pinocchio::GeometryData geom_data;
};

/// The one way into the pimpls, for the collision module's own sources.
struct CollisionModelAccess {
  static const CollisionModel::Impl& impl(const CollisionModel& m) { return *m.impl_; }
  static CollisionData::Impl& impl(CollisionData& d) { return *d.impl_; }
};

/// The same collision model with its geometry replaced by the URDF's own collision elements
/// (mesh_geom), for the self-collision matrix.
CollisionModel::Impl meshView(const CollisionModel::Impl& collision);

/// Are links la and lb (indices in collision_links) adjacent: rigidly attached or joined by
/// one joint?
bool adjacentLinks(const CollisionModel::Impl& collision, int la, int lb);

}  // namespace nspg
