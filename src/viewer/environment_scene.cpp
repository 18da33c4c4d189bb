#include <algorithm>

#include "nspg/collision/environment.hpp"
#include "nspg/viewer/scene_export.hpp"

namespace nspg::viewer {

std::vector<SceneObstacle> exportEnvironmentScene(const Environment& env, std::size_t max_points) {
  std::vector<SceneObstacle> out;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  for (int i = 0; i < env.size(); ++i) {
    const Obstacle& o = env.obstacles()[static_cast<std::size_t>(i)];
    SceneObstacle s;
    s.name = o.name;
    s.type = o.type;
    s.pose = o.pose;
    s.size = o.size;
    if (o.type == ObstacleType::Mesh) {
      // The file's triangles, scale applied, in the obstacle's frame.
      env.meshTriangles(i, vertices, triangles);
      s.mesh.type = ShapeType::Mesh;
      for (const auto& v : vertices)
        for (int a = 0; a < 3; ++a) s.mesh.vertices.push_back(static_cast<float>(v[a]));
      for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k) s.mesh.triangles.push_back(static_cast<std::uint32_t>(t[k]));
    }
    if (o.type == ObstacleType::PointCloud) {
      const auto& points = env.cloudPoints(i);
      s.total_points = points.size();
      const std::size_t stride =
          max_points == 0 ? points.size() + 1
                          : std::max<std::size_t>(1, (points.size() + max_points - 1) / max_points);
      for (std::size_t p = 0; p < points.size(); p += stride)
        for (int a = 0; a < 3; ++a) s.points.push_back(static_cast<float>(points[p][a]));
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace nspg::viewer
