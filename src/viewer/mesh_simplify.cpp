#include "viewer/mesh_simplify.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

namespace nspg::viewer {
namespace {

struct TripleHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int64_t v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

Shape clusterVertices(const Shape& mesh, double cell) {
  const std::size_t nv = mesh.vertices.size() / 3;
  std::unordered_map<std::array<std::int64_t, 3>, std::uint32_t, TripleHash> index;
  std::vector<std::uint32_t> remap(nv);
  std::vector<double> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < nv; ++i) {
    std::array<std::int64_t, 3> key;
    for (int a = 0; a < 3; ++a)
      key[static_cast<std::size_t>(a)] =
          static_cast<std::int64_t>(std::floor(mesh.vertices[3 * i + a] / cell));
    const auto [it, added] = index.emplace(key, static_cast<std::uint32_t>(count.size()));
    if (added) {
      sum.insert(sum.end(), {0.0, 0.0, 0.0});
      count.push_back(0);
    }
    remap[i] = it->second;
    for (int a = 0; a < 3; ++a) sum[3 * it->second + a] += mesh.vertices[3 * i + a];
    ++count[it->second];
  }
  Shape out;
  out.type = ShapeType::Mesh;
  out.vertices.resize(sum.size());
  for (std::size_t c = 0; c < count.size(); ++c)
    for (int a = 0; a < 3; ++a)
      out.vertices[3 * c + a] = static_cast<float>(sum[3 * c + a] / count[c]);
  std::unordered_set<std::array<std::int64_t, 3>, TripleHash> seen;
  for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
    std::array<std::int64_t, 3> tri = {remap[mesh.triangles[t]], remap[mesh.triangles[t + 1]],
                                       remap[mesh.triangles[t + 2]]};
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    // The same triangle with the same orientation: rotate the smallest index first.
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    if (!seen.insert(tri).second) continue;
    for (const std::int64_t v : tri) out.triangles.push_back(static_cast<std::uint32_t>(v));
  }
  return out;
}

Shape simplifyMesh(const Shape& mesh, std::size_t max_triangles) {
  if (mesh.triangles.size() / 3 <= max_triangles || mesh.vertices.empty()) return mesh;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (std::size_t i = 0; i + 2 < mesh.vertices.size(); i += 3)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], static_cast<double>(mesh.vertices[i + a]));
      hi[a] = std::max(hi[a], static_cast<double>(mesh.vertices[i + a]));
    }
  const double diagonal = std::max((hi - lo).norm(), 1e-9);
  double fine = diagonal * 1e-5, coarse = diagonal;  // coarse fits: one cell, no triangle
  Shape best = clusterVertices(mesh, coarse);
  for (int iteration = 0; iteration < 18; ++iteration) {
    const double mid = std::sqrt(fine * coarse);
    Shape s = clusterVertices(mesh, mid);
    if (s.triangles.size() / 3 <= max_triangles) {
      coarse = mid;
      best = std::move(s);
    } else {
      fine = mid;
    }
  }
  return best;
}

}  // namespace nspg::viewer
