#include "nspg/viewer/scene_export.hpp"

#include <meshoptimizer.h>

#include <algorithm>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "util/file_cache.hpp"
#include "util/hash.hpp"
#include "viewer/mesh_simplify.hpp"
#include "viewer/visual_geometry.hpp"

namespace nspg::viewer {
namespace {

/// The shape of a collision geometry as the checker has it: a hull's vertices, a
/// primitive's dimensions, a mesh's triangles (an unknown shape: its bounding box).
Shape collisionShape(const CollisionShape& c) {
  using Type = CollisionShape::Type;
  Shape s;
  switch (c.type) {
    case Type::Convex:
      s.type = ShapeType::ConvexHull;
      break;
    case Type::Box:
      s.type = ShapeType::Box;
      break;
    case Type::Cylinder:
      s.type = ShapeType::Cylinder;
      break;
    case Type::Capsule:
      s.type = ShapeType::Capsule;
      break;
    case Type::Sphere:
      s.type = ShapeType::Sphere;
      break;
    case Type::Mesh:
      s.type = ShapeType::Mesh;
      break;
  }
  if (c.type == Type::Convex || c.type == Type::Mesh) {
    for (const auto& v : c.vertices)
      for (int a = 0; a < 3; ++a) s.vertices.push_back(static_cast<float>(v[a]));
    for (const auto& t : c.triangles)
      for (int k = 0; k < 3; ++k) s.triangles.push_back(static_cast<std::uint32_t>(t[k]));
  } else {
    s.size = c.size;
  }
  return s;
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

RobotScene exportRobotScene(const Robot& robot, const std::vector<SceneKeyframe>& keyframes,
                            const SceneOptions& options) {
  RobotScene scene;
  std::vector<int> frame_ids;
  for (const auto& f : options.frames) frame_ids.push_back(robot.frameId(f));
  scene.frames = options.frames;
  for (std::size_t k = 0; k < keyframes.size(); ++k)
    validateConfiguration(robot, keyframes[k].q, "keyframe " + std::to_string(k));
  // The meshes depend on the robot's files only: cached in the cache folder.
  const FileCache cache(defaultCacheDir());
  std::vector<VisualGeometry> visuals = loadVisualGeometry(robot, scene.missing_meshes, cache);
  scene.visual_triangles_loaded = triangleCount(visuals);
  fitTriangleBudget(visuals, options.max_triangles, cache);
  scene.visual_triangles = triangleCount(visuals);
  for (const auto& v : visuals) scene.visual.push_back(v.geometry);
  for (const auto& c : robot.collision().shapes()) {
    SceneGeometry g;
    g.name = c.name;
    g.link = c.link;
    g.shape = collisionShape(c);
    scene.collision.push_back(std::move(g));
  }

  buildSteps(keyframes, options.substeps, scene);
  RobotData data(robot);
  const pinocchio::Data& d = pinocchioData(data);
  Eigen::VectorXd q(robot.nq()), v(robot.nv());
  for (const SceneStep& step : scene.steps) {
    const Eigen::VectorXd& qa = keyframes[static_cast<std::size_t>(step.keyframe)].q;
    if (step.t == 0.0) {
      q = qa;
    } else {
      difference(robot, qa, keyframes[static_cast<std::size_t>(step.keyframe) + 1].q, v);
      integrate(robot, qa, v, step.t, q);
    }
    forwardKinematics(robot, data, q);
    std::vector<Eigen::Isometry3d> vis, col, frames;
    for (const auto& vg : visuals)
      vis.push_back(toEigen(d.oMf[static_cast<std::size_t>(vg.frame_id)]) * vg.origin);
    col = robot.collision().placements(robot, data);
    for (const int f : frame_ids) frames.push_back(toEigen(d.oMf[static_cast<std::size_t>(f)]));
    scene.visual_placements.push_back(std::move(vis));
    scene.collision_placements.push_back(std::move(col));
    scene.frame_placements.push_back(std::move(frames));
    scene.com.push_back(centerOfMass(robot, data, q));
  }
  return scene;
}

}  // namespace nspg::viewer
