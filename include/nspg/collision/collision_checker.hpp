#pragma once
/// \file collision/collision_checker.hpp
/// Self-collisions and collisions with the environment on the links' convex hulls, with the
/// colliding kinematic chains of the paper (§5.2.1).
///
/// Contact exemption (docs/collision.md): a link and a box, half-space or mesh that both touch
/// an active contact point (each within ε_touch of it) are not a collision — CENTAURO's wheel
/// on the floor under contact_i, a sole on its step — unless, for a half-space, the link
/// sinks below the contact's plane by more than the sink tolerance. A point cloud: the support
/// region of each contact (its cells within the support band plus half a cell of the contact's
/// plane and within R of the contact point along it, R the extent of the links touching the contact
/// plus the band) is exempt for every link, and the region's underside (below the plane lowered by
/// the sink tolerance) collides. Every other pair is checked.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

struct CollisionOptions {
  double touch_tolerance = 0.01;  ///< ε_touch, m
  /// Support regions: the band about a contact's plane (a cloud adds half a cell) and the
  /// margin added to the extent along it of the links within the band of the contact, m.
  double support_band = 0.015;
  /// How far a link touching a contact may reach below the contact's plane (half-spaces, and
  /// the undersides of point clouds' support regions), m; as ε_touch: a wheel touching within
  /// ε_touch is not called sunk.
  double sink_tolerance = 0.01;
  double security_margin = 0.0;  ///< m: pairs closer than this count as colliding
  bool check_self = true;
  bool check_environment = true;
};

/// A pair in collision: two link names (self) or a link and an obstacle name.
struct CollidingPair {
  std::string first;   ///< a link
  std::string second;  ///< a link or an obstacle
  bool self = true;
};

struct CollisionReport {
  /// Set by the caller: list the colliding pairs (true), or only the colliding chains and the
  /// base flag (false: `pairs` stays empty, a link known to collide is not tested again, and
  /// nothing is allocated; what the search needs, §5.2.1).
  bool with_pairs = true;
  bool free = true;
  std::vector<CollidingPair> pairs;
  /// Indices in RobotModel::chains() of the chains whose links collide (§5.2.1).
  std::vector<int> chains;
  /// A colliding link belongs to no chain (the base link).
  bool base_colliding = false;
};

struct LinkObstacleDistance {
  int link = -1;            ///< index in CollisionModel::links()
  int obstacle = -1;        ///< index in Environment::obstacles()
  double distance = 0.0;    ///< m, negative when penetrating
  Eigen::Vector3d on_link;  ///< closest points, world frame
  Eigen::Vector3d on_obstacle;
};

struct LinkLinkDistance {
  int first = -1, second = -1;  ///< indices in CollisionModel::links() (a checked pair)
  double distance = 0.0;        ///< m, negative when penetrating
  Eigen::Vector3d on_first;     ///< closest (witness) points, world frame
  Eigen::Vector3d on_second;
};

/// Work counters of a CollisionChecker, for benchmarks and tuning.
struct CollisionStats {
  std::size_t checks = 0;              ///< isFree calls
  std::size_t self_narrow = 0;         ///< self pairs that reached the narrow phase (GJK)
  std::size_t environment_narrow = 0;  ///< link × obstacle (or octree cell) narrow-phase tests
  std::size_t octree_nodes = 0;        ///< octree nodes visited (point clouds)
  std::size_t touch_tests = 0;         ///< link-touches-contact tests (exemption)
  std::size_t stance_updates = 0;      ///< per-stance precomputations (cache misses)
};

/// Broad phase: bounding spheres, then oriented boxes (each geometry's local AABB, placed).
/// Narrow phase: Coal's GJK run as an allocation-free boolean test on the convex hulls, boxes,
/// cylinders, spheres and capsules (it stops at the first separating plane), half-spaces
/// exactly by the support point along the normal; meshes and other shapes go to Coal's
/// collision functions (which allocate inside Coal 3.0.3). The hulls are the exact hulls of the
/// model's hull vertices (rebuilt once per process with qhull "Qt"), so that support points found
/// by hill climbing are exact. Point clouds: the octree is entered from a grid of its ~0.25 m nodes
/// under the link's box and traversed down to the occupied cells the link's box reaches; each is a
/// box tested with GJK. Contact exemption as above: the touching tests run only for a pair that
/// collides; for a point cloud, a cell (or a whole node) in a support region is skipped, for
/// every link. The per-stance work (which obstacles touch which contact) is cached, keyed by
/// the contact positions and normals.
///
/// The checker keeps references to the robot and the environment: both must outlive it.
/// Not thread-safe (one checker per thread).
class CollisionChecker {
 public:
  CollisionChecker(const Robot& robot, const Environment& environment,
                   const CollisionOptions& options = {});
  ~CollisionChecker();

