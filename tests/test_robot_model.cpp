// Robot on real robots (CENTAURO, Talos, COMAN+) and on the small test robot.

#include <coal/shape/geometric_shapes.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <typeinfo>

#include "collision/collision_model_impl.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "test_support.hpp"
#include "util/file_cache.hpp"

namespace nspg {
namespace {

using test::centauro;
using test::talos;

const Chain* findChain(const Robot& m, const std::string& name) {
  for (const auto& c : m.chains())
    if (c.name == name) return &c;
  return nullptr;
}

/// Σ of the <mass value> of every link: the URDF's own total.
double urdfMass(const std::string& path) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(path.c_str()), tinyxml2::XML_SUCCESS);
  double total = 0;
  for (auto* l = doc.FirstChildElement("robot")->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    if (auto* in = l->FirstChildElement("inertial"))
      if (auto* m = in->FirstChildElement("mass")) total += m->DoubleAttribute("value");
  return total;
}

TEST(Centauro, SizesRootAndJointNames) {
  const auto& m = centauro();
  EXPECT_EQ(m.rootJoint(), RootJoint::FreeFlyer);
  EXPECT_EQ(m.rootLink(), "pelvis");
  ASSERT_FALSE(m.jointNames().empty());
  EXPECT_EQ(m.jointNames().front(), "root_joint");
  // 39 revolute joints, the wheels included (one q entry each: nq unchanged), + free-flyer.
  EXPECT_EQ(m.nv(), 6 + 39);
  EXPECT_EQ(m.nq(), 7 + 39);
  EXPECT_EQ(static_cast<int>(m.jointNames().size()), 1 + 39);
  EXPECT_NEAR(m.mass(), urdfMass(m.urdfPath()), 1e-9);
  EXPECT_TRUE(std::filesystem::path(m.urdfPath()).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(m.srdfPath()));
}

TEST(Centauro, WheelsAreUnboundedOthersBounded) {
  const auto& m = centauro();
  std::set<std::string> unbounded(m.unboundedRevoluteJoints().begin(),
                                  m.unboundedRevoluteJoints().end());
  EXPECT_EQ(unbounded, (std::set<std::string>{"j_wheel_1", "j_wheel_2", "j_wheel_3", "j_wheel_4"}));
  for (std::size_t j = 1; j < m.jointNames().size(); ++j) {
    const int iq = m.jointIdxQ()[j];
    const bool wheel = unbounded.count(m.jointNames()[j]) > 0;
    EXPECT_EQ(std::isinf(m.lowerPositionLimits()[iq]), wheel) << m.jointNames()[j];
    EXPECT_EQ(std::isinf(m.upperPositionLimits()[iq]), wheel) << m.jointNames()[j];
    if (!wheel) {
      EXPECT_LT(m.lowerPositionLimits()[iq], m.upperPositionLimits()[iq]);
    }
    EXPECT_GT(m.velocityLimits()[m.jointIdxV()[j]], 0) << m.jointNames()[j];
    EXPECT_TRUE(std::isfinite(m.velocityLimits()[m.jointIdxV()[j]]));
  }
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(std::isinf(m.lowerPositionLimits()[i]));
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isinf(m.velocityLimits()[i]));
}

TEST(Centauro, ChainsFromSrdf) {
  const auto& m = centauro();
  EXPECT_TRUE(m.chainsFromSrdf());
  const std::pair<const char*, const char*> legs[] = {{"front_left_leg", "wheel_1"},
                                                      {"front_right_leg", "wheel_2"},
                                                      {"rear_left_leg", "wheel_3"},
                                                      {"rear_right_leg", "wheel_4"}};
  for (const auto& [name, tip] : legs) {
    const Chain* c = findChain(m, name);
    ASSERT_NE(c, nullptr) << name;
    EXPECT_EQ(c->tip, tip);
    EXPECT_EQ(c->joints.size(), 6u) << name;  // hip yaw/pitch, knee, ankle pitch/yaw, wheel
    EXPECT_EQ(c->joints.back().rfind("j_wheel_", 0), 0u);
    // contact_i hangs on ankle2_i, inside the leg chain
    const std::string n = std::string(tip).substr(6);
    EXPECT_NE(std::find(c->links.begin(), c->links.end(), "ankle2_" + n), c->links.end());
    EXPECT_EQ(m.parentLink(m.frameId("contact_" + n)), "ankle2_" + n);
    EXPECT_NE(std::find(c->links.begin(), c->links.end(), "contact_" + n), c->links.end());
  }
  for (const char* arm : {"left_arm", "right_arm"}) {
    const Chain* c = findChain(m, arm);
    ASSERT_NE(c, nullptr) << arm;
    EXPECT_EQ(c->joints.size(), 6u);
    EXPECT_EQ(c->base_link, "torso_2");
  }
  const Chain* torso = findChain(m, "torso");
  ASSERT_NE(torso, nullptr);
  EXPECT_EQ(torso->joints, std::vector<std::string>{"torso_yaw"});
  for (const auto& c : m.chains()) EXPECT_EQ(c.joints.size(), c.v_indices.size());
}

