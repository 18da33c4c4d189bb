// The contact exemption: which links and obstacles touch the stance's contact points, how far
// a link sinks below a contact's plane, and the support regions of point clouds.

#include "collision/contact_exemption.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "collision/bounding_volumes.hpp"
#include "collision/octree_traversal.hpp"
#include "nspg/core/error.hpp"

namespace nspg {

using Vec3 = Eigen::Vector3d;

ContactExemption::ContactExemption(const Environment::Impl& environment, const RobotGeometry& robot,
                                   NarrowPhase& narrow, const CollisionOptions& options,
                                   CollisionStats& stats)
    : env_(environment),
      robot_(robot),
      narrow_(narrow),
      eps_(options.touch_tolerance),
      band_(options.support_band),
      sink_(options.sink_tolerance),
      stats_(stats),
      touch_sphere_(options.touch_tolerance),
      point_(0.0),
      underside_(0.1, 0.1),
      rectangle_(0.1, 0.1, 0.0),
      touch_box_(0.1, 0.1, 0.1) {
  touch_sphere_.computeLocalAABB();
  point_.computeLocalAABB();
  underside_.computeLocalAABB();
}

void ContactExemption::beginCheck(const Stance& stance) {
  const int n = stance.size();
  bool same = stance_known_ && n == nc();
  for (int c = 0; same && c < n; ++c) {
    const Contact& k = stance.contacts[static_cast<std::size_t>(c)];
    same = contacts_[static_cast<std::size_t>(c)] == k.position &&
           rotations_[static_cast<std::size_t>(c)] == k.rotation() &&
           halves_[static_cast<std::size_t>(c)] ==
               (k.type == ContactType::Surface ? k.half_size : Eigen::Vector2d::Zero());
  }
  const int nobst = static_cast<int>(env_.obstacles.size());
  if (!same) {
    ++stats_.stance_updates;
    contacts_.resize(static_cast<std::size_t>(n));
    normals_.resize(static_cast<std::size_t>(n));
    rotations_.resize(static_cast<std::size_t>(n));
    halves_.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const Vec3& p = stance.contacts[static_cast<std::size_t>(c)].position;
      if (!p.allFinite())
        throw Error("collision checker: contact " + std::to_string(c) + " (frame '" +
                    stance.contacts[static_cast<std::size_t>(c)].frame +
                    "') has a non-finite position");
      contacts_[static_cast<std::size_t>(c)] = p;
      const Contact& k = stance.contacts[static_cast<std::size_t>(c)];
      rotations_[static_cast<std::size_t>(c)] = k.rotation();
      normals_[static_cast<std::size_t>(c)] = k.rotation().col(2);
      halves_[static_cast<std::size_t>(c)] =
          k.type == ContactType::Surface ? k.half_size : Eigen::Vector2d::Zero();
    }
    obstacle_touches_.assign(static_cast<std::size_t>(nobst * n), 0);
    for (int o = 0; o < nobst; ++o)
      for (int c = 0; c < n; ++c)
        obstacle_touches_[static_cast<std::size_t>(o * n + c)] =
            obstacleTouches(o, contacts_[static_cast<std::size_t>(c)]);
    link_touches_.resize(robot_.robot().collision_links.size() * static_cast<std::size_t>(n));
    radius_.resize(static_cast<std::size_t>(n));
    footprint_.resize(static_cast<std::size_t>(n));
    cloud_supports_.resize(static_cast<std::size_t>(nobst * n));
    stance_known_ = true;
  }
  std::fill(link_touches_.begin(), link_touches_.end(), static_cast<signed char>(-1));
  std::fill(cloud_supports_.begin(), cloud_supports_.end(), static_cast<signed char>(-1));
  regions_ready_ = false;
}

/// Is the obstacle within ε_touch of p (p inside the solid counts)?
bool ContactExemption::obstacleTouches(int o, const Vec3& p) {
  const auto& og = env_.geometry[static_cast<std::size_t>(o)];
  switch (env_.obstacles[static_cast<std::size_t>(o)].type) {
    case ObstacleType::HalfSpace:
      return og.normal.dot(p) - og.offset <= eps_;
    case ObstacleType::Box:
      return pointObbDistance2(p, Obb{og.obb_center, og.obb_axes, og.obb_half}) <= eps_ * eps_;
    case ObstacleType::Mesh: {
      if (pointBoxDistance2(p, og.aabb_min, og.aabb_max) > eps_ * eps_) return false;
      coal::Transform3s tp = coal::Transform3s::Identity();
      tp.setTranslation(p);
      return narrow_.collide(&touch_sphere_, tp, og.geometry.get(), og.placement, 0);
    }
    case ObstacleType::PointCloud:
      return cloudTouches(og, rootOf(og), p, eps_ * eps_);
  }
  return false;
}

