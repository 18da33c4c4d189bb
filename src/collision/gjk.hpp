#pragma once
// Private: a boolean GJK (Gilbert, Johnson, Keerthi 1988) proximity test on convex shapes,
// allocation-free. Coal 3.0.3's narrow phase allocates on every call (its COAL_ASSERT builds
// the exception object even when the check passes), which isFree must not do.

#include <coal/collision_object.h>
#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace nspg::gjk {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// The support mapping of a convex shape in its own frame: s(d) = argmax_{x in shape} d·x.
class Support {
 public:
  enum class Kind { None, Point, Box, Sphere, Capsule, Cylinder, Convex };

  /// From a Coal shape: box, sphere, capsule, cylinder or convex hull; false (Kind::None)
  /// for any other type. The shape must outlive this object. A hull's vertex graph is used
  /// for hill climbing when `use_graph` (it must then be the graph of the exact hull),
  /// otherwise every vertex is scanned.
  bool set(const coal::CollisionGeometry& g, bool use_graph = true) {
    kind_ = Kind::None;
    switch (g.getNodeType()) {
      case coal::GEOM_BOX:
        setBox(static_cast<const coal::Box&>(g).halfSide);
        break;
      case coal::GEOM_SPHERE:
        kind_ = Kind::Sphere;
        radius_ = static_cast<const coal::Sphere&>(g).radius;
        break;
      case coal::GEOM_CAPSULE:
        kind_ = Kind::Capsule;
        radius_ = static_cast<const coal::Capsule&>(g).radius;
        half_length_ = static_cast<const coal::Capsule&>(g).halfLength;
        break;
      case coal::GEOM_CYLINDER:
        kind_ = Kind::Cylinder;
        radius_ = static_cast<const coal::Cylinder&>(g).radius;
        half_length_ = static_cast<const coal::Cylinder&>(g).halfLength;
        break;
      case coal::GEOM_CONVEX:
        setConvex(static_cast<const coal::ConvexBase&>(g), use_graph);
        break;
      default:
        break;
    }
    return kind_ != Kind::None;
  }

  void setBox(const Vec3& half) {
    kind_ = Kind::Box;
    half_ = half;
  }
  void setPoint() { kind_ = Kind::Point; }
  Kind kind() const { return kind_; }

  Vec3 local(const Vec3& d) const {
    switch (kind_) {
      case Kind::Box:
        return {d.x() >= 0 ? half_.x() : -half_.x(), d.y() >= 0 ? half_.y() : -half_.y(),
                d.z() >= 0 ? half_.z() : -half_.z()};
      case Kind::Sphere:
        return radius_ * unit(d);
      case Kind::Capsule:
        return Vec3(0, 0, d.z() >= 0 ? half_length_ : -half_length_) + radius_ * unit(d);
      case Kind::Cylinder: {
        const double n = std::hypot(d.x(), d.y());
        const double s = n > 0 ? radius_ / n : 0.0;
        return {s * d.x(), s * d.y(), d.z() >= 0 ? half_length_ : -half_length_};
      }
      case Kind::Convex:
        return convexSupport(d);
      default:
        return Vec3::Zero();
    }
  }

 private:
  static Vec3 unit(const Vec3& d) {
    const double n = d.norm();
    return n > 0 ? Vec3(d / n) : Vec3::UnitX();
  }

  /// The 14 warm-start directions: the 6 axes and the 8 cube diagonals.
  static const std::array<Vec3, 14>& directions() {
    static const std::array<Vec3, 14> dirs = [] {
      std::array<Vec3, 14> d;
      int k = 0;
      for (int a = 0; a < 3; ++a)
        for (int s : {1, -1}) d[static_cast<std::size_t>(k++)] = s * Vec3::Unit(a);
      for (int sx : {1, -1})
        for (int sy : {1, -1})
          for (int sz : {1, -1}) d[static_cast<std::size_t>(k++)] = Vec3(sx, sy, sz).normalized();
      return d;
    }();
    return dirs;
  }

  void setConvex(const coal::ConvexBase& c, bool use_graph) {
    kind_ = Kind::Convex;
    points_ = c.points.get();
    count_ = c.num_points;
    neighbors_ = use_graph && c.num_points > 32 && c.neighbors ? c.neighbors.get() : nullptr;
    for (std::size_t i = 0; i < directions().size(); ++i) {
      unsigned best = 0;
      for (unsigned k = 1; k < count_; ++k)
        if (directions()[i].dot((*points_)[k]) > directions()[i].dot((*points_)[best])) best = k;
      warm_[i] = best;
    }
  }

  /// Hill climbing on the hull's vertex graph from the best warm-start vertex (a local
  /// maximum of a linear function on a convex polytope's graph is global); all vertices
  /// when the hull is small or has no graph.
  Vec3 convexSupport(const Vec3& d) const {
    const auto& p = *points_;
    if (!neighbors_) {
      unsigned best = 0;
      double bv = d.dot(p[0]);
      for (unsigned k = 1; k < count_; ++k) {
        const double v = d.dot(p[k]);
        if (v > bv) bv = v, best = k;
      }
      return p[best];
    }
    std::size_t start = 0;
    double sv = -1e300;
    for (std::size_t i = 0; i < directions().size(); ++i) {
      const double v = directions()[i].dot(d);
      if (v > sv) sv = v, start = i;
    }
    unsigned at = warm_[start];
    double best = d.dot(p[at]);
    for (bool moved = true; moved;) {
      moved = false;
      const auto& n = (*neighbors_)[at];
      unsigned next = at;
      for (int j = 0; j < n.count(); ++j) {
        const double v = d.dot(p[n[j]]);
        if (v > best) best = v, next = n[j], moved = true;
      }
      at = next;
    }
    return p[at];
  }