TEST(Centauro, ReferencePosturesFromSrdf) {
  const auto& m = centauro();
  ASSERT_EQ(m.referencePostures().size(), 2u);
  EXPECT_EQ(m.referencePostures()[0].name, "homing_nominal");
  const auto& q = m.referencePosture("homing_balanced");
  ASSERT_EQ(q.size(), m.nq());
  EXPECT_DOUBLE_EQ(q[m.jointIdxQ()[m.jointIndex("hip_yaw_3")]], 1.28);
  EXPECT_DOUBLE_EQ(q[m.jointIdxQ()[m.jointIndex("j_arm2_4")]], -2.23604);
  EXPECT_DOUBLE_EQ(q[6], 1.0);  // identity base quaternion (w)
  test::expectError([&] { m.referencePosture("nope"); }, {"nope", "homing_nominal"});
}

TEST(Centauro, FramesAndErrors) {
  const auto& m = centauro();
  EXPECT_TRUE(m.hasFrame("contact_1"));
  EXPECT_EQ(m.frameName(m.frameId("contact_1")), "contact_1");
  test::expectError([&] { m.frameId("contact_9"); }, {"contact_9", "centauro", "contact_1"});
  test::expectError([&] { m.jointIndex("hip_yaw_9"); }, {"hip_yaw_9", "hip_yaw_1"});
}

TEST(Talos, HalfSittingAndChains) {
  const auto& m = talos();
  EXPECT_EQ(m.rootJoint(), RootJoint::FreeFlyer);
  EXPECT_EQ(m.jointNames().front(), "root_joint");
  const auto& q = m.referencePosture("half_sitting");
  EXPECT_EQ(q.size(), m.nq());
  EXPECT_NE(q[m.jointIdxQ()[m.jointIndex("leg_left_4_joint")]], 0.0);
  const Chain* l_leg = findChain(m, "l_leg");
  ASSERT_NE(l_leg, nullptr);
  EXPECT_EQ(l_leg->joints.size(), 6u);
  EXPECT_EQ(l_leg->tip, "left_sole_link");
  EXPECT_EQ(m.collision().disabledPairsSource(), "srdf");
  EXPECT_NEAR(m.mass(), urdfMass(m.urdfPath()), 1e-9);
}

TEST(Cogimon, LoadsFromItsFilesWithUrdfFloatingRoot) {
  const std::string dir = test::cogimonDir();
  RobotSource s;
  s.urdf = dir + "/cogimon_urdf/urdf/cogimon.urdf";
  s.srdf = dir + "/cogimon_srdf/srdf/cogimon.srdf";
  s.package_dirs = {dir};
  const Robot m(s);
  EXPECT_EQ(m.rootJoint(), RootJoint::Urdf);
  EXPECT_EQ(m.jointNames().front(), "reference");  // the URDF's floating joint, no second one
  EXPECT_EQ(m.nv() - 6, 28);
  EXPECT_EQ(m.nq() - 7, 28);
  EXPECT_EQ(m.rootLink(), "base_link");
  EXPECT_EQ(m.chains().size(), 5u);
  EXPECT_EQ(m.referencePostures().at(0).name, "home");
  EXPECT_NEAR(m.mass(), urdfMass(s.urdf), 1e-9);
}

TEST(Cogimon, IsKnownByNameAsTheSameRobot) {
  const auto names = knownRobots();
  EXPECT_NE(std::find(names.begin(), names.end(), "cogimon"), names.end());
  const RobotSource byName = robotSource("cogimon");
  EXPECT_EQ(byName.package_dirs, std::vector<std::string>{test::cogimonDir()});
  const Robot m(byName);
  EXPECT_EQ(m.nq() - 7, 28);
  EXPECT_EQ(m.referencePostures().at(0).name, "home");
  EXPECT_NEAR(m.mass(), urdfMass(test::cogimonDir() + "/cogimon_urdf/urdf/cogimon.urdf"), 1e-9);
  EXPECT_GT(m.collision().numGeometries(), 0);
}

