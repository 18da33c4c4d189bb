// The collision geometry per link: the rule (hull for a convex mesh, a convex decomposition
// for a concave one), the override, the cache, the reports; the self-collision matrix decided
// on the meshes.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <coal/collision.h>

#include <pinocchio/algorithm/geometry.hpp>

#include "collision/collision_model_impl.hpp"
#include "nspg/collision/self_collision.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/robot/kinematics.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

/// An OBJ of axis-aligned boxes (each [lo, hi]), one closed mesh.
std::string boxesObj(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& boxes) {
  std::ostringstream o;
  int base = 1;
  for (const auto& [lo, hi] : boxes) {
    for (int k = 0; k < 8; ++k)
      o << "v " << (k & 1 ? hi.x() : lo.x()) << " " << (k & 2 ? hi.y() : lo.y()) << " "
        << (k & 4 ? hi.z() : lo.z()) << "\n";
    // Outward-facing triangles of the cube with corners base..base+7 (bit 0: x, 1: y, 2: z).
    const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                          {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    for (const auto& t : f)
      o << "f " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    base += 8;
  }
  return o.str();
}

using Box = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

/// A U of three boxes, 0.3 m wide, opening upwards (its hull has ~3x its volume).
std::vector<Box> uShape() {
  // The bottom is narrower in y, so that no corner of one box is a corner of another (welded,
  // they would make edges of four triangles: not closed).
  return {{{-0.15, -0.05, 0.0}, {-0.10, 0.05, 0.3}},
          {{0.10, -0.05, 0.0}, {0.15, 0.05, 0.3}},
          {{-0.10, -0.04, 0.0}, {0.10, 0.04, 0.05}}};
}

/// A robot: a base carrying `base.obj`, and a rod on a revolute joint whose link sits
/// inside the U (between its arms) at q = 0, touching neither arm.
struct TestRobot {
  test::TempDir dir;
  RobotSource source;
  explicit TestRobot(const std::vector<Box>& base_shape, bool with_srdf = true) {
    dir.write("mesh_files/base.obj", boxesObj(base_shape));
    dir.write("mesh_files/rod.obj", boxesObj({{{-0.02, -0.02, -0.05}, {0.02, 0.02, 0.05}}}));
    dir.write("mesh_files/flat.obj",
              "v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\nv 0.1 0.1 0\nf 1 2 3\nf 2 4 3\n");
    std::string urdf = R"(<robot name="u">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="meshes/base.obj"/></geometry></collision></link>
  <link name="arm"><inertial><mass value="0.5"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 0.5"/><geometry><box size="0.05 0.05 0.05"/></geometry></collision></link>
  <link name="rod"><inertial><mass value="0.2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="meshes/rod.obj"/></geometry></collision></link>
  <link name="plate"><inertial><mass value="0.1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><mesh filename="meshes/flat.obj"/></geometry></collision></link>
  <link name="sensor"><inertial><mass value="0.05"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j_arm" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.6"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j_rod" type="revolute"><parent link="arm"/><child link="rod"/><origin xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/><limit lower="-0.1" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="j_plate" type="fixed"><parent link="arm"/><child link="plate"/><origin xyz="0 0 0.6"/></joint>
  <joint name="j_sensor" type="fixed"><parent link="base"/><child link="sensor"/></joint>
</robot>)";
    for (std::size_t at; (at = urdf.find("\"meshes/")) != std::string::npos;)
      urdf.replace(at, 8, "\"" + dir.path() + "/mesh_files/");
    source.urdf = dir.write("u.urdf", urdf);
    if (with_srdf)
      source.srdf = dir.write("u.srdf", R"(<robot name="u">
  <group_state name="stand" group="all"><joint name="j_arm" value="0"/><joint name="j_rod" value="0"/></group_state>
</robot>)");
  }
};

CollisionModelOptions options(const std::string& cache_dir) {
  CollisionModelOptions o;
  o.self_collision.cache_dir = cache_dir;
  o.self_collision.samples = 50;
  return o;
}

const CollisionGeometryInfo& infoOf(const Robot& m, const std::string& link) {
  for (const auto& g : m.collision().geometryInfo())
    if (g.link == link) return g;
  throw std::runtime_error("no geometry for " + link);
}

bool hasWarning(const Robot& m, const std::vector<std::string>& words) {
  for (const auto& w : m.warnings())
    if (std::all_of(words.begin(), words.end(),
                    [&](const std::string& x) { return w.find(x) != std::string::npos; }))
      return true;
  return false;
}

