// Every legged robot example-robot-data ships, and COMAN+: its own default posture on flat
// ground, the contacts at its candidate contact frames (contact_candidates.hpp), gives a
// posture at default parameters within an iteration budget, on a half-space floor and on a
// scanned floor (a point cloud: random samples, 3 mm noise, 2 cm cells), with its own foot
// frames (a ball foot's contact is where its ball touches); G1's ankles, off the ground and not
// in a ball, get the frame `nspg robot info` tells the user to add.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "legged_robots.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/point_cloud.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

/// The robot as a user gets it working: candidate frames off the ground get the frame that
/// `nspg robot info` asks for (groundFrames).
RobotSource standingSource(const RobotSource& source) {
  RobotSource s = source;
  const Robot m(source);
  for (const auto& f : groundFrames(contactCandidates(m, m.defaultPosture())))
    s.frames.push_back(f);
  return s;
}

void expectStands(const RobotSource& source, bool cloud) {
  const Robot m(standingSource(source));
  const FlatGroundStance s = flatGroundStance(contactCandidates(m, m.defaultPosture()));
  ASSERT_GE(s.stance.size(), 2) << m.name() << ": fewer than two candidate contact frames";
  Environment env;
  TempDir dir;
  if (cloud) {
    // The contacts' extent ±0.6 m.
    Eigen::Vector2d lo = s.stance.contacts[0].position.head<2>(), hi = lo;
    for (const auto& c : s.stance.contacts) {
      lo = lo.cwiseMin(c.position.head<2>());
      hi = hi.cwiseMax(c.position.head<2>());
    }
    Obstacle o;
    o.name = "scan";
    o.type = ObstacleType::PointCloud;
    o.file = writeScannedFloor(dir.path() + "/floor.xyz", lo.array() - 0.6, hi.array() + 0.6,
                               s.floor_height, 7);
    o.resolution = 0.02;
    env.add(withPointCloud(o));
  } else {
    Obstacle o = floorPlane();
    o.pose.translation().z() = s.floor_height;
    env.add(o);
  }
  NSPGParameters p = budget(3000);
  PostureGenerator gen(m, &env, p);
  const PostureResult r = gen.generate(s.stance, m.defaultPosture());
  SCOPED_TRACE(m.name() + (cloud ? " on a scanned floor" : " on a half-space floor"));
  expectFeasibleOnItsOwn(m, env, s.stance, r);
}

class EveryRobot : public ::testing::TestWithParam<const char*> {};

// Both floors in one test: a robot's first load (its decompositions, its self-collision matrix)
// is paid once, and two robots load side by side under ctest -j (docs/testing.md).
TEST_P(EveryRobot, StandsOnAHalfSpaceAndAScannedFloor) {
  expectStands(robotSource(GetParam()), false);
  expectStands(robotSource(GetParam()), true);
}

/// The robots tested. Under the sanitizers a robot's first load (its self-collision matrix on
/// meshes, its decompositions) takes minutes: four robots of the kinds stand for the list there
/// (docs/testing.md), the Release run tests them all.
const char* const kSanitizerRobots[] = {"go1", "talos", "g1_29dof_rev_1_0", "centauro"};
const auto kRobotsTested =
    kSanitized ? ::testing::ValuesIn(kSanitizerRobots) : ::testing::ValuesIn(kLeggedRobots);

INSTANTIATE_TEST_SUITE_P(ExampleRobotData, EveryRobot, kRobotsTested, [](const auto& info) {
  std::string n = info.param;
  for (auto& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

TEST(EveryRobotLimits, ARobotWithoutLegGeometryIsToldWhy) {
  const Robot m(robotSource("simple_humanoid"));
  const auto candidates = contactCandidates(m, m.defaultPosture());
  EXPECT_TRUE(candidates.empty());
  const auto warnings = contactCandidateWarnings(m, candidates, "half_sitting");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("no contact frames found at posture 'half_sitting'"),
            std::string::npos);
}

TEST(EveryRobotLimits, AFootFrameOffTheGroundIsToldTheFrameToAdd) {
  // G1's candidate frames are its ankles, 35 mm above its feet's lowest points (its feet are
  // four spheres each, no ball about the frame): the one legged robot that needs a frame.
  const Robot m(robotSource("g1_29dof_rev_1_0"));
  const auto candidates = contactCandidates(m, m.defaultPosture());
  ASSERT_EQ(candidates.size(), 2u);
  for (const auto& c : candidates) {
    EXPECT_EQ(c.kind, ContactCandidateKind::Foot);
    EXPECT_EQ(c.ball_radius, 0.0);
    EXPECT_NEAR(c.clearance, 0.035, 1e-3) << c.frame;
  }
  const auto warnings = contactCandidateWarnings(m, candidates, "neutral");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("frames: {" + candidates[0].frame +
                             "_ground: {parent: " + candidates[0].frame + ", position: ["),
            std::string::npos)
      << warnings[0];
  // With the frame the warning gives, the candidate is on the ground.
  const Robot fixed(standingSource(robotSource("g1_29dof_rev_1_0")));
  for (const auto& c : contactCandidates(fixed, fixed.defaultPosture())) {
    EXPECT_EQ(c.frame.substr(c.frame.size() - 7), "_ground");
    EXPECT_LT(std::abs(c.clearance), 1e-3);
  }
}

TEST(EveryRobotLimits, EveryOtherRobotStandsOnItsOwnFootFrames) {
  // Ball feet (Go1's frames at the centres of 2 cm spheres, ANYmal's inside 31 mm ones) are
  // contacts where the ball touches: no frame to add, no warning.
  for (const char* name : kLeggedRobots) {
    if (std::string(name) == "g1_29dof_rev_1_0") continue;
    const Robot m(robotSource(name));
    const auto candidates = contactCandidates(m, m.defaultPosture());
    EXPECT_TRUE(groundFrames(candidates).empty()) << name;
    EXPECT_TRUE(contactCandidateWarnings(m, candidates, "default").empty()) << name;
  }
}

TEST(EveryRobotLimits, CandidatesOfKnownRobots) {
  const auto talos = contactCandidates(test::talos(), test::talos().defaultPosture());
  ASSERT_EQ(talos.size(), 2u);
  for (const auto& c : talos) {
    EXPECT_EQ(c.kind, ContactCandidateKind::Sole);
    EXPECT_EQ(c.type, ContactType::Surface);
    EXPECT_TRUE(c.frame == "left_sole_link" || c.frame == "right_sole_link") << c.frame;
    EXPECT_GT(c.half_size.x(), 0.05);
    EXPECT_GT(c.half_size.y(), 0.03);
  }
  const auto centauro = contactCandidates(test::centauro(), test::centauro().defaultPosture());
  ASSERT_EQ(centauro.size(), 4u);
  for (const auto& c : centauro) {
    EXPECT_EQ(c.kind, ContactCandidateKind::Wheel);
    EXPECT_TRUE(c.upright);
    EXPECT_EQ(c.frame.substr(0, 8), "contact_");
    EXPECT_LT(std::abs(c.clearance), 1e-3);
  }
}

TEST(EveryRobotComan, StandsOnBothFloors) {
  expectStands(comanSource(cogimonDir()), false);
  expectStands(comanSource(cogimonDir()), true);
}

}  // namespace
}  // namespace nspg::test
