// The viewer's scene export: visual meshes counted and placed as Pinocchio places them, the
// collision shapes the checker uses, interpolated steps, a missing mesh reported (not
// thrown), mesh simplification within its budget, the environment, the file server's paths.

#include "nspg/io/point_cloud.hpp"
#include "nspg/viewer/scene_export.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/geometry.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "collision/collision_model_impl.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "nspg/viewer/static_server.hpp"
#include "test_support.hpp"
#include "util/file_cache.hpp"
#include "viewer/mesh_simplify.hpp"

namespace nspg::test {
namespace {

using viewer::exportRobotScene;
using viewer::SceneKeyframe;
using viewer::SceneOptions;
using viewer::ShapeType;

void expectNear(const Eigen::Isometry3d& a, const pinocchio::SE3& b, double tol = 1e-9) {
  EXPECT_LT((a.translation() - b.translation()).norm(), tol);
  EXPECT_LT((a.linear() - b.rotation()).norm(), tol);
}

std::vector<SceneKeyframe> centauroKeyframes() {
  const Robot& r = centauro();
  Eigen::VectorXd q1 = r.referencePosture("homing_balanced");
  q1.head<3>() << 0.4, -0.2, 0.1;
  return {{r.defaultPosture(), false}, {q1, true}};
}

TEST(SceneExport, VisualMeshesAreTheUrdfsAndPlacedAsPinocchioPlacesThem) {
  const Robot& robot = centauro();
  const auto keys = centauroKeyframes();
  SceneOptions options;
  options.frames = {"contact_1", "pelvis"};
  const auto scene = exportRobotScene(robot, keys, options);

  // Pinocchio's own reading of the URDF's visual geometry.
  const auto& m = pinocchioModel(robot);
  pinocchio::GeometryModel visual;
  pinocchio::urdf::buildGeom(m, robot.urdfPath(), pinocchio::VISUAL, visual, robot.packageDirs());
  ASSERT_EQ(scene.visual.size(), visual.ngeoms);
  int meshes = 0;
  EXPECT_TRUE(scene.missing_meshes.empty());
  for (std::size_t g = 0; g < visual.ngeoms; ++g) {
    EXPECT_EQ(scene.visual[g].name, visual.geometryObjects[g].name);
    EXPECT_EQ(scene.visual[g].link, m.frames[visual.geometryObjects[g].parentFrame].name);
    const bool mesh = visual.geometryObjects[g].geometry->getObjectType() == coal::OT_BVH;
    EXPECT_EQ(scene.visual[g].shape.type == ShapeType::Mesh, mesh) << scene.visual[g].name;
    EXPECT_EQ(scene.visual[g].shape.triangles.empty(), !mesh);
    meshes += mesh;
  }
  EXPECT_GT(meshes, 40);
  EXPECT_GT(scene.visual_triangles, 0u);
  EXPECT_LE(scene.visual_triangles, options.max_triangles);
  EXPECT_GE(scene.visual_triangles_loaded, scene.visual_triangles);

  // Two keyframes, connected: `substeps` steps from the first, then the second.
  ASSERT_EQ(scene.steps.size(), static_cast<std::size_t>(options.substeps) + 1);
  ASSERT_EQ(scene.keyframe_steps, (std::vector<int>{0, options.substeps}));
  ASSERT_EQ(scene.com.size(), scene.steps.size());

  pinocchio::Data d(m);
  pinocchio::GeometryData vd(visual), cd(CollisionModelAccess::impl(robot.collision()).geom);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const auto s = static_cast<std::size_t>(scene.keyframe_steps[k]);
    pinocchio::updateGeometryPlacements(m, d, visual, vd, keys[k].q);
    pinocchio::updateGeometryPlacements(m, d, CollisionModelAccess::impl(robot.collision()).geom,
                                        cd, keys[k].q);
    pinocchio::updateFramePlacements(m, d);
    for (std::size_t g = 0; g < visual.ngeoms; ++g)
      expectNear(scene.visual_placements[s][g], vd.oMg[g]);
    ASSERT_EQ(scene.collision_placements[s].size(), cd.oMg.size());
    for (std::size_t g = 0; g < cd.oMg.size(); ++g)
      expectNear(scene.collision_placements[s][g], cd.oMg[g]);
    expectNear(scene.frame_placements[s][0], d.oMf[m.getFrameId("contact_1")]);
    RobotData data(robot);
    EXPECT_LT((scene.com[s] - centerOfMass(robot, data, keys[k].q)).norm(), 1e-12);
  }
}

TEST(SceneExport, InterpolatedStepsFollowTheConfigurationManifold) {
  const Robot& robot = centauro();
  const auto keys = centauroKeyframes();
  SceneOptions options;
  options.substeps = 4;
  options.frames = {"pelvis"};
  const auto scene = exportRobotScene(robot, keys, options);
  ASSERT_EQ(scene.steps.size(), 5u);
  EXPECT_EQ(scene.steps[2].keyframe, 0);
  EXPECT_DOUBLE_EQ(scene.steps[2].t, 0.5);
  Eigen::VectorXd v, q;
  difference(robot, keys[0].q, keys[1].q, v);
  integrate(robot, keys[0].q, v, 0.5, q);
  RobotData data(robot);
  forwardKinematics(robot, data, q);
  const Eigen::Isometry3d T = framePlacement(robot, data, robot.frameId("pelvis"));
  EXPECT_LT((scene.frame_placements[2][0].translation() - T.translation()).norm(), 1e-9);
  EXPECT_LT((scene.frame_placements[2][0].linear() - T.linear()).norm(), 1e-9);
}

TEST(SceneExport, CollisionShapesAreTheCheckersHulls) {
  const Robot& robot = centauro();
  const auto scene = exportRobotScene(robot, {{robot.defaultPosture(), false}});
  ASSERT_EQ(static_cast<int>(scene.collision.size()), robot.collision().numGeometries());
  int hulls = 0;
  for (const auto& g : scene.collision) {
    if (g.shape.type != ShapeType::ConvexHull) continue;
    ++hulls;
    EXPECT_GE(g.shape.vertices.size(), 12u) << g.name;
    EXPECT_TRUE(g.shape.triangles.empty());
  }
  EXPECT_GT(hulls, 0);
  EXPECT_EQ(scene.steps.size(), 1u);  // one keyframe, nothing to interpolate
}

TEST(SceneExport, MissingVisualMeshIsReportedNotThrown) {
  TempDir dir;
  std::string urdf = readFile(dataDir() + "/nspg_test/urdf/walker.urdf");
  const std::string body = "<link name=\"body\">";
  ASSERT_NE(urdf.find(body), std::string::npos);
  urdf.replace(
      urdf.find(body), body.size(),
      body +
          "<visual><geometry><mesh filename=\"package://nspg_test/meshes/cube.stl\" "
          "scale=\"0.4 0.3 0.2\"/></geometry><material name=\"red\"><color rgba=\"1 0 0 "
          "1\"/></material></visual>"
          "<visual><origin xyz=\"0 0 0.2\"/><geometry><mesh "
          "filename=\"package://nspg_test/meshes/gone.stl\"/></geometry></visual>"
          "<visual><geometry><cylinder radius=\"0.1\" length=\"0.3\"/></geometry></visual>");
  RobotSource source = walkerSource();
  source.urdf = dir.write("walker_visual.urdf", urdf);
  const Robot robot(source);
  viewer::RobotScene scene;
  ASSERT_NO_THROW(scene = exportRobotScene(robot, {{robot.defaultPosture(), false}}));
  ASSERT_EQ(scene.visual.size(), 3u);
  EXPECT_EQ(scene.visual[0].name, "body_0");
  EXPECT_EQ(scene.visual[0].shape.type, ShapeType::Mesh);
  EXPECT_FALSE(scene.visual[0].missing);
  EXPECT_EQ(scene.visual[0].color, Eigen::Vector4d(1, 0, 0, 1));
  // cube.stl is a unit cube scaled to 0.4 x 0.3 x 0.2: the scale is applied.
  float max_x = 0;
  for (std::size_t i = 0; i < scene.visual[0].shape.vertices.size(); i += 3)
    max_x = std::max(max_x, std::abs(scene.visual[0].shape.vertices[i]));
  EXPECT_NEAR(max_x, 0.2, 1e-6);
  EXPECT_TRUE(scene.visual[1].missing);
  EXPECT_EQ(scene.visual[1].shape.type, ShapeType::Box);
  EXPECT_EQ(scene.visual[1].uri, "package://nspg_test/meshes/gone.stl");
  EXPECT_EQ(scene.visual[2].shape.type, ShapeType::Cylinder);
  EXPECT_DOUBLE_EQ(scene.visual[2].shape.size.z(), 0.3);
  ASSERT_EQ(scene.missing_meshes.size(), 1u);
  EXPECT_EQ(scene.missing_meshes[0].link, "body");
  EXPECT_EQ(scene.missing_meshes[0].uri, "package://nspg_test/meshes/gone.stl");
  ASSERT_FALSE(scene.missing_meshes[0].tried.empty());
  EXPECT_NE(scene.missing_meshes[0].tried[0].find("gone.stl"), std::string::npos);
  // The placeholder hangs where the mesh would: 0.2 m above the body.
  RobotData data(robot);
  forwardKinematics(robot, data, robot.defaultPosture());
  const Eigen::Isometry3d body_T = framePlacement(robot, data, robot.frameId("body"));
  EXPECT_LT(
      (scene.visual_placements[0][1].translation() - body_T * Eigen::Vector3d(0, 0, 0.2)).norm(),
      1e-12);
}

TEST(SceneExport, SimplificationKeepsWithinTheBudget) {
  const Robot& robot = centauro();
  SceneOptions options;
  options.max_triangles = 20000;
  const auto scene = exportRobotScene(robot, {{robot.defaultPosture(), false}}, options);
  EXPECT_GT(scene.visual_triangles_loaded, 100000u);
  // Each mesh keeps at most its share (at least 12 triangles): near the budget.
  EXPECT_LE(scene.visual_triangles, options.max_triangles + 12 * scene.visual.size());
  EXPECT_GT(scene.visual_triangles, options.max_triangles / 4);
  for (const auto& g : scene.visual)
    for (const std::uint32_t i : g.shape.triangles) ASSERT_LT(3 * i + 2, g.shape.vertices.size());
}

/// A UV sphere of radius `r` as an STL file has it: every triangle with its own 3 vertices.
viewer::Shape sphereSoup(float r, int rings, int segments) {
  viewer::Shape s;
  s.type = ShapeType::Mesh;
  const auto point = [&](int i, int j) {
    const double theta = M_PI * i / rings, phi = 2 * M_PI * j / segments;
    return Eigen::Vector3f(static_cast<float>(r * std::sin(theta) * std::cos(phi)),
                           static_cast<float>(r * std::sin(theta) * std::sin(phi)),
                           static_cast<float>(r * std::cos(theta)));
  };
  const auto triangle = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                            const Eigen::Vector3f& c) {
    for (const auto* p : {&a, &b, &c}) {
      s.triangles.push_back(static_cast<std::uint32_t>(s.vertices.size() / 3));
      s.vertices.insert(s.vertices.end(), {p->x(), p->y(), p->z()});
    }
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) triangle(point(i, j), point(i + 1, j), point(i, j + 1));
      if (i + 1 < rings) triangle(point(i, j + 1), point(i + 1, j), point(i + 1, j + 1));
    }
  return s;
}