TEST(CollisionGeometry, RuleTakesTheHullOfAConvexMeshAndDecomposesAConcaveOne) {
  TestRobot u(uShape());
  test::TempDir cache;
  const Robot m(u.source, options(cache.path()));
  const auto& base = infoOf(m, "base");
  EXPECT_EQ(base.kind, CollisionGeometryKind::Decomposition) << base.reason;
  EXPECT_GE(base.parts, 3);
  EXPECT_NEAR(base.mesh_volume, 2 * 0.05 * 0.1 * 0.3 + 0.2 * 0.08 * 0.05, 1e-9);
  EXPECT_NEAR(base.hull_volume, 0.3 * 0.1 * 0.3, 1e-9);
  EXPECT_NE(base.reason.find("volume"), std::string::npos) << base.reason;
  const auto& rod = infoOf(m, "rod");
  EXPECT_EQ(rod.kind, CollisionGeometryKind::Hull) << rod.reason;
  EXPECT_NEAR(rod.hull_volume / rod.mesh_volume, 1.0, 1e-9);
  EXPECT_EQ(infoOf(m, "arm").kind, CollisionGeometryKind::Primitive);
  // Each part is its own convex object on the link.
  int base_objects = 0;
  for (std::size_t g = 0; g < CollisionModelAccess::impl(m.collision()).geom.geometryObjects.size();
       ++g)
    if (m.collision().links()[static_cast<std::size_t>(
            CollisionModelAccess::impl(m.collision()).geom_link[g])] == "base") {
      ++base_objects;
      EXPECT_TRUE(dynamic_cast<const coal::ConvexBase*>(
          CollisionModelAccess::impl(m.collision()).geom.geometryObjects[g].geometry.get()));
    }
  EXPECT_EQ(base_objects, base.parts);
  // The rod between the U's arms: free with the decomposition (its hull would swallow it).
  RobotData d(m);
  EXPECT_TRUE(isSelfCollisionFree(m, d, m.defaultPosture()));
  EXPECT_TRUE(m.collision().referencePostureCollisions().empty());
}

TEST(CollisionGeometry, OverrideIsHonoured) {
  TestRobot u(uShape());
  test::TempDir cache;
  u.source.collision["base"] = CollisionGeometryKind::Hull;
  u.source.collision["rod"] = CollisionGeometryKind::Mesh;
  const Robot m(u.source, options(cache.path()));
  EXPECT_EQ(infoOf(m, "base").kind, CollisionGeometryKind::Hull);
  EXPECT_NE(infoOf(m, "base").reason.find("override"), std::string::npos);
  EXPECT_EQ(infoOf(m, "rod").kind, CollisionGeometryKind::Mesh);
  // The hull of the U swallows the rod: the reference posture collides, in a checked pair
  // (the meshes are apart, so the matrix keeps it), and the warning says what to write.
  ASSERT_EQ(m.collision().referencePostureCollisions().size(), 1u);
  const auto& c = m.collision().referencePostureCollisions()[0];
  EXPECT_EQ(c.posture, "stand");
  EXPECT_TRUE(c.checked);
  EXPECT_FALSE(c.meshes_collide);
  EXPECT_TRUE(hasWarning(m, {"stand", "base", "rod", "collision: {"}));
  RobotData d(m);
  EXPECT_FALSE(isSelfCollisionFree(m, d, m.defaultPosture()));

  RobotSource bad = u.source;
  bad.collision = {{"no_such_link", CollisionGeometryKind::Hull}};
  test::expectError([&] { Robot(bad, options(cache.path())); }, {"no_such_link", "link"});
}

TEST(CollisionGeometry, ReferencePostureRuleDecomposesAHullThatSwallowsANeighbour) {
  // A U only 1.8x its volume: the volume rule keeps its hull, which swallows the rod.
  TestRobot u({{{-0.15, -0.05, 0.0}, {-0.06, 0.05, 0.3}},
               {{0.06, -0.05, 0.0}, {0.15, 0.05, 0.3}},
               {{-0.06, -0.04, 0.0}, {0.06, 0.04, 0.1}}});
  test::TempDir cache;
  const Robot m(u.source, options(cache.path()));
  const auto& base = infoOf(m, "base");
  EXPECT_LT(base.hull_volume / base.mesh_volume, 2.0);
  EXPECT_EQ(base.kind, CollisionGeometryKind::Decomposition) << base.reason;
  EXPECT_NE(base.reason.find("rod"), std::string::npos) << base.reason;
  RobotData d(m);
  EXPECT_TRUE(isSelfCollisionFree(m, d, m.defaultPosture()));
}