TEST(Walker, ChainsFromTreePartitionTheJoints) {
  const Robot m(test::walkerSource(false));
  EXPECT_FALSE(m.chainsFromSrdf());
  std::multiset<std::string> seen;
  for (const auto& c : m.chains())
    for (const auto& j : c.joints) seen.insert(j);
  std::multiset<std::string> all(m.jointNames().begin() + 1, m.jointNames().end());
  EXPECT_EQ(seen, all);  // every moving joint in exactly one chain
  ASSERT_EQ(m.chains().size(), 3u);
  std::set<std::string> tips;
  for (const auto& c : m.chains()) tips.insert(c.tip);
  EXPECT_EQ(tips, (std::set<std::string>{"l_foot", "r_foot", "wheel"}));
}

TEST(Walker, ContinuousAndUnboundedJointsKeepTheirTypes) {
  const Robot m(test::walkerSource());
  const int s = m.jointIndex("shoulder");
  EXPECT_EQ(m.jointNq()[s], 2);  // continuous: cos, sin
  EXPECT_EQ(m.jointNv()[s], 1);
  const int w = m.jointIndex("wheel_joint");
  EXPECT_EQ(m.jointNq()[w], 1);
  EXPECT_EQ(m.unboundedRevoluteJoints(), std::vector<std::string>{"wheel_joint"});
  const auto& q = m.referencePosture("stand");
  EXPECT_NEAR(q[m.jointIdxQ()[s]], std::cos(0.5), 1e-12);
  EXPECT_NEAR(q[m.jointIdxQ()[s] + 1], std::sin(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(q[m.jointIdxQ()[m.jointIndex("l_knee")]], 0.6);
  EXPECT_NEAR(m.mass(), 10 + 2 * (2 + 1.5 + 0.5) + 1 + 0.3, 1e-12);
}

// ---------------------------------------------------------------------------------------
// The robot model apart from its collision model

TEST(RobotAndCollisionModel, KinematicModelLoadsAloneAndCollisionModelBuildsOnIt) {
  const Robot& full = centauro();
  const RobotModel kin(robotSource("centauro"));
  EXPECT_EQ(kin.nq(), full.nq());
  EXPECT_EQ(kin.jointNames(), full.jointNames());
  EXPECT_EQ(kin.chains().size(), full.chains().size());
  EXPECT_EQ(kin.modelFiles(), full.modelFiles());
  EXPECT_EQ(kin.modelFiles().front(), kin.urdfPath());
  const CollisionModel col(kin);
  EXPECT_EQ(col.links(), full.collision().links());
  EXPECT_EQ(col.pairs(), full.collision().pairs());
  EXPECT_EQ(col.numGeometries(), full.collision().numGeometries());
  ASSERT_EQ(col.disabledPairs().size(), full.collision().disabledPairs().size());
  for (std::size_t k = 0; k < col.disabledPairs().size(); ++k)
    EXPECT_EQ(col.disabledPairs()[k].reason, full.collision().disabledPairs()[k].reason);

  // The same shapes placed at the same q, by either model.
  const Eigen::VectorXd q = kin.referencePosture("homing_balanced");
  RobotData dk(kin), df(full);
  forwardKinematics(kin, dk, q);
  forwardKinematics(full, df, q);
  const auto a = col.placements(kin, dk);
  const auto b = full.collision().placements(full, df);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(col.numGeometries()));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t g = 0; g < a.size(); ++g) EXPECT_TRUE(a[g].matrix() == b[g].matrix());
  // A collision model places shapes on its own robot's kinematics only.
  EXPECT_THROW(col.placements(full, df), Error);
}

TEST(RobotAndCollisionModel, ShapesPlacedLieInTheCheckersLinkBounds) {
  const Robot& m = centauro();
  const Environment env;
  CollisionChecker checker(m, env);
  RobotData d(m);
  const Eigen::VectorXd q = m.referencePosture("homing_balanced");
  forwardKinematics(m, d, q);
  const auto shapes = m.collision().shapes();
  const auto placed = m.collision().placements(m, d);
  ASSERT_EQ(shapes.size(), placed.size());
  int hulls = 0;
  for (std::size_t g = 0; g < shapes.size(); ++g) {
    const int link = m.collision().geometryLink(static_cast<int>(g));
    EXPECT_EQ(shapes[g].link, m.collision().links()[static_cast<std::size_t>(link)]);
    const Eigen::AlignedBox3d box = checker.linkBounds(d, link);
    for (const auto& v : shapes[g].vertices) {
      const Eigen::Vector3d p = placed[g] * v;
      EXPECT_TRUE(box.exteriorDistance(p) < 1e-9) << shapes[g].name;
      // Within the shape's bounding sphere, placed.
      EXPECT_LE((p - placed[g] * m.collision().boundingCentre(static_cast<int>(g))).norm(),
                m.collision().boundingRadius(static_cast<int>(g)) + 1e-9);
    }
    hulls += shapes[g].type == CollisionShape::Type::Convex;
  }
  EXPECT_GT(hulls, 20);  // CENTAURO keeps hulls everywhere but on its wheels' cylinders
}