Eigen::AlignedBox3f boundingBox(const viewer::Shape& s) {
  Eigen::AlignedBox3f box;
  for (std::size_t i = 0; i + 2 < s.vertices.size(); i += 3)
    box.extend(Eigen::Vector3f(s.vertices[i], s.vertices[i + 1], s.vertices[i + 2]));
  return box;
}

TEST(SceneExport, SimplifiedMeshKeepsItsBudgetAndShape) {
  const viewer::Shape sphere = sphereSoup(0.25f, 64, 128);
  ASSERT_EQ(sphere.triangles.size() / 3, 2u * 64 * 128 - 2 * 128);
  for (const std::size_t budget : {4000u, 800u, 100u}) {
    const viewer::Shape s = viewer::simplifyMesh(sphere, budget);
    EXPECT_EQ(s.type, ShapeType::Mesh);
    EXPECT_LE(s.triangles.size() / 3, budget);
    EXPECT_GE(s.triangles.size() / 3, budget / 2) << "far below the budget";
    // The welded vertices are shared (an STL soup has 3 per triangle); none unused.
    EXPECT_LT(s.vertices.size() / 3, s.triangles.size()) << budget;
    std::vector<bool> used(s.vertices.size() / 3, false);
    for (const std::uint32_t i : s.triangles) {
      ASSERT_LT(i, used.size());
      used[i] = true;
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << budget;
    // Vertices are kept from the mesh: all on the sphere; the bounding box within 5 %.
    for (std::size_t i = 0; i + 2 < s.vertices.size(); i += 3)
      EXPECT_NEAR(Eigen::Vector3f(s.vertices[i], s.vertices[i + 1], s.vertices[i + 2]).norm(),
                  0.25f, 1e-5f);
    const auto a = boundingBox(sphere), b = boundingBox(s);
    EXPECT_LT((a.min() - b.min()).cwiseAbs().maxCoeff(), 0.05f * 0.5f) << budget;
    EXPECT_LT((a.max() - b.max()).cwiseAbs().maxCoeff(), 0.05f * 0.5f) << budget;
    EXPECT_EQ(viewer::simplifyMesh(sphere, budget).triangles, s.triangles);  // deterministic
  }
  // A mesh within its budget is kept as it is.
  const viewer::Shape same = viewer::simplifyMesh(sphere, sphere.triangles.size() / 3);
  EXPECT_EQ(same.vertices, sphere.vertices);
  EXPECT_EQ(same.triangles, sphere.triangles);
}

/// Sets NSPG_CACHE_DIR for a scope (the scene export uses the default cache folder).
class CacheDirScope {
 public:
  explicit CacheDirScope(const std::string& dir) {
    if (const char* d = std::getenv("NSPG_CACHE_DIR")) old_ = d;
    ::setenv("NSPG_CACHE_DIR", dir.c_str(), 1);
  }
  ~CacheDirScope() { ::setenv("NSPG_CACHE_DIR", old_.c_str(), 1); }

 private:
  std::string old_;
};

std::vector<std::string> entriesNamed(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().filename().string().rfind(prefix, 0) == 0) out.push_back(f.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void expectSameVisuals(const viewer::RobotScene& a, const viewer::RobotScene& b) {
  EXPECT_EQ(a.visual_triangles_loaded, b.visual_triangles_loaded);
  EXPECT_EQ(a.visual_triangles, b.visual_triangles);
  ASSERT_EQ(a.visual.size(), b.visual.size());
  for (std::size_t i = 0; i < a.visual.size(); ++i) {
    EXPECT_EQ(a.visual[i].shape.vertices, b.visual[i].shape.vertices) << a.visual[i].name;
    EXPECT_EQ(a.visual[i].shape.triangles, b.visual[i].shape.triangles) << a.visual[i].name;
  }
}

TEST(SceneExport, CachedMeshesAreTheComputedOnes) {
  TempDir tmp;
  const std::string dir = tmp.path() + "/cache";
  const CacheDirScope scope(dir);
  const Robot& robot = centauro();
  SceneOptions options;
  options.max_triangles = 20000;
  const std::vector<SceneKeyframe> keys = {{robot.defaultPosture(), false}};
  const auto cold = exportRobotScene(robot, keys, options);
  const auto loaded = entriesNamed(dir, "visual-mesh-");
  const auto simplified = entriesNamed(dir, "simplified-mesh-");
  EXPECT_GT(loaded.size(), 20u);
  EXPECT_GT(simplified.size(), 20u);
  const auto warm = exportRobotScene(robot, keys, options);
  expectSameVisuals(cold, warm);
  // Damaged entries (cut short, or valid cache files that are not meshes) are computed again.
  for (const auto& e : {loaded[0], simplified[0]}) {
    const std::string bytes = readFile(e);
    std::ofstream(e, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 3);
  }
  for (const auto& e : {loaded[1], simplified[1]})
    ASSERT_TRUE(FileCache(dir).write(std::filesystem::path(e).filename().string(), "no mesh"));
  expectSameVisuals(cold, exportRobotScene(robot, keys, options));
  for (const auto& e : {loaded[0], loaded[1], simplified[0], simplified[1]})
    EXPECT_GT(FileCache(dir).read(std::filesystem::path(e).filename().string()).value_or("").size(),
              100u)
        << e;
  // Another budget: other simplifications, the same loaded meshes.
  options.max_triangles = 30000;
  const auto other = exportRobotScene(robot, keys, options);
  EXPECT_LE(other.visual_triangles, options.max_triangles);
  EXPECT_EQ(entriesNamed(dir, "visual-mesh-"), loaded);
  EXPECT_GT(entriesNamed(dir, "simplified-mesh-").size(), simplified.size());
  // A folder that can't be written: the same scene, one warning.
  const std::string blocked = tmp.write("a-file", "x") + "/cache";
  const CacheDirScope no_cache(blocked);
  options.max_triangles = 20000;
  testing::internal::CaptureStderr();
  const auto uncached = exportRobotScene(robot, keys, options);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: cache folder " + blocked), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), err.rfind("warning")) << err;
  expectSameVisuals(cold, uncached);
}

TEST(SceneExport, UnknownFrameAndWrongSizeAreErrors) {
  const Robot& robot = centauro();
  SceneOptions options;
  options.frames = {"no_such_frame"};
  expectError(
      [&] {
        exportRobotScene(robot, {{robot.defaultPosture(), false}}, options);
      },
      {"no_such_frame"});
  expectError(
      [&] {
        exportRobotScene(robot, {{Eigen::VectorXd::Zero(3), false}});
      },
      {"keyframe 0"});
}

TEST(SceneExport, EnvironmentObstaclesAndThinnedCloud) {
  TempDir dir;
  std::string xyz;
  for (int i = 0; i < 1000; ++i)
    xyz += std::to_string(0.01 * i) + " 0.5 " + std::to_string(0.001 * i) + "\n";
  Environment env;
  Obstacle box;
  box.name = "box";
  box.size = {1, 2, 3};
  box.pose.translation() << 1, 0, 0.5;
  env.add(box);
  Obstacle floor;
  floor.name = "floor";
  floor.type = ObstacleType::HalfSpace;
  env.add(floor);
  Obstacle cloud;
  cloud.name = "cloud";
  cloud.type = ObstacleType::PointCloud;
  cloud.file = dir.write("cloud.xyz", xyz);
  cloud.resolution = 0.02;
  env.add(withPointCloud(cloud));
  const auto scene = viewer::exportEnvironmentScene(env, 300);
  ASSERT_EQ(scene.size(), 3u);
  EXPECT_EQ(scene[0].type, ObstacleType::Box);
  EXPECT_EQ(scene[0].size, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(scene[0].pose.translation(), Eigen::Vector3d(1, 0, 0.5));
  EXPECT_EQ(scene[1].type, ObstacleType::HalfSpace);
  EXPECT_EQ(scene[2].total_points, 1000u);
  EXPECT_LE(scene[2].points.size() / 3, 300u);
  EXPECT_GE(scene[2].points.size() / 3, 200u);
  for (std::size_t i = 1; i < scene[2].points.size(); i += 3)
    EXPECT_FLOAT_EQ(scene[2].points[i], 0.5f);
}

TEST(StaticServer, RequestPathsStayInsideTheFolder) {
  TempDir dir;
  dir.write("index.html", "x");
  dir.write("sub/a.js", "y");
  const std::string root = std::filesystem::canonical(dir.path()).string();
  EXPECT_EQ(viewer::resolveRequestPath(root, "/"), root + "/index.html");
  EXPECT_EQ(viewer::resolveRequestPath(root, "/index.html?x=1"), root + "/index.html");
  EXPECT_EQ(viewer::resolveRequestPath(root, "/sub/a.js"), root + "/sub/a.js");
  EXPECT_EQ(viewer::resolveRequestPath(root, "/sub%2Fa.js"), root + "/sub/a.js");
  for (const char* bad : {"/../etc/passwd", "/sub/../../x", "/%2e%2e/x", "/%2E%2E%2Fx", "x",
                          "/a%00b", "/%zz", "/sub\\..\\x"})
    EXPECT_EQ(viewer::resolveRequestPath(root, bad), "") << bad;
}

}  // namespace
}  // namespace nspg::test