TEST(CollisionGeometry, WarningsNameTheLink) {
  TestRobot u(uShape());
  test::TempDir cache;
  const Robot m(u.source, options(cache.path()));
  EXPECT_TRUE(hasWarning(m, {"plate", "flat"}));
  EXPECT_EQ(infoOf(m, "plate").kind, CollisionGeometryKind::Mesh);
  EXPECT_TRUE(hasWarning(m, {"sensor", "no collision geometry"}));
}

TEST(CollisionGeometry, ColdAndWarmCacheGiveTheSameGeometry) {
  TestRobot u(uShape());
  test::TempDir cache;
  const Robot cold(u.source, options(cache.path()));
  std::size_t entries = 0;
  for (const auto& f : std::filesystem::directory_iterator(cache.path()))
    entries += f.path().filename().string().rfind("decomposition-", 0) == 0;
  EXPECT_EQ(entries, 1u);
  const Robot warm(u.source, options(cache.path()));
  const auto& a = CollisionModelAccess::impl(cold.collision()).geom.geometryObjects;
  const auto& b = CollisionModelAccess::impl(warm.collision()).geom.geometryObjects;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_TRUE(*a[i].geometry == *b[i].geometry) << a[i].name;
  }
  EXPECT_EQ(warm.collision().disabledPairsSource(), "cache");
  for (std::size_t i = 0; i < cold.collision().geometryInfo().size(); ++i) {
    EXPECT_EQ(cold.collision().geometryInfo()[i].kind, warm.collision().geometryInfo()[i].kind);
    EXPECT_EQ(cold.collision().geometryInfo()[i].parts, warm.collision().geometryInfo()[i].parts);
  }
}

TEST(CollisionGeometry, HyqStandsFreeOnceItsTrunkIsDecomposed) {
  // HyQ's trunk mesh is concave: its exact hull swallows the four upper legs, so the SRDF's
  // own standing postures were in self-collision. The reference-posture rule decomposes it.
  const Robot m(robotSource("hyq"));
  EXPECT_EQ(infoOf(m, "trunk").kind, CollisionGeometryKind::Decomposition)
      << infoOf(m, "trunk").reason;
  RobotData d(m);
  ASSERT_FALSE(m.referencePostures().empty());
  for (const auto& p : m.referencePostures()) {
    const auto c = selfCollisions(m, d, p.q);
    EXPECT_TRUE(c.empty()) << p.name << ": " << (c.empty() ? "" : c[0].first + "-" + c[0].second);
  }
  for (const auto& c : m.collision().referencePostureCollisions())
    EXPECT_FALSE(c.checked) << c.posture;
  // With the trunk's hull (an override), the standing posture collides, the pairs reported.
  RobotSource hull = robotSource("hyq");
  hull.collision["trunk"] = CollisionGeometryKind::Hull;
  const Robot h(hull);
  RobotData dh(h);
  EXPECT_FALSE(isSelfCollisionFree(h, dh, h.referencePosture("standing")));
  EXPECT_TRUE(hasWarning(h, {"standing", "trunk", "upperleg", "collision: {"}));
}

TEST(CollisionGeometry, ProblemFilesTakeACollisionMapping) {
  test::TempDir tmp;
  const std::string stance =
      "stance:\n  - frame: left_sole_link\n    type: point\n    position: [0, 0.1, 0]\n"
      "    quaternion: [0, 0, 0, 1]\n    friction: 0.8\n";
  const auto p = readProblemFile(
      tmp.write("a.yaml",
                "robot:\n  name: talos\n  collision: {torso_2_link: mesh, base_link: hull}\n"
                "q: half_sitting\n" +
                    stance));
  EXPECT_EQ(p.robot.urdf, robotSource("talos").urdf);
  ASSERT_EQ(p.robot.collision.size(), 2u);
  EXPECT_EQ(p.robot.collision.at("torso_2_link"), CollisionGeometryKind::Mesh);
  EXPECT_EQ(p.robot.collision.at("base_link"), CollisionGeometryKind::Hull);
  test::expectError(
      [&] {
        readProblemFile(tmp.write("b.yaml",
                                  "robot:\n  name: talos\n  collision: {torso_2_link: convex}\n"
                                  "q: half_sitting\n" +
                                      stance));
      },
      {"b.yaml:3", "collision", "convex", "hull, decomposition or mesh"});
}

