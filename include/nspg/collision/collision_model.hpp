#pragma once
/// \file collision_model.hpp
/// A robot's collision model, apart from its kinematic model as Pinocchio keeps GeometryModel
/// apart from Model: the geometry per link (Coal: primitives, exact convex hulls, convex
/// decompositions where a hull is not faithful, meshes), the self-collision pairs and the
/// matrix that decides them (with its cache), and what loading found at the reference
/// postures. Constant once built; scratch space per thread lives in CollisionData.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

/// How the self-collision matrix is computed when the SRDF disables no pair (MoveIt's
/// setup-assistant "default" and "always" rules; never its unsafe "never" rule).
struct SelfCollisionMatrixOptions {
  int samples = 1000;             ///< random configurations for the "always" rule
  double always_fraction = 0.95;  ///< colliding in at least this fraction: "always"
  unsigned seed = 0;              ///< sampling is deterministic
  std::string cache_dir;          ///< empty: $NSPG_CACHE_DIR, $XDG_CACHE_HOME/nspg, ~/.cache/nspg
  bool use_cache = true;
};

struct CollisionModelOptions {
  SelfCollisionMatrixOptions self_collision;
  double convex_hull_tolerance = 0.0;  ///< reserved; hulls are exact (qhull "Qt")
  /// The automatic rule's threshold: a closed mesh whose convex hull has more than this
  /// times its volume is decomposed (docs/robots.md).
  double max_hull_volume_ratio = 2.0;
};

/// What loading chose for one collision element of a link, and why.
struct CollisionGeometryInfo {
  std::string link;
  std::string mesh;  ///< the mesh file; empty for a primitive shape
  CollisionGeometryKind kind = CollisionGeometryKind::Primitive;
  int parts = 1;       ///< convex shapes in the checks (a decomposition's parts; 1 otherwise)
  std::string reason;  ///< why this representation (the rule that chose it, or the override)
  /// Volumes (m³) of the mesh (NaN when it is not closed) and of its convex hull (NaN: none).
  double mesh_volume = std::numeric_limits<double>::quiet_NaN();
  double hull_volume = std::numeric_limits<double>::quiet_NaN();
};

/// Two links in collision at a reference posture, in the geometry the checks use.
struct PostureCollision {
  std::string posture;
  LinkPair links;
  bool meshes_collide = false;  ///< the meshes (primitives as they are) collide too
  bool checked = false;         ///< the pair is checked: the checks find the posture colliding
  std::string resolution;       ///< how it is resolved, or what to write to resolve it
};

/// One shape of the checks, in its link's joint frame.
struct CollisionShape {
  enum class Type { Convex, Box, Cylinder, Capsule, Sphere, Mesh };
  Type type = Type::Box;
  std::string name;  ///< the geometry object's name (URDF link and element index)
  std::string link;
  /// Box: full edge lengths; cylinder and capsule: (radius, radius, length along z); sphere:
  /// (radius, radius, radius); a shape of another kind: its local bounding box, as a box.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> vertices;   ///< a hull's or a mesh's
  std::vector<Eigen::Vector3i> triangles;  ///< a mesh's
};

class CollisionModel {
 public:
  /// The geometry of `robot`'s URDF collision elements (the overrides of robot.source()
  /// applied) and its self-collision pairs. Throws nspg::Error naming the file and link at
  /// fault. Keeps no reference to `robot`.
  explicit CollisionModel(const RobotModel& robot, const CollisionModelOptions& options = {});
  ~CollisionModel();
  CollisionModel(CollisionModel&&) noexcept;
  CollisionModel& operator=(CollisionModel&&) noexcept;
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  /// Links that carry collision geometry (the checks' link indices), and the number of shapes.
  const std::vector<std::string>& links() const;
  int numGeometries() const;
  /// Link pairs checked for self-collision, and the disabled ones with their reasons.
  const std::vector<LinkPair>& pairs() const;
  const std::vector<DisabledPair>& disabledPairs() const;
  /// Where the disabled pairs came from: "srdf", "computed", or "cache" (computed earlier).
  const std::string& disabledPairsSource() const;

  /// Per collision element (URDF `<collision>`, in URDF order): the representation chosen
  /// and why (docs/robots.md, "Collision geometry").
  const std::vector<CollisionGeometryInfo>& geometryInfo() const;
  /// Link pairs in collision at the reference postures (adjacent pairs left out), in the
  /// geometry the checks use, each with its resolution.
  const std::vector<PostureCollision>& referencePostureCollisions() const;

  /// Every shape of the checks, in geometry order; the link-to-shape placements.
  std::vector<CollisionShape> shapes() const;
  /// The world placement of every shape at the placements `data` holds (forwardKinematics).
  std::vector<Eigen::Isometry3d> placements(const RobotModel& robot, const RobotData& data) const;
  /// The bounding-sphere centre (geometry frame) and radius of shape g.
  Eigen::Vector3d boundingCentre(int g) const;
  double boundingRadius(int g) const;
  /// The link (index in links()) of shape g.
  int geometryLink(int g) const;

  /// What building found, each naming the link or file: flat meshes, meshes that could not be
  /// decomposed, reference postures in self-collision.
  const std::vector<std::string>& warnings() const;

  struct Impl;

 private:
  friend struct CollisionModelAccess;
  std::unique_ptr<Impl> impl_;
};

/// Scratch space for one thread: the shapes' world placements and Coal's query buffers.
class CollisionData {
 public:
  explicit CollisionData(const CollisionModel& model);
  ~CollisionData();
  CollisionData(CollisionData&&) noexcept;
  CollisionData& operator=(CollisionData&&) noexcept;

  struct Impl;

 private:
  friend struct CollisionModelAccess;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
