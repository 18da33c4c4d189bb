#pragma once
/// \file robot_model.hpp
/// A floating-base robot loaded from URDF + SRDF: kinematic tree (Pinocchio), joint limits,
/// kinematic chains, reference postures, frames and the SRDF's disabled collision pairs. Its
/// collision geometry is a model of its own (nspg/collision/collision_model.hpp), as Pinocchio
/// keeps Model apart from GeometryModel; nspg/collision/robot.hpp holds both. The model is
/// constant once loaded; scratch space lives in RobotData (kinematics.hpp), as Pinocchio keeps
/// Model and Data apart.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace nspg {

/// How a collision element (a URDF `<collision>`) is represented in the checks: a primitive
/// shape as it is; a mesh by its exact convex hull, by a convex decomposition (several hulls,
/// CoACD), or as the triangle mesh itself (Coal's BVH, slower).
enum class CollisionGeometryKind { Primitive, Hull, Decomposition, Mesh };

const char* toString(CollisionGeometryKind kind);
/// "hull", "decomposition" or "mesh" (what an override may say); throws nspg::Error otherwise.
CollisionGeometryKind collisionGeometryKindFromString(const std::string& s);

/// Where a robot comes from. `urdf` is required; `srdf` is optional (no chains, postures or
/// disabled pairs then). `package_dirs` resolve `package://NAME/...` as DIR/NAME/....
/// A frame added to the URDF's (a contact point at the bottom of a ball foot): its placement
/// relative to the frame or link `parent`.
struct FrameSpec {
  std::string name;
  std::string parent;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
};

/// A point contact's frame inside a ball foot: in a posture the ball's centre is one radius
/// above the contact point along the contact's normal, wherever the shank points, and the
/// contact point is where the ball touches (docs/robots.md, "Ball feet").
struct BallFoot {
  std::string frame;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< in the frame's coordinates
  double radius = 0;                                 ///< m
  /// How it was found: "sphere of link L", "mesh of link L (fit to 0.12 mm)", "robot mapping".
  std::string origin;
};

struct RobotSource {
  std::string name;  ///< shown in messages and outputs; defaults to the URDF's robot name
  std::string urdf;
  std::string srdf;
  std::vector<std::string> package_dirs;
  /// SRDF names unknown to the URDF are errors; when lenient, they are skipped with a
  /// warning instead (example-robot-data shares SRDFs between model variants, e.g. Solo 8
  /// and Solo 12, so its robots load leniently).
  bool lenient_srdf = false;
  /// Per link, the representation of its collision meshes, overriding the automatic rule
  /// (docs/robots.md): Hull, Decomposition or Mesh. A link unknown to the URDF is an error.
  std::map<std::string, CollisionGeometryKind> collision;
  /// Frames added to the model, in order (a later one may name an earlier one as parent). A
  /// name the model already has, or a parent it lacks, is an error naming the frame.
  std::vector<FrameSpec> frames;
  /// Per frame, a ball foot's radius (m) overriding what the collision geometry shows
  /// (docs/robots.md, "Ball feet"): > 0, the frame is the centre of a ball of that radius;
  /// 0, the frame is an ordinary point. A frame unknown to the model is an error.
  std::map<std::string, double> ball_feet;
};

enum class RootJoint { FreeFlyer, Urdf };

/// Which joints a chain's random velocity moves (docs/design.md, "Chains: the two readings"):
/// `TipToBase`, the paper's (§5.2.1: "the set of links and joints moving from the tip link to
/// the base link"): the chain's joints and those between the model's base and the chain (COMAN+'s
/// arms gain WaistLat and WaistYaw); `Srdf`, the chains as loaded (the SRDF's `<chain>`s, or the
/// tree's segments): `Chain::joints` alone.
enum class ChainReading { TipToBase, Srdf };

const char* toString(ChainReading reading);
/// "tip_to_base" or "srdf"; throws nspg::Error naming both.
ChainReading chainReadingFromString(const std::string& name);

/// A kinematic chain (SRDF `<chain base_link tip_link>`, or one branch of the tree).
struct Chain {
  std::string name;
  std::string base_link;
  std::string tip;                  ///< the tip link
  std::vector<std::string> joints;  ///< moving joints from base to tip, Pinocchio names
  std::vector<int> joint_ids;       ///< Pinocchio joint indices of `joints`
  std::vector<int> v_indices;       ///< tangent-space indices of those joints
  std::vector<std::string> links;   ///< links moved by the chain's joints (fixed children included)
  /// The tip-to-base reading's joints: the moving joints on the path from the root joint
  /// (excluded) down to the tip, in that order (`joints` when the chain starts at the base),
  /// preceded by any of `joints` off that path (a chain whose base is not the tip's ancestor).
  /// `links` stay the chain's own under either reading: they decide when the chain collides.
  std::vector<std::string> joints_to_base;
  std::vector<int> joint_ids_to_base;
  std::vector<int> v_indices_to_base;

  const std::vector<int>& velocityIndices(ChainReading reading) const {
    return reading == ChainReading::TipToBase ? v_indices_to_base : v_indices;
  }
  const std::vector<std::string>& jointNames(ChainReading reading) const {
    return reading == ChainReading::TipToBase ? joints_to_base : joints;
  }
};

