// The process-wide cache of prepared model geometries: exact hulls (qhull "Qt") and the
// bounds and support mappings built on them.

#include "collision/prepared_geometry.hpp"

#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

namespace nspg {
namespace {

/// The exact convex hull (qhull "Qt") of a hull's vertices: the same convex set, with a
/// vertex graph on which hill climbing finds the support point. The model's hulls are exact
/// already (src/robot), so this is a safeguard: hulls built with pre-merged facets ("Qt
/// C-0.001") have graphs with local maxima, where hill climbing (Coal's support function
/// too) misses the true support by centimetres in some directions. Null for small hulls and
/// when qhull fails: the model's hull is used.
std::shared_ptr<coal::ConvexBase> exactHull(const coal::ConvexBase& c) {
  if (c.num_points <= coal::ConvexBase::num_vertices_large_convex_threshold) return nullptr;
  auto points = std::make_shared<std::vector<coal::Vec3s>>(c.points->begin(),
                                                           c.points->begin() + c.num_points);
  try {
    std::shared_ptr<coal::ConvexBase> hull(
        coal::ConvexBase::convexHull(points, c.num_points, false, "Qt"));
    hull->computeLocalAABB();
    return hull;
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// The bounding sphere of g in its frame: centred on its local AABB, through its farthest
/// point.
void boundingSphere(const coal::CollisionGeometry& g, Eigen::Vector3d& center, double& radius) {
  center = g.aabb_local.center();
  radius = g.aabb_radius;
  switch (g.getNodeType()) {
    case coal::GEOM_CONVEX: {
      const auto& c = static_cast<const coal::ConvexBase&>(g);
      double r2 = 0;
      for (unsigned i = 0; i < c.num_points; ++i)
        r2 = std::max(r2, ((*c.points)[i] - center).squaredNorm());
      radius = std::sqrt(r2);
      break;
    }
    case coal::GEOM_CYLINDER: {
      const auto& c = static_cast<const coal::Cylinder&>(g);
      radius = std::hypot(c.radius, c.halfLength);
      break;
    }
    case coal::GEOM_BOX:
      radius = static_cast<const coal::Box&>(g).halfSide.norm();
      break;
    case coal::GEOM_SPHERE:
      radius = static_cast<const coal::Sphere&>(g).radius;
      break;
    case coal::GEOM_CAPSULE: {
      const auto& c = static_cast<const coal::Capsule&>(g);
      radius = c.radius + c.halfLength;
      break;
    }
    default:
      break;
  }
  radius = std::min(radius, g.aabb_radius);
}

std::shared_ptr<PreparedGeometry> prepare(const coal::CollisionGeometry& source) {
  auto p = std::make_shared<PreparedGeometry>();
  p->geometry = &source;
  if (const auto* convex = dynamic_cast<const coal::ConvexBase*>(&source)) {
    p->hull = exactHull(*convex);
    if (p->hull) p->geometry = p->hull.get();
  }
  const auto& box = p->geometry->aabb_local;
  p->box_center = box.center();
  p->box_half = (box.max_ - box.min_) / 2;
  boundingSphere(*p->geometry, p->sphere_center, p->sphere_radius);
  switch (p->geometry->getNodeType()) {
    case coal::GEOM_BOX:
    case coal::GEOM_SPHERE:
    case coal::GEOM_CAPSULE:
    case coal::GEOM_CYLINDER:
    case coal::GEOM_CONVEX:
      p->convex = static_cast<const coal::ShapeBase*>(p->geometry);
      break;
    default:
      break;
  }
  return p;
}

}  // namespace

std::vector<std::shared_ptr<const PreparedGeometry>> sharedPreparedGeometries(
    const std::vector<std::shared_ptr<coal::CollisionGeometry>>& geometries) {
  struct Entry {
    std::weak_ptr<coal::CollisionGeometry> source;
    std::shared_ptr<const PreparedGeometry> prepared;
  };
  static std::mutex mutex;
  static std::map<const coal::CollisionGeometry*, Entry> cache;
  std::vector<std::shared_ptr<const PreparedGeometry>> out;
  out.reserve(geometries.size());
  std::lock_guard<std::mutex> lock(mutex);
  bool pruned = false;
  for (const auto& g : geometries) {
    const auto it = cache.find(g.get());
    if (it != cache.end() && it->second.source.lock() == g) {
      out.push_back(it->second.prepared);
      continue;
    }
    if (!pruned) {  // a miss: drop the entries of geometries that no longer exist
      for (auto e = cache.begin(); e != cache.end();)
        e = e->second.source.expired() ? cache.erase(e) : std::next(e);
      pruned = true;
    }
    auto prepared = prepare(*g);
    cache[g.get()] = {g, prepared};
    out.push_back(std::move(prepared));
  }
  return out;
}

}  // namespace nspg
