#include "nspg/viewer/scene_export.hpp"

#include <coal/BVH/BVH_model.h>
#include <coal/shape/geometric_shapes.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/geometry.hpp>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "robot/robot_model_impl.hpp"
#include "util/file_cache.hpp"
#include "util/hash.hpp"
#include "viewer/mesh_simplify.hpp"
#include "viewer/visual_geometry.hpp"

namespace nspg::viewer {
namespace {

Shape primitive(ShapeType type, const Eigen::Vector3d& size) {
  Shape s;
  s.type = type;
  s.size = size;
  return s;
}

void appendPoints(const std::vector<coal::Vec3s>& points, std::size_t n, Shape& s) {
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) s.vertices.push_back(static_cast<float>(points[i][a]));
}

/// The shape of a collision geometry as the checker has it: a hull's vertices, a
/// primitive's dimensions, a mesh's triangles (an unknown shape: its bounding box).
Shape collisionShape(const coal::CollisionGeometry& g) {
  if (const auto* c = dynamic_cast<const coal::ConvexBase*>(&g)) {
    Shape s;
    s.type = ShapeType::ConvexHull;
    if (c->points) appendPoints(*c->points, c->num_points, s);
    return s;
  }
  if (const auto* b = dynamic_cast<const coal::Box*>(&g))
    return primitive(ShapeType::Box, 2 * b->halfSide);
  if (const auto* c = dynamic_cast<const coal::Cylinder*>(&g))
    return primitive(ShapeType::Cylinder, Eigen::Vector3d(c->radius, c->radius, 2 * c->halfLength));
  if (const auto* c = dynamic_cast<const coal::Capsule*>(&g))
    return primitive(ShapeType::Capsule, Eigen::Vector3d(c->radius, c->radius, 2 * c->halfLength));
  if (const auto* sp = dynamic_cast<const coal::Sphere*>(&g))
    return primitive(ShapeType::Sphere, Eigen::Vector3d::Constant(sp->radius));
  if (const auto* m = dynamic_cast<const coal::BVHModelBase*>(&g); m && m->vertices) {
    Shape s;
    s.type = ShapeType::Mesh;
    appendPoints(*m->vertices, m->num_vertices, s);
    for (unsigned i = 0; m->tri_indices && i < m->num_tris; ++i)
      for (unsigned k = 0; k < 3; ++k)
        s.triangles.push_back(static_cast<std::uint32_t>((*m->tri_indices)[i][k]));
    return s;
  }
  return primitive(ShapeType::Box,
                   2 * g.aabb_local.max_.cwiseAbs().cwiseMax(g.aabb_local.min_.cwiseAbs()));
}

std::size_t triangleCount(const std::vector<viewer::VisualGeometry>& visuals) {
  std::size_t n = 0;
  for (const auto& v : visuals)
    if (v.geometry.shape.type == ShapeType::Mesh) n += v.geometry.shape.triangles.size() / 3;
  return n;
}

/// Shares the triangle budget among the meshes in proportion to their sizes. A mesh's
/// simplification is read from `cache` when it holds that of the same mesh to the same
/// number of triangles (entries "simplified-mesh-KEY.bin"), and stored there otherwise.
void fitTriangleBudget(std::vector<viewer::VisualGeometry>& visuals, std::size_t budget,
                       const FileCache& cache) {
  const std::size_t total = triangleCount(visuals);
  if (total <= budget) return;
  const double ratio = static_cast<double>(budget) / static_cast<double>(total);
  for (auto& v : visuals) {
    Shape& s = v.geometry.shape;
    if (s.type != ShapeType::Mesh) continue;
    const auto target = std::max<std::size_t>(
        static_cast<std::size_t>(static_cast<double>(s.triangles.size() / 3) * ratio), 12);
    if (s.triangles.size() / 3 <= target) continue;
    std::string entry;
    if (!v.mesh_key.empty()) {
      Fnv1a h;
      h.add("nspg-simplified-mesh 1 meshoptimizer " + std::to_string(MESHOPTIMIZER_VERSION));
      h.add(v.mesh_key + " " + std::to_string(target));
      entry = "simplified-mesh-" + h.hex() + ".bin";
      Shape cached;
      if (const auto bytes = cache.read(entry); bytes && decodeMesh(*bytes, cached)) {
        s = std::move(cached);
        continue;
      }
    }
    s = simplifyMesh(s, target);
    if (!entry.empty()) cache.write(entry, encodeMesh(s));
  }
}

Eigen::Isometry3d toEigen(const pinocchio::SE3& M) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = M.rotation();
  T.translation() = M.translation();
  return T;
}