  /// Is q free of collisions, the stance's contact points exempt as above? Stops at the first
  /// collision when `report` is null; otherwise fills it with every colliding pair (self
  /// pairs once per link pair, link × obstacle pairs once each) and chain. No allocation when
  /// `report` is null, once a stance with as many contacts has been seen (mesh obstacles
  /// excepted: Coal allocates). Throws nspg::Error for a q of the wrong size or non-finite.
  bool isFree(const Eigen::VectorXd& q, const Stance& stance, CollisionReport* report = nullptr);

  /// Like isFree(q, ...), on the placements `data` already holds (forwardKinematics,
  /// computeKinematics or computeFrameJacobians at the q to check): no kinematics recomputed.
  bool isFree(const RobotData& data, const Stance& stance, CollisionReport* report = nullptr);

  /// Distances between every collision link and every obstacle closer than `max_distance`
  /// at q (the exempt pairs left out), for collision-avoidance constraints. One entry per
  /// (link, obstacle) pair: the smallest over the link's geometries. Signed (negative when
  /// penetrating) for boxes, half-spaces and clouds; for a mesh, the distance to its
  /// triangles. For a point cloud, the distance to the nearest occupied cell (a box of the
  /// octree's resolution) that is not exempt, found by a best-first search of the octree
  /// pruned at the best distance so far (at most `max_distance`).
  const std::vector<LinkObstacleDistance>& distances(const Eigen::VectorXd& q, const Stance& stance,
                                                     double max_distance);

  /// Like distances(q, ...), on the placements `data` holds (as isFree(data, ...)).
  const std::vector<LinkObstacleDistance>& distances(const RobotData& data, const Stance& stance,
                                                     double max_distance);
  /// Signed distances of the checked self-collision pairs closer than `max_distance` at the
  /// placements `data` holds, one entry per link pair (the smallest over their geometries).
  const std::vector<LinkLinkDistance>& selfDistances(const RobotData& data, double max_distance);

  /// distances() and selfDistances() of only the links the last isFree(..., report) found
  /// colliding (link × obstacle for each such link, link × link for the pairs of two such
  /// links), on the placements that check used: nothing placed again, no search over the
  /// links that were free. After a check without a report: every link, as distances().
  const std::vector<LinkObstacleDistance>& collidingDistances(const Stance& stance,
                                                              double max_distance);
  const std::vector<LinkLinkDistance>& collidingSelfDistances(double max_distance);

  const CollisionOptions& options() const;
  const Robot& robot() const;
  const Environment& environment() const;

  /// The chain a link belongs to (index in robot.chains()), -1 for none. `link` indexes
  /// CollisionModel::links(); the first chain is returned when several hold the link.
  int chainOfLink(int link) const;

  /// The world box of the link's collision geometry at the placements `data` holds (the
  /// union of its shapes' placed local boxes); empty for a link without geometry.
  Eigen::AlignedBox3d linkBounds(const RobotData& data, int link);
  /// The link's bounding radius: the radius of a sphere holding all of its collision
  /// geometry, centred on it, m.
  double linkBoundingRadius(int link) const;

  const CollisionStats& stats() const;
  void resetStats();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Why no posture can realize `stance` on `environment`, or empty: a contact (not a ball
/// foot's) whose frame lies deeper inside its link's geometry (Robot::frameDepth) than
/// `options.sink_tolerance`, on a half-space whose plane passes within ε_touch of its point:
/// in every posture its link reaches that deep below the plane, and the half-space lets a link
/// sink only the tolerance. Names the contact, the frame, the link, the depth and the obstacle.
/// (A box floor does not test sinking; a scanned floor is not looked at here.)
std::string sinkingContact(const Robot& robot, const Environment& environment,
                           const CollisionOptions& options, const Stance& stance);

}  // namespace nspg
