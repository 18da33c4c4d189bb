#pragma once
// Private: traversals of a point cloud's flat octree (environment_impl.hpp): entry from the
// grid of coarse nodes under a box, descent to the occupied cells a shape may reach, the
// nearest-first search, and the touch test of a point.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "collision/bounding_volumes.hpp"
#include "collision/environment_impl.hpp"

namespace nspg {

/// A node of a cloud's flat octree: index, depth below octomap's root, box.
struct NodeRef {
  std::uint32_t index = 0;
  int depth = 0;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();

  bool leaf() const { return depth == FlatOctree::kDepth; }
};

inline NodeRef rootOf(const ObstacleGeometry& og) {
  return {0, og.flat.root_depth, og.flat.root_min, og.flat.root_max};
}

/// The cell of a leaf node.
inline const CloudCell& cellOf(const ObstacleGeometry& og, const NodeRef& leaf) {
  return og.cells[og.flat.nodes[leaf.index].first];
}

/// Calls f(child) for each child of `node` (not a leaf) in octomap's order, until f returns
/// true; returns whether it did.
template <class F>
bool forChildren(const ObstacleGeometry& og, const NodeRef& node, F&& f) {
  const FlatOctreeNode& n = og.flat.nodes[node.index];
  NodeRef c;
  c.depth = node.depth + 1;
  c.index = n.first;
  for (unsigned i = 0; i < 8; ++i) {
    if (!(n.mask >> i & 1u)) continue;
    octreeChildBox(node.lo, node.hi, i, c.lo, c.hi);
    if (f(c)) return true;
    ++c.index;
  }
  return false;
}

/// Calls f(node) for each grid node of the cloud that meets the box [lo, hi], until f
/// returns true; returns whether it did.
template <class F>
bool forGridNodes(const ObstacleGeometry& og, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                  F&& f) {
  const Eigen::Vector3d a = lo.cwiseMax(og.aabb_min), b = hi.cwiseMin(og.aabb_max);
  if ((a.array() > b.array()).any()) return false;
  const FlatOctree& t = og.flat;
  const int shift = FlatOctree::kDepth - t.grid_depth;
  const octomap::OcTreeKey ka = og.tree->coordToKey(a.x(), a.y(), a.z());
  const octomap::OcTreeKey kb = og.tree->coordToKey(b.x(), b.y(), b.z());
  int from[3], to[3];
  for (unsigned axis = 0; axis < 3; ++axis) {
    from[axis] = std::max((static_cast<int>(ka[axis]) >> shift) - t.grid_min[axis], 0);
    to[axis] =
        std::min((static_cast<int>(kb[axis]) >> shift) - t.grid_min[axis], t.grid_size[axis] - 1);
  }
  const double size = og.resolution * static_cast<double>(1 << shift);
  NodeRef n;
  n.depth = t.grid_depth;
  for (int z = from[2]; z <= to[2]; ++z)
    for (int y = from[1]; y <= to[1]; ++y)
      for (int x = from[0]; x <= to[0]; ++x) {
        const std::uint32_t index =
            t.grid[static_cast<std::size_t>(x + t.grid_size.x() * (y + t.grid_size.y() * z))];
        if (index == FlatOctree::kNone) continue;
        n.index = index;
        const Eigen::Vector3i p = t.grid_min + Eigen::Vector3i(x, y, z);
        n.lo = ((p.cast<double>() * static_cast<double>(1 << shift)).array() - 32768.0) *
               og.resolution;
        n.hi = n.lo.array() + size;
        if (f(n)) return true;
      }
  return false;
}

/// Depth-first descent from `node` to the leaves a shape bounded by the sphere (centre,
/// radius) may reach: a node is entered when `enter(node)` says so, a child only when the
/// sphere reaches its box; `leaf(node)` is called on each leaf entered. Stops at the first
/// call that returns true, and returns whether one did.
template <class Enter, class Leaf>
bool anyLeaf(const ObstacleGeometry& og, const NodeRef& node, const Eigen::Vector3d& centre,
             double radius, Enter&& enter, Leaf&& leaf) {
  if (!enter(node)) return false;
  if (node.leaf()) return leaf(node);
  return forChildren(og, node, [&](const NodeRef& c) {
    return pointBoxDistance2(centre, c.lo, c.hi) <= radius * radius &&
           anyLeaf(og, c, centre, radius, enter, leaf);
  });
}

/// Best-first search from `node` for the leaf nearest to a shape bounded by the sphere
/// (centre, radius) and the box [lo, hi]: children in the order of a lower bound on their
/// distance, the ones whose bound reaches `best` pruned. `leaf(node)` is called on each leaf
/// reached and lowers `best` when it finds a nearer cell.
template <class Leaf>
void nearestLeaves(const ObstacleGeometry& og, const NodeRef& node, const Eigen::Vector3d& centre,
                   double radius, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                   const double& best, Leaf&& leaf) {
  if (node.leaf()) {
    leaf(node);
    return;
  }
  std::pair<double, NodeRef> order[8];
  int count = 0;
  forChildren(og, node, [&](const NodeRef& c) {
    const double lb = std::max(std::sqrt(pointBoxDistance2(centre, c.lo, c.hi)) - radius,
                               std::sqrt(boxBoxDistance2(c.lo, c.hi, lo, hi)));
    order[count++] = {lb, c};
    return false;
  });
  for (int k = 1; k < count; ++k)  // insertion sort of at most 8
    for (int j = k; j > 0 && order[j].first < order[j - 1].first; --j)
      std::swap(order[j], order[j - 1]);
  for (int k = 0; k < count; ++k) {
    if (order[k].first >= best) break;
    nearestLeaves(og, order[k].second, centre, radius, lo, hi, best, leaf);
  }
}

/// Is an occupied cell under `node` within sqrt(eps2) of p?
inline bool cloudTouches(const ObstacleGeometry& og, const NodeRef& node, const Eigen::Vector3d& p,
                         double eps2) {
  if (pointBoxDistance2(p, node.lo, node.hi) > eps2) return false;
  if (node.leaf()) return true;
  return forChildren(og, node, [&](const NodeRef& c) { return cloudTouches(og, c, p, eps2); });
}

}  // namespace nspg
