#include "viewer/mesh_simplify.hpp"

#include <meshoptimizer.h>

#include <vector>

namespace nspg::viewer {

Shape simplifyMesh(const Shape& mesh, std::size_t max_triangles) {
  const std::size_t index_count = mesh.triangles.size() / 3 * 3;
  const std::size_t vertex_count = mesh.vertices.size() / 3;
  if (index_count / 3 <= max_triangles || vertex_count == 0) return mesh;
  constexpr std::size_t kStride = 3 * sizeof(float);

  // Weld vertices at the same position (an STL file repeats them for every triangle), so
  // that the simplifier sees the connectivity.
  std::vector<unsigned int> remap(vertex_count);
  const std::size_t unique =
      meshopt_generateVertexRemap(remap.data(), mesh.triangles.data(), index_count,
                                  mesh.vertices.data(), vertex_count, kStride);
  std::vector<float> positions(3 * unique);
  meshopt_remapVertexBuffer(positions.data(), mesh.vertices.data(), vertex_count, kStride,
                            remap.data());
  std::vector<unsigned int> indices(index_count);
  meshopt_remapIndexBuffer(indices.data(), mesh.triangles.data(), index_count, remap.data());

  // An error bound of the whole extent: the triangle budget is what stops the simplifier.
  const std::size_t target = 3 * max_triangles;
  constexpr float kAnyError = 1.0f;
  std::vector<unsigned int> out(index_count);
  std::size_t n = meshopt_simplify(out.data(), indices.data(), index_count, positions.data(),
                                   unique, kStride, target, kAnyError, 0, nullptr);
  out.resize(n);
  for (std::size_t goal = target; n > target && goal > 0; goal /= 2) {
    std::vector<unsigned int> sloppy(out.size());
    n = meshopt_simplifySloppy(sloppy.data(), out.data(), out.size(), positions.data(), unique,
                               kStride, goal, kAnyError, nullptr);
    if (n <= target) out.assign(sloppy.begin(), sloppy.begin() + static_cast<std::ptrdiff_t>(n));
  }
  if (n > target) out.clear();  // nothing fits (no mesh gets here: goal 3 is one triangle)

  Shape s;
  s.type = ShapeType::Mesh;
  s.vertices.resize(positions.size());
  const std::size_t used = meshopt_optimizeVertexFetch(s.vertices.data(), out.data(), out.size(),
                                                       positions.data(), unique, kStride);
  s.vertices.resize(3 * used);
  s.triangles.assign(out.begin(), out.end());
  return s;
}

}  // namespace nspg::viewer
