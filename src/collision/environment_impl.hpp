#pragma once
// Private: the collision geometry Environment builds for each obstacle. Only nspg's own
// sources include this.

#include <coal/collision_object.h>
#include <coal/octree.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "nspg/collision/environment.hpp"

namespace nspg {

/// An occupied leaf of a point-cloud octree and the cloud's points inside it.
struct CloudCell {
  std::uint64_t code = 0;   ///< mortonCode of the leaf's octomap key
  std::uint32_t begin = 0;  ///< [begin, end) in ObstacleGeometry::points
  std::uint32_t end = 0;
};

/// Morton code of an octomap key: bit j of k[0], k[1], k[2] goes to bit 3j, 3j+1, 3j+2, so
/// the three bits of level d below the root (bits 3(15-d) ..) are octomap's child index.
inline std::uint64_t mortonCode(const octomap::OcTreeKey& k) {
  std::uint64_t code = 0;
  for (int j = 0; j < 16; ++j)
    for (int a = 0; a < 3; ++a)
      code |= static_cast<std::uint64_t>((k[static_cast<unsigned>(a)] >> j) & 1u) << (3 * j + a);
  return code;
}

/// A node of the flat copy of a cloud's octree. The children of a node are contiguous.
struct FlatOctreeNode {
  std::uint32_t first = 0;  ///< index of the first child in `nodes`; for a leaf, its cell
  std::uint8_t mask = 0;    ///< the children present (bit i: child i); 0 for a leaf
};

/// The octree of a cloud as one array (octomap's tree is a web of heap nodes; a traversal of
/// this copy stays in cache). Same hierarchy, leaves at octomap's full depth 16.
struct FlatOctree {
  static constexpr int kDepth = 16;
  std::vector<FlatOctreeNode> nodes;  ///< nodes[0]: the deepest node holding every cell
  int root_depth = 0;                 ///< depth of nodes[0] below octomap's root
  Eigen::Vector3d root_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d root_max = Eigen::Vector3d::Zero();

  /// Entry points: the nodes of depth `grid_depth` on a dense grid over the cloud's cells
  /// (kNone where no cell is), so that a query starts near its box instead of at the root.
  static constexpr std::uint32_t kNone = 0xffffffffu;
  int grid_depth = 0;
  Eigen::Vector3i grid_min = Eigen::Vector3i::Zero();  ///< key prefix of grid cell (0, 0, 0)
  Eigen::Vector3i grid_size = Eigen::Vector3i::Zero();
  std::vector<std::uint32_t> grid;  ///< x fastest

  /// Index of child i of node n (bit i of its mask must be set).
  std::uint32_t child(const FlatOctreeNode& n, unsigned i) const {
    return n.first + static_cast<std::uint32_t>(
                         __builtin_popcount(static_cast<unsigned>(n.mask) & ((1u << i) - 1u)));
  }
};

/// Box of octree child `i` from its parent's box [lo, hi] (octomap's child order: bit 0 is
/// x, bit 1 y, bit 2 z; a set bit takes the upper half).
inline void octreeChildBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, unsigned i,
                           Eigen::Vector3d& child_lo, Eigen::Vector3d& child_hi) {
  for (int a = 0; a < 3; ++a) {
    const double mid = 0.5 * (lo[a] + hi[a]);
    const bool upper = (i >> a) & 1u;
    child_lo[a] = upper ? mid : lo[a];
    child_hi[a] = upper ? hi[a] : mid;
  }
}

/// The collision geometry of one obstacle, in the world frame.
struct ObstacleGeometry {
  /// coal::Box, coal::Halfspace, coal::BVHModel<OBBRSS> (meshes) or coal::OcTree (clouds).
  coal::CollisionGeometryPtr_t geometry;
  /// World placement of `geometry` (identity for half-spaces and clouds, which are built in
  /// world coordinates).
  coal::Transform3s placement;
  /// World axis-aligned bounding box (±infinity for a half-space; occupied cells of a cloud).
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d aabb_max = Eigen::Vector3d::Zero();
  /// Oriented bounding box (box: the box itself; mesh: its local AABB, placed).
  Eigen::Vector3d obb_center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d obb_axes = Eigen::Matrix3d::Identity();  ///< columns: box axes in the world
  Eigen::Vector3d obb_half = Eigen::Vector3d::Zero();
  /// Half-space: the solid is {x : normal · x ≤ offset}.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;

  // Point clouds.
  std::shared_ptr<const octomap::OcTree> tree;  ///< leaves all at full depth (never pruned)
  FlatOctree flat;                              ///< the same tree, flattened
  double resolution = 0.0;
  std::vector<Eigen::Vector3d> points;  ///< world frame, grouped by cell (in `cells` order)
  std::vector<CloudCell> cells;         ///< sorted by code
  std::size_t file_points = 0;          ///< points read from the file (NaN ones excluded)

  /// The cell holding world point p, or null if p's cell is not occupied.
  const CloudCell* cellAt(const Eigen::Vector3d& p) const;
};

struct Environment::Impl {
  std::vector<Obstacle> obstacles;
  std::vector<ObstacleGeometry> geometry;  ///< one per obstacle, same order
};

/// The one way into the pimpl, for the collision module's own sources.
struct EnvironmentAccess {
  static const Environment::Impl& impl(const Environment& e) { return *e.impl_; }
};

}  // namespace nspg