struct ReferencePosture {
  std::string name;
  Eigen::VectorXd q;
};

/// A pair of links, in the order of the model's links.
struct LinkPair {
  std::string first;
  std::string second;
  bool operator==(const LinkPair& o) const { return first == o.first && second == o.second; }
};

/// A pair excluded from self-collision checking and why: "adjacent" (joined by one joint or
/// rigidly attached), "srdf: <reason>" (the SRDF's disable_collisions), "default" (meshes in
/// collision at the reference posture), "always" (meshes in collision in nearly all samples).
/// The "default" and "always" rules are decided on the URDF's meshes, never on hulls.
struct DisabledPair {
  LinkPair links;
  std::string reason;
};

class RobotModel {
 public:
  /// Loads and validates the robot; throws nspg::Error naming the file and element at fault.
  explicit RobotModel(const RobotSource& source);
  ~RobotModel();
  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const std::string& name() const;
  const std::string& urdfPath() const;  ///< absolute
  const std::string& srdfPath() const;  ///< absolute, empty when none
  const std::vector<std::string>& packageDirs() const;
  RootJoint rootJoint() const;
  const std::string& rootLink() const;  ///< the link the root joint moves (the base link)
  /// The source it was loaded from (paths as given; the collision overrides are read from it).
  const RobotSource& source() const;
  /// The URDF, the SRDF and every collision mesh the URDF names, resolved: what a cache
  /// keyed on the robot's files hashes.
  const std::vector<std::string>& modelFiles() const;

  int nq() const;
  int nv() const;
  double mass() const;

  /// Pinocchio's joint names in q order, the root joint included, the universe excluded.
  const std::vector<std::string>& jointNames() const;
  /// First q index and number of q entries (nq) / v entries (nv) of each joint of jointNames().
  const std::vector<int>& jointIdxQ() const;
  const std::vector<int>& jointNq() const;
  const std::vector<int>& jointIdxV() const;
  const std::vector<int>& jointNv() const;
  /// Index in jointNames() of a joint; throws nspg::Error naming the robot if unknown.
  int jointIndex(const std::string& joint) const;

  /// Position limits (size nq): ±infinity where a joint is unbounded (root joint, continuous
  /// joints, revolute joints whose URDF gives no limits).
  const Eigen::VectorXd& lowerPositionLimits() const;
  const Eigen::VectorXd& upperPositionLimits() const;
  /// Velocity limits (size nv); the root joint's entries are +infinity.
  const Eigen::VectorXd& velocityLimits() const;
  /// Names of revolute joints whose URDF gave no position limits, now unbounded.
  const std::vector<std::string>& unboundedRevoluteJoints() const;

  /// The neutral configuration (base at the origin, joints at zero or mid-range).
  Eigen::VectorXd neutralConfiguration() const;
  const std::vector<ReferencePosture>& referencePostures() const;
  /// A reference posture by name; throws nspg::Error listing the known ones.
  const Eigen::VectorXd& referencePosture(const std::string& name) const;
  /// The default reference: the SRDF's first group state, or the neutral configuration.
  Eigen::VectorXd defaultPosture() const;
  /// Its name: the group state's, or "neutral".
  std::string defaultPostureName() const;

  const std::vector<Chain>& chains() const;
  bool chainsFromSrdf() const;

  /// Frames (Pinocchio's: links, joints, fixed frames).
  bool hasFrame(const std::string& frame) const;
  /// Throws nspg::Error naming the frame and the robot, with close matches.
  int frameId(const std::string& frame) const;
  const std::string& frameName(int frame_id) const;
  int numFrames() const;
  /// Name of the link a frame is attached to (the frame itself for a link frame).
  std::string frameLink(int frame_id) const;
  /// The link a frame hangs from: for a link, its parent link (through the joint, fixed or
  /// moving, that attaches it); for any other frame, the link it is attached to.
  std::string parentLink(int frame_id) const;

  /// Links whose URDF gives `<collision>` elements, in the URDF's order of links.
  const std::vector<std::string>& linksWithCollisionElements() const;
  /// The SRDF's `<disable_collisions>`, as read (reason "srdf" or "srdf: <reason>"); names
  /// unknown to the URDF stay in (a lenient SRDF's: warned about).
  const std::vector<DisabledPair>& srdfDisabledCollisions() const;

  /// What loading skipped, adapted or suspects, each naming the link, group or file: lenient
  /// SRDF names, unbounded revolute joints, links with mass but no collision geometry.
  /// (The collision model's findings: CollisionModel::warnings().)
  const std::vector<std::string>& warnings() const;

  /// The ball feet (nspg::Robot finds them in its collision geometry; a RobotModel loaded
  /// alone has only the source's `ball_feet`), in frame order.
  const std::vector<BallFoot>& ballFeet() const;
  /// The ball foot of a frame, null for an ordinary frame.
  const BallFoot* ballFoot(int frame_id) const;

  struct Impl;

 protected:
  /// Replaces the ball feet (Robot's constructor, with what its geometry shows), the
  /// source's `ball_feet` applied on top.
  void setBallFeet(std::vector<BallFoot> detected);

 private:
  friend struct RobotModelAccess;
  std::unique_ptr<Impl> impl_;
};

const char* toString(RootJoint root);

}  // namespace nspg