/// Is the link within ε_touch of contact c (its point; a surface contact's rectangle), computed
/// once per check? A sole resting on corner spheres (Unitree G1) touches its rectangle there.
bool ContactExemption::linkTouches(int link, int c) {
  signed char& memo = link_touches_[static_cast<std::size_t>(link * nc() + c)];
  if (memo < 0) memo = linkWithin(link, c, eps_) ? 1 : 0;
  return memo;
}

/// Is the link within `tol` of contact c (its point; a surface contact's rectangle)? Geometries
/// that are not convex are tested at ε_touch whatever `tol`.
bool ContactExemption::linkWithin(int link, int c, double tol) {
  const Vec3& p = contacts_[static_cast<std::size_t>(c)];
  const Eigen::Vector2d& half = halves_[static_cast<std::size_t>(c)];
  const bool surface = half.maxCoeff() > 0;
  const double reach = tol + half.norm();
  coal::Transform3s tp = coal::Transform3s::Identity();
  tp.setTranslation(p);
  if (surface) {
    tp.setRotation(rotations_[static_cast<std::size_t>(c)]);
    rectangle_.halfSide << half.x(), half.y(), 0.0;
    rectangle_.computeLocalAABB();
    touch_box_.halfSide << half.x() + eps_, half.y() + eps_, eps_;
    touch_box_.computeLocalAABB();
  }
  for (int g : robot_.linkGeometries(link)) {
    const PreparedGeometry& b = robot_.prepared(g);
    const GeometryWorld& w = robot_.world(g);
    if ((p - w.sphere).norm() > b.sphere_radius + reach) continue;
    if (pointObbDistance2(p, w.obb) > reach * reach) continue;
    ++stats_.touch_tests;
    bool touches;
    if (b.convex)
      touches = surface ? narrow_.within(*b.convex, w.tf, rectangle_, tp, tol, w.sphere - p)
                        : narrow_.within(*b.convex, w.tf, point_, tp, tol, w.sphere - p);
    else
      touches = narrow_.collide(
          surface ? static_cast<const coal::CollisionGeometry*>(&touch_box_) : &touch_sphere_, tp,
          b.geometry, w.tf, 0);
    if (touches) return true;
  }
  return false;
}

double ContactExemption::linkHeight(int link, int c) {
  const Vec3& p = contacts_[static_cast<std::size_t>(c)];
  const Vec3& n = normals_[static_cast<std::size_t>(c)];
  double low = std::numeric_limits<double>::infinity();
  for (int g : robot_.linkGeometries(link)) {
    const PreparedGeometry& b = robot_.prepared(g);
    const GeometryWorld& w = robot_.world(g);
    const double h = b.convex
                         ? n.dot(narrow_.support(*b.convex, w.tf, -n) - p)
                         : n.dot(w.obb.c - p) - (w.obb.R.transpose() * n).cwiseAbs().dot(w.obb.h);
    low = std::min(low, h);
  }
  return low;
}

bool ContactExemption::pairExempt(int link, int o) {
  const int n = nc();
  // Only below a half-space's plane is the link's lowest point its depth in the obstacle;
  // beside a box or a mesh (a gripper around a bar, a ball hand on a hold) it is not.
  const bool floor = env_.obstacles[static_cast<std::size_t>(o)].type == ObstacleType::HalfSpace;
  for (int c = 0; c < n; ++c)
    if (obstacle_touches_[static_cast<std::size_t>(o * n + c)] && linkTouches(link, c) &&
        (!floor || linkHeight(link, c) >= -sink_))
      return true;
  return false;
}

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// The convex hull of `points` (sorted in place), counter-clockwise, into `hull` (Andrew's
/// monotone chain; no allocation once the buffers have grown).
void convexHull(std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& hull) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  hull.clear();
  if (points.size() < 3) {
    hull = points;
    return;
  }
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = hull.size();
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector2d& p = points[pass == 0 ? k : points.size() - 1 - k];
      while (hull.size() >= floor + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0)
        hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();  // the last point starts the other chain
  }
}

