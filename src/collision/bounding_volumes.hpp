#pragma once
// Private: the broad-phase tests on bounding volumes (spheres, oriented and axis-aligned
// boxes).

#include <Eigen/Core>
#include <cmath>

namespace nspg {

/// An oriented box: centre, axes (columns of R), half extents.
struct Obb {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
};

/// Do the boxes a (inflated by `margin` on every side) and b overlap? Separating-axis test
/// on the 15 candidate axes (Gottschalk's OBB test).
inline bool obbOverlap(const Obb& a, const Obb& b, double margin) {
  const Eigen::Matrix3d R = a.R.transpose() * b.R;
  const Eigen::Vector3d t = a.R.transpose() * (b.c - a.c);
  const Eigen::Matrix3d AR = R.cwiseAbs().array() + 1e-12;
  const Eigen::Vector3d ha = a.h.array() + margin;
  const Eigen::Vector3d& hb = b.h;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + AR.row(i).dot(hb)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > hb[j] + AR.col(j).dot(ha)) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

/// Is the axis-aligned box [lo, hi] separated from box a (inflated by `margin`) along one
/// of a's axes? With the world axes (an AABB test done by the caller), the face axes of
/// the separating-axis test: cheap, and enough to prune octree nodes.
inline bool separatedAlongAxes(const Obb& a, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                               double margin) {
  const Eigen::Vector3d e = 0.5 * (hi - lo);
  const Eigen::Vector3d t = a.R.transpose() * (0.5 * (lo + hi) - a.c);
  const Eigen::Vector3d reach = a.R.cwiseAbs().transpose() * e;
  return ((t.cwiseAbs() - reach).array() > a.h.array() + margin).any();
}

/// Squared distance from p to the axis-aligned box [lo, hi] (0 inside).
inline double pointBoxDistance2(const Eigen::Vector3d& p, const Eigen::Vector3d& lo,
                                const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

/// Squared distance from p to the oriented box b (0 inside).
inline double pointObbDistance2(const Eigen::Vector3d& p, const Obb& b) {
  const Eigen::Vector3d local = b.R.transpose() * (p - b.c);
  return (local.cwiseAbs() - b.h).cwiseMax(0.0).squaredNorm();
}

/// Squared distance between two axis-aligned boxes (0 when they overlap).
inline double boxBoxDistance2(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi,
                              const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
  return (alo - bhi).cwiseMax(blo - ahi).cwiseMax(0.0).squaredNorm();
}

inline bool boxesOverlap(const Eigen::Vector3d& alo, const Eigen::Vector3d& ahi,
                         const Eigen::Vector3d& blo, const Eigen::Vector3d& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

/// Are two spheres centred on ca and cb, with radii summing to `radii`, closer than `margin`?
inline bool spheresOverlap(const Eigen::Vector3d& ca, const Eigen::Vector3d& cb, double radii,
                           double margin) {
  const double r = radii + margin;
  return (ca - cb).squaredNorm() <= r * r;
}

}  // namespace nspg