TEST(RobotAndCollisionModel, RobotWarningsAreTheModelsThenTheCollisionModels) {
  RobotSource src = robotSource("centauro");
  const Robot m(src);
  std::vector<std::string> both = m.RobotModel::warnings();
  EXPECT_FALSE(both.empty());  // the wheels: revolute joints without position limits
  both.insert(both.end(), m.collision().warnings().begin(), m.collision().warnings().end());
  EXPECT_EQ(m.warnings(), both);
}

TEST(RobotAndCollisionModel, SrdfPairsAndCollisionElementsAsTheCollisionModelUsesThem) {
  for (const Robot* m : {&centauro(), &talos()}) {
    const auto& links = m->collision().links();
    std::set<std::string> with(m->linksWithCollisionElements().begin(),
                               m->linksWithCollisionElements().end());
    EXPECT_EQ(with, std::set<std::string>(links.begin(), links.end())) << m->name();
    if (m->srdfDisabledCollisions().empty()) continue;
    EXPECT_EQ(m->collision().disabledPairsSource(), "srdf") << m->name();
    for (const auto& p : m->srdfDisabledCollisions()) {
      EXPECT_EQ(p.reason.rfind("srdf", 0), 0u) << p.reason;
      const bool has_geometry = with.count(p.links.first) && with.count(p.links.second);
      bool disabled = false;
      for (const auto& d : m->collision().disabledPairs())
        disabled =
            disabled || ((d.links.first == p.links.first && d.links.second == p.links.second) ||
                         (d.links.first == p.links.second && d.links.second == p.links.first));
      if (has_geometry && p.links.first != p.links.second) {
        EXPECT_TRUE(disabled) << p.links.first;
      }
    }
  }
}

TEST(RobotAndCollisionModel, PinocchioModelIsTheRobotsTree) {
  const Robot& m = centauro();
  const auto& pm = pinocchioModel(m);
  EXPECT_EQ(pm.nq, m.nq());
  ASSERT_EQ(pm.njoints, static_cast<int>(m.jointNames().size()) + 1);
  for (std::size_t k = 0; k < m.jointNames().size(); ++k)
    EXPECT_EQ(pm.names[k + 1], m.jointNames()[k]);
  RobotData d(m);
  const Eigen::VectorXd q = m.referencePosture("homing_balanced");
  forwardKinematics(m, d, q);
  const int f = m.frameId("contact_1");
  const auto& M = pinocchioData(d).oMf[static_cast<std::size_t>(f)];
  EXPECT_TRUE(framePlacement(m, d, f).translation() == M.translation());
}

