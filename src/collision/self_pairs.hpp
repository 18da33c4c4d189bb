#pragma once
// Private: self-collision tests over a list of geometry pairs — bounding spheres on a packed
// list, oriented boxes, then the narrow phase — for the first hit or for every colliding
// link pair. The one implementation behind CollisionChecker, selfCollisions(),
// linksInCollision() and the self-collision matrix.

#include <cstddef>
#include <vector>

#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"

namespace nspg {

class SelfCollisionPairs {
 public:
  /// FirstHit: stop at the first colliding pair. AllPairs: every colliding link pair.
  /// CollidingLinks: every link that collides, a pair skipped once both of its links are
  /// known to (what the search's colliding chains need, and cheaper in deep collision).
  enum class Mode { FirstHit, AllPairs, CollidingLinks };

  /// `pairs`: geometry pairs, each with its link pair's index in [0, link_pairs).
  SelfCollisionPairs(const RobotGeometry& robot, const std::vector<GeometryPair>& pairs,
                     int link_pairs);

  /// Does a pair collide (closer than `margin`) at the placements of `robot`? FirstHit
  /// returns at the first colliding pair; AllPairs marks every colliding link pair in
  /// hits(), testing a link pair's geometry pairs until one collides. `narrow_tests` counts
  /// the pairs that reached the narrow phase. Allocation-free.
  bool collide(NarrowPhase& narrow, double margin, Mode mode, std::size_t& narrow_tests);

  /// Per link pair: collided in the last AllPairs call (in a CollidingLinks call: the pairs
  /// found, not all of them).
  const std::vector<char>& hits() const { return hits_; }
  /// Per collision link: collided in the last AllPairs or CollidingLinks call.
  const std::vector<char>& linkHits() const { return link_hits_; }
  /// The link pair of the last FirstHit call's hit (-1: none).
  int firstHit() const { return first_hit_; }
  /// The two collision links of a link pair (indices in RobotModel::collisionLinks()).
  int firstLink(int link_pair) const { return first_link_[static_cast<std::size_t>(link_pair)]; }
  int secondLink(int link_pair) const { return second_link_[static_cast<std::size_t>(link_pair)]; }

 private:
  bool pairCollides(NarrowPhase& narrow, int a, int b, double margin);

  struct Pair {
    int first, second, link_pair;
    double radii;  ///< sum of the bounding-sphere radii
  };
  const RobotGeometry& robot_;
  std::vector<Pair> pairs_;
  std::vector<char> hits_, link_hits_;
  std::vector<int> first_link_, second_link_;
  int first_hit_ = -1;
};

}  // namespace nspg
