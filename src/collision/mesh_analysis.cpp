#include "collision/mesh_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "util/numeric.hpp"

namespace nspg {

/// The exact hull (qhull "Qt", else "Qx") of points; its volume when "Qt" triangulated it.
/// Throws std::exception with qhull's message.
std::shared_ptr<coal::ConvexBase> exactHull(std::shared_ptr<std::vector<coal::Vec3s>> points,
                                            double* volume) {
  // Exact hulls: qhull "Qt" (triangulated); a hull with a vertex of more than the 255
  // neighbours Coal can store is retried with "Qx" (exact pre-merges, merged facets).
  // Merged approximations ("C-0.001") were measured 4 mm inside the exact hull and broke
  // Coal's support hill-climbing: speed comes from the checker's broad phase instead.
  std::string failure;
  const auto n = static_cast<unsigned>(points->size());
  try {
    std::shared_ptr<coal::ConvexBase> hull(coal::ConvexBase::convexHull(points, n, true, "Qt"));
    if (const auto* tri = dynamic_cast<const coal::Convex<coal::Triangle>*>(hull.get()))
      *volume = std::abs(tri->computeVolume());
    return hull;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  *volume = kNaN;
  try {
    return std::shared_ptr<coal::ConvexBase>(coal::ConvexBase::convexHull(points, n, false, "Qx"));
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const auto at = failure.find("message: ");
  throw std::runtime_error(at == std::string::npos ? failure : failure.substr(at + 9));
}

/// Closed: every edge (vertices welded by position) is shared by exactly two triangles.
/// Then the volume by the divergence theorem; NaN otherwise.
double closedMeshVolume(const coal::BVHModelBase& bvh) {
  if (!bvh.tri_indices || bvh.num_tris == 0) return kNaN;
  const auto& v = *bvh.vertices;
  std::vector<unsigned> order(bvh.num_vertices);
  for (unsigned i = 0; i < bvh.num_vertices; ++i) order[i] = i;
  const auto less = [&](unsigned a, unsigned b) {
    return std::lexicographical_compare(v[a].data(), v[a].data() + 3, v[b].data(), v[b].data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<unsigned> id(bvh.num_vertices);
  for (std::size_t k = 0, next = 0; k < order.size(); ++k) {
    if (k > 0 && v[order[k]] != v[order[k - 1]]) ++next;
    id[order[k]] = static_cast<unsigned>(next);
  }
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * std::size_t{bvh.num_tris});
  double six_v = 0;
  for (unsigned t = 0; t < bvh.num_tris; ++t) {
    const auto& tri = (*bvh.tri_indices)[t];
    six_v += v[tri[0]].dot(v[tri[1]].cross(v[tri[2]]));
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = id[tri[k]], b = id[tri[(k + 1) % 3]];
      if (a != b) edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t n = 1;
    while (k + n < edges.size() && edges[k + n] == edges[k]) ++n;
    if (n != 2) return kNaN;
    k += n;
  }
  return std::abs(six_v) / 6;
}

/// All vertices on one plane (or line): no solid, no hull.
bool isFlat(const coal::BVHModelBase& bvh) {
  if (bvh.num_vertices < 4) return true;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (unsigned i = 0; i < bvh.num_vertices; ++i) mean += (*bvh.vertices)[i];
  mean /= bvh.num_vertices;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (unsigned i = 0; i < bvh.num_vertices; ++i) {
    const Eigen::Vector3d d = (*bvh.vertices)[i] - mean;
    cov += d * d.transpose();
  }
  // Eigenvalues ascending: the spread across the thinnest direction against the widest.
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();
  return !(e[0] > 1e-18 * e[2]);
}

std::vector<Eigen::Vector3d> meshVertices(const coal::BVHModelBase& bvh) {
  if (!bvh.vertices) return {};
  return std::vector<Eigen::Vector3d>(bvh.vertices->begin(),
                                      bvh.vertices->begin() + bvh.num_vertices);
}

std::vector<Eigen::Vector3i> meshTriangles(const coal::BVHModelBase& bvh) {
  std::vector<Eigen::Vector3i> out;
  for (unsigned t = 0; bvh.tri_indices && t < bvh.num_tris; ++t) {
    const auto& tri = (*bvh.tri_indices)[t];
    out.emplace_back(static_cast<int>(tri[0]), static_cast<int>(tri[1]), static_cast<int>(tri[2]));
  }
  return out;
}

}  // namespace nspg