TEST(Catalog, KnownRobotsIncludeExampleRobotData) {
  const auto names = knownRobots();
  for (const char* n : {"centauro", "talos", "go2", "anymal_c_simple", "panda", "solo"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  test::expectError([] { robotSource("no_such_robot"); }, {"no_such_robot", "centauro", "talos"});
}

TEST(Catalog, OtherRobotsLoadByName) {
  for (const char* n : {"go2", "solo", "anymal_c_simple"}) {
    const Robot m(robotSource(n));
    EXPECT_GT(m.nv(), 6) << n;
    EXPECT_FALSE(m.chains().empty()) << n;
    EXPECT_FALSE(m.collision().pairs().empty()) << n;
  }
}

// The convex hulls are cached by the vertices they are computed from (src/util/file_cache.*).
std::vector<std::string> hullEntries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().filename().string().rfind("hull-", 0) == 0) out.push_back(f.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// The same collision geometry, bit for bit: Coal's own comparison (points, neighbours,
/// normals, offsets, support warm starts, centre), the dynamic type and the bounding boxes.
void expectSameGeometry(const Robot& a, const Robot& b) {
  const auto& ga = CollisionModelAccess::impl(a.collision()).geom.geometryObjects;
  const auto& gb = CollisionModelAccess::impl(b.collision()).geom.geometryObjects;
  ASSERT_EQ(ga.size(), gb.size());
  int hulls = 0;
  for (std::size_t i = 0; i < ga.size(); ++i) {
    const coal::CollisionGeometry &x = *ga[i].geometry, &y = *gb[i].geometry;
    EXPECT_EQ(typeid(x), typeid(y)) << ga[i].name;
    EXPECT_TRUE(x == y) << ga[i].name;
    EXPECT_EQ(x.aabb_local.min_, y.aabb_local.min_) << ga[i].name;
    EXPECT_EQ(x.aabb_local.max_, y.aabb_local.max_) << ga[i].name;
    EXPECT_EQ(x.aabb_radius, y.aabb_radius) << ga[i].name;
    if (const auto* cx = dynamic_cast<const coal::ConvexBase*>(&x)) {
      const auto* cy = dynamic_cast<const coal::ConvexBase*>(&y);
      ASSERT_TRUE(cy);
      ASSERT_EQ(cx->num_points, cy->num_points);
      EXPECT_EQ(
          std::memcmp(cx->points->data(), cy->points->data(), cx->num_points * sizeof(coal::Vec3s)),
          0);
      ++hulls;
    }
  }
  EXPECT_GT(hulls, 0);
}

CollisionModelOptions cacheIn(const std::string& dir) {
  CollisionModelOptions o;
  o.self_collision.cache_dir = dir;
  o.self_collision.samples = 0;  // the matrix's "default" rule only: quick
  return o;
}

TEST(HullCache, ColdAndWarmLoadsGiveTheSameHulls) {
  test::TempDir tmp;
  const auto o = cacheIn(tmp.path() + "/cache");
  const Robot cold(robotSource("centauro"), o);
  const auto entries = hullEntries(o.self_collision.cache_dir);
  EXPECT_GT(entries.size(), 20u);
  std::vector<std::filesystem::file_time_type> times;
  for (const auto& e : entries) times.push_back(std::filesystem::last_write_time(e));
  const Robot warm(robotSource("centauro"), o);
  expectSameGeometry(cold, warm);
  EXPECT_EQ(hullEntries(o.self_collision.cache_dir), entries);
  for (std::size_t i = 0; i < entries.size(); ++i)  // read, not rewritten
    EXPECT_EQ(std::filesystem::last_write_time(entries[i]), times[i]);
  // Without the cache: computed, and the same again.
  CollisionModelOptions none = o;
  none.self_collision.use_cache = false;
  expectSameGeometry(cold, Robot(robotSource("centauro"), none));
}

TEST(HullCache, DamagedEntriesAreComputedAgain) {
  test::TempDir tmp;
  const auto o = cacheIn(tmp.path() + "/cache");
  const Robot cold(robotSource("centauro"), o);
  const auto entries = hullEntries(o.self_collision.cache_dir);
  ASSERT_GE(entries.size(), 3u);
  const auto original = test::readFile(entries[0]);
  // One truncated, one with a byte changed, one a valid cache file but not a hull.
  const auto cut = test::readFile(entries[0]);
  std::ofstream(entries[0], std::ios::binary | std::ios::trunc) << cut.substr(0, cut.size() / 2);
  auto flipped = test::readFile(entries[1]);
  flipped[flipped.size() - 9] ^= 0x01;
  std::ofstream(entries[1], std::ios::binary | std::ios::trunc) << flipped;
  const std::string name2 = std::filesystem::path(entries[2]).filename().string();
  ASSERT_TRUE(FileCache(o.self_collision.cache_dir).write(name2, "not a hull"));
  const Robot again(robotSource("centauro"), o);
  expectSameGeometry(cold, again);
  // ...and rewritten whole.
  EXPECT_EQ(test::readFile(entries[0]), original);
  for (const auto& e : entries)
    EXPECT_TRUE(
        FileCache(o.self_collision.cache_dir).read(std::filesystem::path(e).filename().string()))
        << e;
  EXPECT_GT(FileCache(o.self_collision.cache_dir).read(name2).value_or("").size(), 100u);
}

TEST(HullCache, UnwritableFolderLoadsTheSameWithAWarning) {
  test::TempDir tmp;
  const Robot reference(robotSource("centauro"), cacheIn(tmp.path() + "/cache"));
  const std::string blocked = tmp.write("a-file", "x") + "/cache";  // can't be created
  testing::internal::CaptureStderr();
  const Robot model(robotSource("centauro"), cacheIn(blocked));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: cache folder " + blocked), std::string::npos) << err;
  EXPECT_EQ(err.find("warning"), err.rfind("warning")) << "more than one warning:\n" << err;
  expectSameGeometry(reference, model);
  EXPECT_EQ(model.collision().disabledPairs().size(), reference.collision().disabledPairs().size());
}

}  // namespace
}  // namespace nspg