/// Is x within `grow` of the convex polygon `hull` (counter-clockwise)? Each edge's outward
/// distance at most `grow` (the polygon offset with mitred corners); a point or a segment by
/// its distance.
bool withinFootprint(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& x,
                     double grow) {
  if (hull.empty()) return false;
  if (hull.size() == 1) return (x - hull[0]).norm() <= grow;
  if (hull.size() == 2) {
    const Eigen::Vector2d ab = hull[1] - hull[0];
    const double s = std::clamp((x - hull[0]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (x - hull[0] - s * ab).norm() <= grow;
  }
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const Eigen::Vector2d& a = hull[k];
    const Eigen::Vector2d e = hull[(k + 1) % hull.size()] - a;
    const Eigen::Vector2d out(e.y(), -e.x());  // outward for a counter-clockwise polygon
    if (out.dot(x - a) > grow * out.norm()) return false;
  }
  return true;
}

}  // namespace

void ContactExemption::prepareRegions() {
  if (regions_ready_) return;
  regions_ready_ = true;
  const int nlinks = static_cast<int>(robot_.robot().collision_links.size());
  // A link landing on a contact counts from as high as the region's cells reach: the band, a
  // cell's centre half a cell above it and the cell's own half (the largest cloud cell).
  double cell = 0;
  for (const auto& og : env_.geometry) cell = std::max(cell, og.resolution);
  const double landing = band_ + cell;
  for (int c = 0; c < nc(); ++c) {
    // The links touching the contact or landing on it (a foot a centimetre above a scanned
    // floor's cells): the footprint is the hull of their geometries' boxes and the contact's
    // rectangle projected onto the plane (contact-frame x, y); R their farthest corner along
    // the surface, plus the band.
    const Vec3& p = contacts_[static_cast<std::size_t>(c)];
    const Vec3& n = normals_[static_cast<std::size_t>(c)];
    const Eigen::Matrix3d& R = rotations_[static_cast<std::size_t>(c)];
    const Eigen::Vector2d& h = halves_[static_cast<std::size_t>(c)];
    points_.clear();
    for (int k = 0; k < 4; ++k)
      points_.emplace_back((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y());
    double extent2 = h.squaredNorm();
    for (int link = 0; link < nlinks; ++link) {
      bool near = false;
      const double reach = landing + h.norm();
      for (int g : robot_.linkGeometries(link))
        near =
            near || (p - robot_.world(g).sphere).norm() <= robot_.prepared(g).sphere_radius + reach;
      if (!near || !(linkTouches(link, c) || linkWithin(link, c, landing))) continue;
      for (int g : robot_.linkGeometries(link)) {
        const Obb& b = robot_.world(g).obb;
        for (int k = 0; k < 8; ++k) {
          const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
          const Vec3 d = b.c + b.R * s.cwiseProduct(b.h) - p;
          extent2 = std::max(extent2, d.squaredNorm() - n.dot(d) * n.dot(d));
          points_.push_back((R.transpose() * d).head<2>());
        }
      }
    }
    radius_[static_cast<std::size_t>(c)] = std::sqrt(extent2) + band_;
    convexHull(points_, footprint_[static_cast<std::size_t>(c)]);
  }
}

/// A cell (centre, side) is in contact c's support region when its centre lies within the
/// band plus half a cell of the contact's plane and, along the surface, within the band of the
/// contact's footprint (the links on it, projected).
bool ContactExemption::cellInRegion(const Vec3& centre, double cell, int c) const {
  const Vec3 d = centre - contacts_[static_cast<std::size_t>(c)];
  const double dn = normals_[static_cast<std::size_t>(c)].dot(d);
  const double r = radius_[static_cast<std::size_t>(c)];
  if (std::abs(dn) > band_ + 0.5 * cell || d.squaredNorm() - dn * dn > r * r) return false;
  return withinFootprint(footprint_[static_cast<std::size_t>(c)],
                         (rotations_[static_cast<std::size_t>(c)].transpose() * d).head<2>(),
                         band_);
}

bool ContactExemption::cellExempt(const Vec3& lo, const Vec3& hi) const {
  const Vec3 centre = 0.5 * (lo + hi);
  const double cell = hi.x() - lo.x();
  for (int c = 0; c < nc(); ++c)
    if (cellInRegion(centre, cell, c)) return true;
  return false;
}

bool ContactExemption::nodeExempt(const Vec3& lo, const Vec3& hi, double cell) const {
  // The box of the centres of the cells the node may hold.
  const Vec3 m = 0.5 * (lo + hi);
  const Vec3 e = (0.5 * (hi - lo)).array() - 0.5 * cell;
  for (int c = 0; c < nc(); ++c) {
    const Vec3& n = normals_[static_cast<std::size_t>(c)];
    const Vec3 d = m - contacts_[static_cast<std::size_t>(c)];
    if (std::abs(n.dot(d)) + n.cwiseAbs().dot(e) > band_ + 0.5 * cell) continue;
    const Eigen::Matrix3d& R = rotations_[static_cast<std::size_t>(c)];
    bool inside = true;  // the region is convex: its corners in it, the box is
    for (int k = 0; inside && k < 8; ++k) {
      const Vec3 s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      const Vec3 x = d + s.cwiseProduct(e);
      inside = withinFootprint(footprint_[static_cast<std::size_t>(c)],
                               (R.transpose() * x).head<2>(), band_);
    }
    if (inside) return true;
  }
  return false;
}

namespace {

/// Does the subtree of `node` hold a cell in contact c's support region? `reach` bounds the
/// distance from the contact point to such a cell's box.
template <class InRegion>
bool anyCellIn(const ObstacleGeometry& og, const NodeRef& node, const Vec3& p, double reach2,
               InRegion& in_region) {
  if (pointBoxDistance2(p, node.lo, node.hi) > reach2) return false;
  if (node.leaf()) return in_region(0.5 * (node.lo + node.hi));
  return forChildren(og, node,
                     [&](const NodeRef& ch) { return anyCellIn(og, ch, p, reach2, in_region); });
}

}  // namespace

bool ContactExemption::cloudSupports(int o, int c) {
  signed char& memo = cloud_supports_[static_cast<std::size_t>(o * nc() + c)];
  if (memo >= 0) return memo;
  const auto& og = env_.geometry[static_cast<std::size_t>(o)];
  const double cell = og.resolution;
  const double reach = radius_[static_cast<std::size_t>(c)] + band_ + 2 * cell;
  auto in_region = [&](const Vec3& centre) { return cellInRegion(centre, cell, c); };
  memo =
      anyCellIn(og, rootOf(og), contacts_[static_cast<std::size_t>(c)], reach * reach, in_region);
  return memo;
}

bool ContactExemption::sinksIntoCloud(int g, int o) {
  const PreparedGeometry& b = robot_.prepared(g);
  const GeometryWorld& w = robot_.world(g);
  for (int c = 0; c < nc(); ++c) {
    const Vec3& p = contacts_[static_cast<std::size_t>(c)];
    const Vec3& n = normals_[static_cast<std::size_t>(c)];
    const double r = radius_[static_cast<std::size_t>(c)];
    // The underside: a cylinder of radius R, R deep, under the plane lowered by the sink
    // tolerance.
    const Vec3 d = w.sphere - p;
    const double dn = n.dot(d);
    if (dn - b.sphere_radius > -sink_ || dn + b.sphere_radius < -sink_ - r) continue;
    if (std::sqrt(std::max(d.squaredNorm() - dn * dn, 0.0)) - b.sphere_radius > r) continue;
    underside_.radius = r;
    underside_.halfLength = 0.5 * r;
    underside_.computeLocalAABB();
    coal::Transform3s tc = coal::Transform3s::Identity();
    tc.setQuatRotation(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), n));
    const Vec3 centre = p - (sink_ + 0.5 * r) * n;
    tc.setTranslation(centre);
    ++stats_.environment_narrow;
    const bool hit = b.convex
                         ? narrow_.within(*b.convex, w.tf, underside_, tc, 0, w.sphere - centre)
                         : narrow_.collide(b.geometry, w.tf, &underside_, tc, 0);
    if (hit && cloudSupports(o, c)) return true;
  }
  return false;
}

}  // namespace nspg
