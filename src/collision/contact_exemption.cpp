// The contact exemption: which links and obstacles touch the stance's contact points, and
// the exemption balls of point clouds.

#include "collision/contact_exemption.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "collision/bounding_volumes.hpp"
#include "collision/octree_traversal.hpp"
#include "nspg/error.hpp"

namespace nspg {

using Vec3 = Eigen::Vector3d;

ContactExemption::ContactExemption(const Environment::Impl& environment, const RobotGeometry& robot,
                                   NarrowPhase& narrow, double touch_tolerance,
                                   CollisionStats& stats)
    : env_(environment),
      robot_(robot),
      narrow_(narrow),
      eps_(touch_tolerance),
      stats_(stats),
      touch_sphere_(touch_tolerance),
      point_(0.0) {
  touch_sphere_.computeLocalAABB();
  point_.computeLocalAABB();
}

void ContactExemption::beginCheck(const Stance& stance) {
  const int n = stance.size();
  bool same = stance_known_ && n == nc();
  for (int c = 0; same && c < n; ++c)
    same = contacts_[static_cast<std::size_t>(c)] ==
               stance.contacts[static_cast<std::size_t>(c)].position &&
           normals_[static_cast<std::size_t>(c)] ==
               stance.contacts[static_cast<std::size_t>(c)].rotation().col(2);
  if (!same) {
    ++stats_.stance_updates;
    contacts_.resize(static_cast<std::size_t>(n));
    normals_.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const Vec3& p = stance.contacts[static_cast<std::size_t>(c)].position;
      if (!p.allFinite())
        throw Error("collision checker: contact " + std::to_string(c) + " (frame '" +
                    stance.contacts[static_cast<std::size_t>(c)].frame +
                    "') has a non-finite position");
      contacts_[static_cast<std::size_t>(c)] = p;
      normals_[static_cast<std::size_t>(c)] =
          stance.contacts[static_cast<std::size_t>(c)].rotation().col(2);
    }
    const int nobst = static_cast<int>(env_.obstacles.size());
    obstacle_touches_.assign(static_cast<std::size_t>(nobst * n), 0);
    for (int o = 0; o < nobst; ++o)
      for (int c = 0; c < n; ++c)
        obstacle_touches_[static_cast<std::size_t>(o * n + c)] =
            obstacleTouches(o, contacts_[static_cast<std::size_t>(c)]);
    link_touches_.resize(robot_.robot().collision_links.size() * static_cast<std::size_t>(n));
    balls_.reserve(static_cast<std::size_t>(n));
    stance_known_ = true;
  }
  std::fill(link_touches_.begin(), link_touches_.end(), static_cast<signed char>(-1));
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

/// Is the link within ε_touch of contact c's point (computed once per check)?
bool ContactExemption::linkTouches(int link, int c) {
  signed char& memo = link_touches_[static_cast<std::size_t>(link * nc() + c)];
  if (memo >= 0) return memo;
  const Vec3& p = contacts_[static_cast<std::size_t>(c)];
  memo = 0;
  for (int g : robot_.linkGeometries(link)) {
    const PreparedGeometry& b = robot_.prepared(g);
    const GeometryWorld& w = robot_.world(g);
    if ((p - w.sphere).norm() > b.sphere_radius + eps_) continue;
    if (pointObbDistance2(p, w.obb) > eps_ * eps_) continue;
    ++stats_.touch_tests;
    bool touches;
    if (b.convex) {
      coal::Transform3s tp = coal::Transform3s::Identity();
      tp.setTranslation(p);
      touches = narrow_.within(*b.convex, w.tf, point_, tp, eps_, w.sphere - p);
    } else {
      coal::Transform3s tp = coal::Transform3s::Identity();
      tp.setTranslation(p);
      touches = narrow_.collide(&touch_sphere_, tp, b.geometry, w.tf, 0);
    }
    if (touches) {
      memo = 1;
      break;
    }
  }
  return memo;
}

bool ContactExemption::pairExempt(int link, int o) {
  const int n = nc();
  for (int c = 0; c < n; ++c)
    if (obstacle_touches_[static_cast<std::size_t>(o * n + c)] && linkTouches(link, c)) return true;
  return false;
}

void ContactExemption::collectBalls(int link, int o) {
  balls_.clear();
  const int n = nc();
  for (int c = 0; c < n; ++c)
    if (obstacle_touches_[static_cast<std::size_t>(o * n + c)] && linkTouches(link, c))
      balls_.push_back(c);
  // Ball radius: the link's reach from p_c along the contact's surface — the tangential
  // distance to its bounding sphere's centre plus that sphere's radius (a sole's frame off
  // the foot's centre still covers the toe; a wheel's, above its contact, gives its radius
  // alone) — plus a cell diagonal (a cell the link reaches may stick out of its sphere).
  const auto& gs = robot_.linkGeometries(link);
  Vec3 centre = Vec3::Zero();
  for (int g : gs) centre += robot_.world(g).sphere;
  centre /= static_cast<double>(std::max<std::size_t>(gs.size(), 1));
  double radius = 0;
  for (int g : gs)
    radius = std::max(radius,
                      (robot_.world(g).sphere - centre).norm() + robot_.prepared(g).sphere_radius);
  const double cell = std::sqrt(3.0) * env_.obstacles[static_cast<std::size_t>(o)].resolution;
  ball_radius_ = 0;
  for (int c : balls_) {
    const Vec3 d = centre - contacts_[static_cast<std::size_t>(c)];
    const Vec3& nz = normals_[static_cast<std::size_t>(c)];
    ball_radius_ = std::max(ball_radius_, (d - nz.dot(d) * nz).norm() + radius + cell);
  }
}

bool ContactExemption::insideBall(const Vec3& lo, const Vec3& hi) const {
  const double r2 = ball_radius_ * ball_radius_;
  for (int c : balls_) {
    const Vec3& p = contacts_[static_cast<std::size_t>(c)];
    if ((p - lo).cwiseAbs().cwiseMax((hi - p).cwiseAbs()).squaredNorm() <= r2) return true;
  }
  return false;
}

bool ContactExemption::cellExempt(const ObstacleGeometry& og, const CloudCell& cell, const Vec3& lo,
                                  const Vec3& hi) const {
  if (balls_.empty()) return false;
  if (insideBall(lo, hi)) return true;
  const double r2 = ball_radius_ * ball_radius_;
  bool straddles = false;
  for (int c : balls_)
    straddles =
        straddles || pointBoxDistance2(contacts_[static_cast<std::size_t>(c)], lo, hi) <= r2;
  if (!straddles) return false;
  for (std::uint32_t k = cell.begin; k < cell.end; ++k) {
    bool inside = false;
    for (int c : balls_)
      if ((og.points[k] - contacts_[static_cast<std::size_t>(c)]).squaredNorm() <= r2) {
        inside = true;
        break;
      }
    if (!inside) return false;
  }
  return true;
}

}  // namespace nspg