/// The steps of the timeline: every keyframe, and `substeps` − 1 interpolated steps after
/// each keyframe that the next one is connected to.
void buildSteps(const std::vector<SceneKeyframe>& keyframes, int substeps, RobotScene& scene) {
  const int n = static_cast<int>(keyframes.size());
  for (int k = 0; k < n; ++k) {
    scene.keyframe_steps.push_back(static_cast<int>(scene.steps.size()));
    const bool next = k + 1 < n && keyframes[static_cast<std::size_t>(k) + 1].connected;
    const int m = next ? std::max(substeps, 1) : 1;
    for (int j = 0; j < m; ++j) scene.steps.push_back({k, static_cast<double>(j) / m});
  }
}

}  // namespace

const char* toString(ShapeType type) {
  switch (type) {
    case ShapeType::Mesh:
      return "mesh";
    case ShapeType::ConvexHull:
      return "hull";
    case ShapeType::Box:
      return "box";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Capsule:
      return "capsule";
  }
  return "?";
}

RobotScene exportRobotScene(const RobotModel& robot, const std::vector<SceneKeyframe>& keyframes,
                            const SceneOptions& options) {
  const RobotModel::Impl& r = robot.impl();
  RobotScene scene;
  std::vector<int> frame_ids;
  for (const auto& f : options.frames) frame_ids.push_back(robot.frameId(f));
  scene.frames = options.frames;
  for (std::size_t k = 0; k < keyframes.size(); ++k)
    validateConfiguration(robot, keyframes[k].q, "keyframe " + std::to_string(k));
  // The meshes depend on the robot's files only: cached in the cache folder.
  const FileCache cache(defaultCacheDir());
  std::vector<VisualGeometry> visuals = loadVisualGeometry(r, scene.missing_meshes, cache);
  scene.visual_triangles_loaded = triangleCount(visuals);
  fitTriangleBudget(visuals, options.max_triangles, cache);
  scene.visual_triangles = triangleCount(visuals);
  for (const auto& v : visuals) scene.visual.push_back(v.geometry);
  for (const auto& go : r.geom.geometryObjects) {
    SceneGeometry g;
    g.name = go.name;
    g.link = r.model.frames[go.parentFrame].name;
    g.shape = collisionShape(*go.geometry);
    scene.collision.push_back(std::move(g));
  }

  buildSteps(keyframes, options.substeps, scene);
  RobotData data(robot);
  pinocchio::Data& d = data.impl().data;
  pinocchio::GeometryData& gd = data.impl().geom_data;
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  for (const SceneStep& step : scene.steps) {
    const Eigen::VectorXd& qa = keyframes[static_cast<std::size_t>(step.keyframe)].q;
    if (step.t == 0.0) {
      q = qa;
    } else {
      difference(robot, qa, keyframes[static_cast<std::size_t>(step.keyframe) + 1].q, v);
      integrate(robot, qa, v, step.t, q);
    }
    pinocchio::updateGeometryPlacements(r.model, d, r.geom, gd, q);
    pinocchio::updateFramePlacements(r.model, d);
    std::vector<Eigen::Isometry3d> vis, col, frames;
    for (const auto& vg : visuals)
      vis.push_back(toEigen(d.oMf[static_cast<std::size_t>(vg.frame_id)]) * vg.origin);
    for (const auto& M : gd.oMg) col.push_back(toEigen(M));
    for (const int f : frame_ids) frames.push_back(toEigen(d.oMf[static_cast<std::size_t>(f)]));
    scene.visual_placements.push_back(std::move(vis));
    scene.collision_placements.push_back(std::move(col));
    scene.frame_placements.push_back(std::move(frames));
    scene.com.push_back(centerOfMass(robot, data, q));
  }
  return scene;
}

}  // namespace nspg::viewer
