// Self-collision pairs and queries: CENTAURO's computed matrix, Talos's SRDF pairs, MoveIt's
// "default" and "always" rules on a purpose-built robot, and the cache.

#include <algorithm>
#include <random>

#include "nspg/collision/self_collision.hpp"
#include "nspg/robot/kinematics.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

bool hasPair(const std::vector<LinkPair>& pairs, const std::string& a, const std::string& b) {
  return std::any_of(pairs.begin(), pairs.end(), [&](const LinkPair& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

std::string reasonOf(const Robot& m, const std::string& a, const std::string& b) {
  for (const auto& d : m.collision().disabledPairs())
    if ((d.links.first == a && d.links.second == b) || (d.links.first == b && d.links.second == a))
      return d.reason;
  return {};
}

TEST(SelfCollision, CentauroReferencePosturesAreFree) {
  const auto& m = test::centauro();
  RobotData d(m);
  EXPECT_NE(m.collision().disabledPairsSource(),
            "srdf");  // its SRDF disables none: computed or cached
  for (const auto& p : m.referencePostures()) {
    const auto c = selfCollisions(m, d, p.q);
    EXPECT_TRUE(c.empty()) << p.name << ": " << (c.empty() ? "" : c[0].first + "-" + c[0].second);
  }
}

TEST(SelfCollision, CentauroArmFoldedIntoTheTorsoCollides) {
  const auto& m = test::centauro();
  RobotData d(m);
  Eigen::VectorXd q = m.referencePosture("homing_nominal");
  const std::pair<const char*, double> fold[] = {
      {"j_arm1_1", -1.0}, {"j_arm1_2", 0.3}, {"j_arm1_3", -1.5}, {"j_arm1_4", -1.8}};
  for (const auto& [joint, value] : fold) q[m.jointIdxQ()[m.jointIndex(joint)]] = value;
  const auto c = selfCollisions(m, d, q);
  EXPECT_TRUE(hasPair(c, "torso_2", "ball1") || hasPair(c, "torso_2", "arm1_6"));
  EXPECT_FALSE(isSelfCollisionFree(m, d, q));
  // The other arm and the legs are untouched: no pair without a left-arm link.
  for (const auto& p : c)
    EXPECT_TRUE(p.first.rfind("arm1_", 0) == 0 || p.second.rfind("arm1_", 0) == 0 ||
                p.first == "ball1" || p.second == "ball1")
        << p.first << "-" << p.second;
}

TEST(SelfCollision, CentauroComputedPairsFollowTheRules) {
  const auto& m = test::centauro();
  RobotData d(m);
  const Eigen::VectorXd ref = m.defaultPosture();
  int adjacent = 0;
  for (const auto& p : m.collision().disabledPairs()) {
    ASSERT_TRUE(p.reason == "adjacent" || p.reason == "default" || p.reason == "always")
        << p.reason;
    if (p.reason == "adjacent") ++adjacent;
    if (p.reason == "default") {
      EXPECT_TRUE(linksInCollision(m, d, ref, p.links.first, p.links.second));
    }
  }
  EXPECT_GT(adjacent, 40);  // every joint of the 45 collision links joins two of them
  const std::size_t n = m.collision().links().size();
  EXPECT_EQ(m.collision().pairs().size() + m.collision().disabledPairs().size(), n * (n - 1) / 2);
  EXPECT_EQ(reasonOf(m, "hip1_1", "hip2_1"), "adjacent");
  EXPECT_EQ(reasonOf(m, "pelvis", "hip1_1"), "adjacent");
}

TEST(SelfCollision, TalosHalfSittingIsFreeWithSrdfPairs) {
  const auto& m = test::talos();
  RobotData d(m);
  EXPECT_EQ(m.collision().disabledPairsSource(), "srdf");
  const auto c = selfCollisions(m, d, m.referencePosture("half_sitting"));
  EXPECT_TRUE(c.empty()) << (c.empty() ? "" : c[0].first + "-" + c[0].second);
  bool srdf_reason = false;
  for (const auto& p : m.collision().disabledPairs()) srdf_reason |= p.reason.rfind("srdf", 0) == 0;
  EXPECT_TRUE(srdf_reason);
  // Knees folded into each other collide.
  Eigen::VectorXd q = m.referencePosture("half_sitting");
  q[m.jointIdxQ()[m.jointIndex("leg_left_2_joint")]] = -0.5;
  q[m.jointIdxQ()[m.jointIndex("leg_right_2_joint")]] = 0.5;
  EXPECT_FALSE(isSelfCollisionFree(m, d, q));
}

/// A base box with three prismatic "plungers" on a tiny revolute joint (so that none is
/// adjacent to the base): `always` collides with the base for 99% of its travel but not at
/// q = 0, `stuck` collides at q = 0 only, `sometimes` collides for half its travel.
std::string plungerUrdf() {
  auto plunger = [](const std::string& name, double z0, double lo, double hi) {
    return "<joint name='" + name + "_pivot' type='revolute'><parent link='base'/><child link='" +
           name + "_pivot_link'/><axis xyz='0 0 1'/><limit lower='-0.001' upper='0.001' " +
           "effort='1' velocity='1'/></joint><link name='" + name + "_pivot_link'/>" +
           "<joint name='" + name + "_slide' type='prismatic'><parent link='" + name +
           "_pivot_link'/><child link='" + name + "'/><origin xyz='0 0 " + std::to_string(z0) +
           "'/><axis xyz='0 0 -1'/><limit lower='" + std::to_string(lo) + "' upper='" +
           std::to_string(hi) + "' effort='1' velocity='1'/></joint><link name='" + name +
           "'><collision><geometry><sphere radius='0.05'/></geometry></collision></link>";
  };
  // base box top at z = 0.1 (2 m deep); a sphere at height z0 - s overlaps it when z0 - s < 0.15
  return "<?xml version='1.0'?><robot name='plungers'><link name='base'><inertial><mass "
         "value='1'/><inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial>"
         "<collision><origin xyz='0 0 -0.9'/><geometry><box size='2 2 2'/></geometry></collision>"
         "</link>" +
         plunger("always", 0.16, 0.0, 1.0) + plunger("stuck", 0.14, -1.0, 0.0) +
         plunger("sometimes", 0.65, 0.0, 1.0) + "</robot>";
}

TEST(SelfCollisionMatrix, DefaultAndAlwaysRulesNeverTheNeverRule) {
  test::TempDir tmp;
  RobotSource s;
  s.urdf = tmp.write("plungers.urdf", plungerUrdf());
  CollisionModelOptions o;
  o.self_collision.cache_dir = tmp.path() + "/cache";
  const Robot m(s, o);
  EXPECT_EQ(m.collision().disabledPairsSource(), "computed");
  EXPECT_EQ(reasonOf(m, "base", "always"), "always");
  EXPECT_EQ(reasonOf(m, "base", "stuck"), "default");
  EXPECT_EQ(reasonOf(m, "base", "sometimes"), "");  // collides in half the samples: checked
  EXPECT_TRUE(hasPair(m.collision().pairs(), "base", "sometimes"));
  // Pairs never seen colliding stay checked too (the unsafe "never" rule is not applied).
  EXPECT_TRUE(hasPair(m.collision().pairs(), "always", "sometimes"));
}

TEST(SelfCollisionMatrix, CachedByModelFilesHash) {
  test::TempDir tmp;
  RobotSource s;
  s.urdf = tmp.write("plungers.urdf", plungerUrdf());
  CollisionModelOptions o;
  o.self_collision.cache_dir = tmp.path() + "/cache";
  const Robot first(s, o);
  const Robot second(s, o);
  EXPECT_EQ(first.collision().disabledPairsSource(), "computed");
  EXPECT_EQ(second.collision().disabledPairsSource(), "cache");
  ASSERT_EQ(first.collision().disabledPairs().size(), second.collision().disabledPairs().size());
  for (std::size_t i = 0; i < first.collision().disabledPairs().size(); ++i) {
    EXPECT_EQ(first.collision().disabledPairs()[i].links,
              second.collision().disabledPairs()[i].links);
    EXPECT_EQ(first.collision().disabledPairs()[i].reason,
              second.collision().disabledPairs()[i].reason);
  }
  // A changed model file is a new key: computed again.
  s.urdf = tmp.write("plungers.urdf", plungerUrdf() + "\n<!-- edited -->\n");
  EXPECT_EQ(Robot(s, o).collision().disabledPairsSource(), "computed");
  // Other sampling parameters are a new key too.
  o.self_collision.samples = 200;
  EXPECT_EQ(Robot(s, o).collision().disabledPairsSource(), "computed");
  // Without the cache it is computed every time.
  o.self_collision.use_cache = false;
  EXPECT_EQ(Robot(s, o).collision().disabledPairsSource(), "computed");
}

TEST(SelfCollisionMatrix, SrdfPairsOfTheWalker) {
  const Robot m(test::walkerSource());
  EXPECT_EQ(m.collision().disabledPairsSource(), "srdf");
  EXPECT_EQ(reasonOf(m, "l_foot", "r_foot"), "srdf: Never");
  EXPECT_EQ(reasonOf(m, "l_thigh", "l_shin"), "adjacent");
  EXPECT_EQ(reasonOf(m, "l_shin", "l_foot"), "adjacent");  // rigidly attached
  EXPECT_FALSE(hasPair(m.collision().pairs(), "l_foot", "r_foot"));
  EXPECT_TRUE(hasPair(m.collision().pairs(), "l_shin", "r_shin"));
  RobotData d(m);
  test::expectError([&] { linksInCollision(m, d, m.defaultPosture(), "body", "nolink"); },
                    {"nolink", "no collision geometry"});
}

TEST(SelfCollision, MeshesBecomeConvexHullsOrDecompositions) {
  const auto& m = test::centauro();
  // One shape per collision element, or one per part of a decomposition.
  int shapes = 0;
  for (const auto& g : m.collision().geometryInfo()) {
    EXPECT_NE(g.kind, CollisionGeometryKind::Mesh) << g.link;
    shapes += g.parts;
  }
  EXPECT_EQ(m.collision().numGeometries(), shapes);
  EXPECT_EQ(m.collision().geometryInfo().size(), m.collision().links().size());
  // Same verdicts at the same configuration twice (no state leaks between queries).
  RobotData d(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q = randomConfiguration(m, [&] { return u(rng); });
    EXPECT_EQ(selfCollisions(m, d, q).size(), selfCollisions(m, d, q).size());
  }
}

}  // namespace
}  // namespace nspg