  Kind kind_ = Kind::None;
  Vec3 half_ = Vec3::Zero();
  double radius_ = 0, half_length_ = 0;
  const std::vector<coal::Vec3s>* points_ = nullptr;
  const std::vector<coal::ConvexBase::Neighbors>* neighbors_ = nullptr;
  unsigned count_ = 0;
  std::array<unsigned, 14> warm_{};
};

/// A support mapping placed in the world: x_world = R x + t.
struct Placed {
  const Support* shape = nullptr;
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 operator()(const Vec3& d) const { return R * shape->local(R.transpose() * d) + t; }
};

namespace detail {

struct Simplex {
  Vec3 p[4];
  int n = 0;
};

/// Closest point of triangle (a, b, c) to the origin; `s` is reduced to the vertices of
/// the feature holding it (Voronoi regions, as in Ericson's Real-Time Collision Detection).
inline Vec3 closestOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, Simplex& s) {
  const Vec3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0 && d2 <= 0) return s.p[0] = a, s.n = 1, a;
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0 && d4 <= d3) return s.p[0] = b, s.n = 1, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    s.p[0] = a, s.p[1] = b, s.n = 2;
    return a + v * ab;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0 && d5 <= d6) return s.p[0] = c, s.n = 1, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    s.p[0] = a, s.p[1] = c, s.n = 2;
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    s.p[0] = b, s.p[1] = c, s.n = 2;
    return b + w * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate (collinear): the best of the edges
    Vec3 best = a;
    s.p[0] = a, s.n = 1;
    const Vec3* v[3] = {&a, &b, &c};
    for (int i = 0; i < 3; ++i) {
      const Vec3& p = *v[i];
      const Vec3& q = *v[(i + 1) % 3];
      const Vec3 pq = q - p;
      const double l = pq.squaredNorm();
      const double t = l > 0 ? std::clamp(-p.dot(pq) / l, 0.0, 1.0) : 0.0;
      const Vec3 x = p + t * pq;
      if (x.squaredNorm() < best.squaredNorm()) {
        best = x;
        s.p[0] = p, s.p[1] = q, s.n = 2;
      }
    }
    return best;
  }
  s.p[0] = a, s.p[1] = b, s.p[2] = c, s.n = 3;
  return a + ab * (vb / sum) + ac * (vc / sum);
}

/// Closest point of conv(s) to the origin, s reduced to the smallest sub-simplex holding
/// it; `inside` when the origin is inside the tetrahedron.
inline Vec3 closest(Simplex& s, bool& inside) {
  inside = false;
  switch (s.n) {
    case 1:
      return s.p[0];
    case 2: {
      const Vec3 a = s.p[0], ab = s.p[1] - s.p[0];
      const double l = ab.squaredNorm();
      const double t = l > 0 ? -a.dot(ab) / l : 0.0;
      if (t <= 0) return s.n = 1, a;
      if (t >= 1) return s.p[0] = s.p[1], s.n = 1, s.p[0];
      return a + t * ab;
    }
    case 3:
      return closestOnTriangle(s.p[0], s.p[1], s.p[2], s);
    default: {
      // Faces with the vertex left out; the origin outside a face's plane (away from the
      // fourth vertex) sees that face.
      static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
      const Simplex t = s;
      double best = std::numeric_limits<double>::infinity();
      Vec3 out = Vec3::Zero();
      bool any = false;
      for (const auto& f : kFaces) {
        const Vec3& a = t.p[f[0]];
        const Vec3 n = (t.p[f[1]] - a).cross(t.p[f[2]] - a);
        const double side_origin = -n.dot(a), side_vertex = n.dot(t.p[f[3]] - a);
        const bool degenerate = std::abs(side_vertex) <= 1e-14 * (n.norm() + 1e-300);
        if (!degenerate && side_origin * side_vertex > 0) continue;  // origin on the inner side
        any = true;
        Simplex r = t;
        const Vec3 x = closestOnTriangle(a, t.p[f[1]], t.p[f[2]], r);
        if (x.squaredNorm() < best) best = x.squaredNorm(), out = x, s = r;
      }
      if (!any) inside = true;
      return out;
    }
  }
}

}  // namespace detail

/// Is the distance between shapes a and b at most `margin` (≥ 0)? `guess`: a direction
/// from b towards a (e.g. between their centres). Touching (within 1e-9 m) counts as
/// within; undecided after the iteration cap counts as within (conservative).
inline bool within(const Placed& a, const Placed& b, double margin, Vec3 v) {
  if (!(v.squaredNorm() > 1e-24)) v = Vec3::UnitX();
  detail::Simplex s;
  const double m = margin + 1e-9;
  for (int it = 0; it < 128; ++it) {
    const Vec3 w = a(-v) - b(v);  // support of the difference A - B along -v
    const double vw = v.dot(w), vv = v.squaredNorm();
    if (vw > 0 && vw * vw > m * m * vv) return false;  // a plane separates by more than m
    bool repeated = false;
    for (int i = 0; i < s.n; ++i) repeated = repeated || (s.p[i] - w).squaredNorm() <= 1e-24;
    if (repeated || (s.n > 0 && vv - vw <= 1e-12 * vv)) return vv <= m * m;  // converged
    s.p[s.n++] = w;
    bool inside = false;
    v = detail::closest(s, inside);
    if (inside || v.squaredNorm() <= m * m) return true;  // |v| bounds the distance above
  }
  return true;
}

}  // namespace nspg::gjk
