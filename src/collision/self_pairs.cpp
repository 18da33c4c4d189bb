// Self-collision tests over geometry pairs: spheres, oriented boxes, narrow phase.

#include "collision/self_pairs.hpp"

#include <algorithm>

#include "collision/bounding_volumes.hpp"

namespace nspg {

SelfCollisionPairs::SelfCollisionPairs(const RobotGeometry& robot,
                                       const std::vector<GeometryPair>& pairs, int link_pairs)
    : robot_(robot),
      hits_(static_cast<std::size_t>(link_pairs), 0),
      first_link_(static_cast<std::size_t>(link_pairs), -1),
      second_link_(static_cast<std::size_t>(link_pairs), -1) {
  pairs_.reserve(pairs.size());
  for (const auto& gp : pairs) {
    pairs_.push_back(
        {gp.first, gp.second, gp.link_pair,
         robot.prepared(gp.first).sphere_radius + robot.prepared(gp.second).sphere_radius});
    first_link_[static_cast<std::size_t>(gp.link_pair)] = robot.link(gp.first);
    second_link_[static_cast<std::size_t>(gp.link_pair)] = robot.link(gp.second);
    const auto most =
        static_cast<std::size_t>(std::max(robot.link(gp.first), robot.link(gp.second)));
    if (link_hits_.size() <= most) link_hits_.resize(most + 1, 0);
  }
}

bool SelfCollisionPairs::pairCollides(NarrowPhase& narrow, int a, int b, double margin) {
  const GeometryWorld& wa = robot_.world(a);
  const GeometryWorld& wb = robot_.world(b);
  const PreparedGeometry& ga = robot_.prepared(a);
  const PreparedGeometry& gb = robot_.prepared(b);
  if (ga.convex && gb.convex)
    return narrow.within(*ga.convex, wa.tf, *gb.convex, wb.tf, margin, wa.sphere - wb.sphere);
  return narrow.collide(ga.geometry, wa.tf, gb.geometry, wb.tf, margin);
}

bool SelfCollisionPairs::collide(NarrowPhase& narrow, double margin, Mode mode,
                                 std::size_t& narrow_tests) {
  const bool all = mode != Mode::FirstHit, links = mode == Mode::CollidingLinks;
  if (all) {
    std::fill(hits_.begin(), hits_.end(), 0);
    std::fill(link_hits_.begin(), link_hits_.end(), 0);
  }
  first_hit_ = -1;
  const auto& centres = robot_.centres();
  bool any = false;
  for (const Pair& p : pairs_) {
    // Bounding spheres inline (most pairs stop here), then the box test and the narrow phase.
    if (!spheresOverlap(centres[static_cast<std::size_t>(p.first)],
                        centres[static_cast<std::size_t>(p.second)], p.radii, margin))
      continue;
    if (all && hits_[static_cast<std::size_t>(p.link_pair)]) continue;
    const auto la = static_cast<std::size_t>(first_link_[static_cast<std::size_t>(p.link_pair)]);
    const auto lb = static_cast<std::size_t>(second_link_[static_cast<std::size_t>(p.link_pair)]);
    if (links && link_hits_[la] && link_hits_[lb]) continue;
    if (!obbOverlap(robot_.world(p.first).obb, robot_.world(p.second).obb, margin)) continue;
    ++narrow_tests;
    if (!pairCollides(narrow, p.first, p.second, margin)) continue;
    if (!all) {
      first_hit_ = p.link_pair;
      return true;
    }
    any = true;
    hits_[static_cast<std::size_t>(p.link_pair)] = 1;
    link_hits_[la] = link_hits_[lb] = 1;
  }
  return any;
}

}  // namespace nspg
