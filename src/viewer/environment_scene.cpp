#include <coal/BVH/BVH_model.h>

#include <algorithm>

#include "collision/environment_impl.hpp"
#include "nspg/viewer/scene_export.hpp"

namespace nspg::viewer {

std::vector<SceneObstacle> exportEnvironmentScene(const Environment& env, std::size_t max_points) {
  std::vector<SceneObstacle> out;
  const auto& impl = env.impl();
  for (std::size_t i = 0; i < impl.obstacles.size(); ++i) {
    const Obstacle& o = impl.obstacles[i];
    const ObstacleGeometry& g = impl.geometry[i];
    SceneObstacle s;
    s.name = o.name;
    s.type = o.type;
    s.pose = o.pose;
    s.size = o.size;
    if (o.type == ObstacleType::Mesh) {
      // The BVH holds the file's triangles, scale applied, in the obstacle's frame.
      const auto* m = dynamic_cast<const coal::BVHModelBase*>(g.geometry.get());
      s.mesh.type = ShapeType::Mesh;
      for (unsigned v = 0; m && m->vertices && v < m->num_vertices; ++v)
        for (int a = 0; a < 3; ++a)
          s.mesh.vertices.push_back(static_cast<float>((*m->vertices)[v][a]));
      for (unsigned t = 0; m && m->tri_indices && t < m->num_tris; ++t)
        for (unsigned k = 0; k < 3; ++k)
          s.mesh.triangles.push_back(static_cast<std::uint32_t>((*m->tri_indices)[t][k]));
    }
    if (o.type == ObstacleType::PointCloud) {
      s.total_points = g.points.size();
      const std::size_t stride =
          max_points == 0
              ? g.points.size() + 1
              : std::max<std::size_t>(1, (g.points.size() + max_points - 1) / max_points);
      for (std::size_t p = 0; p < g.points.size(); p += stride)
        for (int a = 0; a < 3; ++a) s.points.push_back(static_cast<float>(g.points[p][a]));
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace nspg::viewer