/// No pair is disabled ("default" or "always") that the meshes show apart at the reference
/// posture and colliding in some sampled posture.
void expectNoWronglyDisabledPair(const Robot& m, int samples) {
  const CollisionModel::Impl view = meshView(CollisionModelAccess::impl(m.collision()));
  RobotData d(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < samples; ++i) qs.push_back(randomConfiguration(m, [&] { return u(rng); }));
  pinocchio::Data data(view.model());
  pinocchio::GeometryData gd(view.geom);
  auto meshesCollide = [&](const Eigen::VectorXd& q, const std::string& a, const std::string& b) {
    pinocchio::updateGeometryPlacements(view.model(), data, view.geom, gd, q);
    for (std::size_t i = 0; i < view.geom.geometryObjects.size(); ++i)
      for (std::size_t j = 0; j < view.geom.geometryObjects.size(); ++j) {
        if (view.collision_links[static_cast<std::size_t>(view.geom_link[i])] != a ||
            view.collision_links[static_cast<std::size_t>(view.geom_link[j])] != b)
          continue;
        coal::CollisionRequest req;
        coal::CollisionResult res;
        const coal::Transform3s ta(gd.oMg[i].rotation(), gd.oMg[i].translation());
        const coal::Transform3s tb(gd.oMg[j].rotation(), gd.oMg[j].translation());
        if (coal::collide(view.geom.geometryObjects[i].geometry.get(), ta,
                          view.geom.geometryObjects[j].geometry.get(), tb, req, res))
          return true;
      }
    return false;
  };
  int checked = 0;
  for (const auto& p : m.collision().disabledPairs()) {
    if (p.reason != "default" && p.reason != "always") continue;
    ++checked;
    if (meshesCollide(m.defaultPosture(), p.links.first, p.links.second)) continue;
    const bool somewhere = std::any_of(qs.begin(), qs.end(), [&](const Eigen::VectorXd& q) {
      return meshesCollide(q, p.links.first, p.links.second);
    });
    EXPECT_FALSE(somewhere) << p.links.first << " / " << p.links.second << " (" << p.reason
                            << "): apart at the reference, colliding in a sample";
  }
  std::cout << m.name() << ": " << checked << " default/always pairs verified\n";
}

TEST(SelfCollisionMatrixOnMeshes, NoPairDisabledThatTheMeshesShowApart) {
  // iCub's SRDF disables no pairs (the matrix is computed); Talos's SRDF is read without its
  // disable_collisions, so that the matrix is computed for it too.
  test::TempDir tmp;
  RobotSource talos = robotSource("talos");
  std::ifstream in(talos.srdf);
  std::ostringstream kept;
  for (std::string line; std::getline(in, line);)
    if (line.find("disable_collisions") == std::string::npos) kept << line << "\n";
  talos.srdf = tmp.write("talos_no_pairs.srdf", kept.str());
  // The matrix's "always" rule from 50 samples, checked against 150 others: the matrix on
  // meshes (Coal's BVH test per pair and sample) is this test's cold cost, ~4 min at 150
  // samples on this 2-core machine, ~1/3 of that at 50 (docs/testing.md); warm, ~1 s.
  for (const auto& source : {robotSource("icub"), talos}) {
    CollisionModelOptions o;
    o.self_collision.samples = 50;
    const Robot m(source, o);
    EXPECT_NE(m.collision().disabledPairsSource(), "srdf") << source.name;
    expectNoWronglyDisabledPair(m, 150);
    if (source.name != "icub") continue;
    // iCub's pelvis and chest: their hulls overlap at half_sitting, their meshes don't (and
    // collide in other postures): the pair stays checked, and half_sitting is free in the
    // checks' geometry.
    const auto& pairs = m.collision().pairs();
    EXPECT_NE(std::find(pairs.begin(), pairs.end(), LinkPair{"root_link", "chest"}), pairs.end());
    RobotData d(m);
    const auto c = selfCollisions(m, d, m.defaultPosture());
    EXPECT_TRUE(c.empty()) << c[0].first << "-" << c[0].second;
    for (const auto& pc : m.collision().referencePostureCollisions()) EXPECT_FALSE(pc.checked);
  }
}

}  // namespace
}  // namespace nspg
