// Ball feet (docs/robots.md, "Ball feet"): found in the collision geometry, the IK's ball rows
// against finite differences, a ball kept tangent to its plane at every shank tilt the knee's
// limits allow, the contact point at the sphere's lowest point, the robot mapping's override.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "legged_robots.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/core/error.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/ik/contact_task.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "task_derivative.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

const Robot& anymal() {
  static const Robot r(robotSource("anymal"));
  return r;
}

// anymal.urdf: <link name="LF_FOOT"> <collision> <origin xyz="0 0 0.02325"/> <sphere
// radius="0.031"/>: the ground truth, read off the file.
constexpr double kAnymalRadius = 0.031, kAnymalCentre = 0.02325;

TEST(BallFeet, FoundOnTheFeetOfEveryBallFootedRobot) {
  // Spheres in the URDF (go1, a1, b1, hyq, laikago, anymal, quadruped), meshes with a round
  // end (go2, anymal_c_simple, solo, solo12, bolt).
  for (const char* name : {"a1", "anymal", "anymal_c_simple", "b1", "go1", "go2", "hyq", "laikago",
                           "solo", "solo12", "quadruped", "bolt"}) {
    SCOPED_TRACE(name);
    const Robot m(robotSource(name));
    const auto candidates = contactCandidates(m, m.defaultPosture());
    ASSERT_GE(candidates.size(), 2u);
    for (const auto& c : candidates) {
      const BallFoot* b = m.ballFoot(m.frameId(c.frame));
      ASSERT_NE(b, nullptr) << c.frame;
      EXPECT_GT(b->radius, 0.01);
      EXPECT_LT(b->radius, 0.045);
      EXPECT_LT(b->centre.norm(), b->radius) << c.frame;  // the frame inside its ball
      EXPECT_EQ(c.ball_radius, b->radius);
      EXPECT_LT(std::abs(c.clearance), 1.5e-3) << c.frame;  // the contact where the ball touches
    }
    EXPECT_TRUE(contactCandidateWarnings(m, candidates, "default").empty());
  }
  const Robot& a = anymal();
  const BallFoot* lf = a.ballFoot(a.frameId("LF_FOOT"));
  ASSERT_NE(lf, nullptr);
  EXPECT_NEAR(lf->radius, kAnymalRadius, 1e-9);
  EXPECT_LT((lf->centre - Eigen::Vector3d(0, 0, kAnymalCentre)).norm(), 1e-9);
  EXPECT_EQ(lf->origin, "sphere of link LF_FOOT");
  // No ball on soles, wheels or hands.
  for (const Robot* m : {&test::talos(), &test::centauro()}) EXPECT_TRUE(m->ballFeet().empty());
}

TEST(BallFeet, TheMappingOverridesWhatTheGeometryShows) {
  RobotSource s = robotSource("anymal");
  s.ball_feet = {{"LF_FOOT", 0.0}, {"RF_FOOT", 0.05}};
  const Robot m(s);
  EXPECT_EQ(m.ballFoot(m.frameId("LF_FOOT")), nullptr);
  const BallFoot* rf = m.ballFoot(m.frameId("RF_FOOT"));
  ASSERT_NE(rf, nullptr);
  EXPECT_EQ(rf->radius, 0.05);
  EXPECT_EQ(rf->centre, Eigen::Vector3d::Zero());
  EXPECT_EQ(rf->origin, "robot mapping");
  EXPECT_NE(m.ballFoot(m.frameId("LH_FOOT")), nullptr);
  s.ball_feet = {{"LF_FOOTT", 0.02}};
  test::expectError([&] { Robot bad(s); }, {"ball_feet", "'LF_FOOTT'", "not a frame"});
  s.ball_feet = {{"LF_FOOT", -1.0}};
  test::expectError([&] { Robot bad(s); }, {"ball_feet", "'LF_FOOT'", ">= 0"});
}

TEST(ContactTask, BallRowsAreTheDerivativeOfTheirError) {
  const Robot& m = anymal();
  Eigen::VectorXd q = m.defaultPosture();
  q[m.jointIdxQ()[m.jointIndex("LF_KFE")]] -= 0.4;
  RobotData d(m);
  forwardKinematics(m, d, q);
  Contact c;
  c.frame = "LF_FOOT";
  c.type = ContactType::Point;
  c.position =
      framePlacement(m, d, m.frameId("LF_FOOT")).translation() + Eigen::Vector3d(0.01, 0, -0.03);
  c.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  ContactTask task(m, c);
  ASSERT_NE(task.ball(), nullptr);
  ASSERT_EQ(task.rows(), 3);
  Eigen::VectorXd e(3);
  Eigen::MatrixXd J(3, m.nv());
  computeFrameJacobians(m, d, q);
  task.compute(m, d, e, J);
  // e = p + r n − x, x the ball's centre
  const Eigen::Isometry3d T = framePlacement(m, d, m.frameId("LF_FOOT"));
  const Eigen::Vector3d x = T * Eigen::Vector3d(0, 0, kAnymalCentre);
  EXPECT_LT((e - (c.position + kAnymalRadius * c.rotation().col(2) - x)).norm(), 1e-12);
  test::expectRowsAreTheDerivative(m, d, task, q);
  double pos = 0, rot = 0;
  task.residual(m, d, &pos, &rot);
  EXPECT_NEAR(pos, e.norm(), 1e-12);
  // contactPoint: the centre less r n
  EXPECT_LT(
      (contactPoint(m, d, m.frameId("LF_FOOT"), c) - (x - kAnymalRadius * c.rotation().col(2)))
          .norm(),
      1e-12);
}

TEST(BallFeet, ABallStaysOnItsPlaneAtEveryShankTiltTheKneeAllows) {
  // ANYmal on a level floor, its four balls held where they stand; the postural reference
  // sweeps LF's knee from one limit to the other. Each solve keeps LF's sphere tangent to the
  // floor (its centre, from the URDF's numbers, r above the contact point) however far the
  // shank tilts; the frame itself (inside the ball, 8 mm above its lowest point when upright)
  // rises and falls with the tilt, which is why a contact at the frame sank.
  const Robot& m = anymal();
  const Eigen::VectorXd q0 = m.defaultPosture();
  const FlatGroundStance flat = flatGroundStance(contactCandidates(m, q0));
  const Stance& s = flat.stance;
  int lf = -1;
  for (std::size_t i = 0; i < s.contacts.size(); ++i)
    if (s.contacts[i].frame == "LF_FOOT") lf = static_cast<int>(i);
  ASSERT_GE(lf, 0);
  const Contact& c = s.contacts[static_cast<std::size_t>(lf)];
  const int kfe = m.jointIdxQ()[m.jointIndex("LF_KFE")];
  const int f = m.frameId("LF_FOOT");
  HierarchicalIK ik(m);
  RobotData d(m);
  double lowest_tilt = 10, highest_tilt = -10, frame_low = 1, frame_high = -1;
  Eigen::VectorXd seed = q0;
  for (int k = 0; k <= 8; ++k) {
    Eigen::VectorXd ref = q0;
    const double lo = m.lowerPositionLimits()[kfe], hi = m.upperPositionLimits()[kfe];
    ref[kfe] = lo + (hi - lo) * k / 8.0;
    const IKResult& r = ik.solve(s, seed, ref);
    ASSERT_TRUE(r.contacts_met) << "knee reference " << ref[kfe];
    forwardKinematics(m, d, r.q);
    const Eigen::Isometry3d T = framePlacement(m, d, f);
    const Eigen::Vector3d centre = T * Eigen::Vector3d(0, 0, kAnymalCentre);
    EXPECT_NEAR(centre.z() - kAnymalRadius, c.position.z(), 1e-4) << "knee " << r.q[kfe];
    EXPECT_LT((centre.head<2>() - c.position.head<2>()).norm(), 1e-4) << "knee " << r.q[kfe];
    EXPECT_LE(r.q[kfe], hi + 1e-12);
    EXPECT_GE(r.q[kfe], lo - 1e-12);
    const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
    lowest_tilt = std::min(lowest_tilt, tilt);
    highest_tilt = std::max(highest_tilt, tilt);
    frame_low = std::min(frame_low, T.translation().z() - c.position.z());
    frame_high = std::max(frame_high, T.translation().z() - c.position.z());
    seed = r.q;
  }
  // The sweep tilted the shank by more than 0.8 rad (the tilt robots.md saw sink a fixed point).
  EXPECT_GT(highest_tilt - lowest_tilt, 0.8);
  // The frame's height over the floor changed with the tilt: a fixed point could not hold it.
  EXPECT_GT(frame_high - frame_low, 5e-3);
}

TEST(BallFeet, AContactThatForcesItsLinkIntoTheFloorFailsAtOnceNamingTheFrame) {
  // Go1 on a level floor, its contacts at its own foot frames on the floor's plane. As balls
  // (detected) the postures exist; with the balls turned off each frame is a point 20 mm deep
  // inside its foot sphere, so the sphere reaches 20 mm below the floor in every posture, where
  // the floor lets it sink 10 mm: the call fails at once, before any iteration, and says why.
  RobotSource src = robotSource("go1");
  const Robot balls(src);
  const FlatGroundStance flat = flatGroundStance(contactCandidates(balls, balls.defaultPosture()));
  Environment env;
  Obstacle floor;
  floor.name = "floor";
  floor.type = ObstacleType::HalfSpace;
  floor.pose.translation().z() = flat.floor_height;
  env.add(floor);
  NSPGParameters p;
  p.timeout = 0;
  p.max_iterations = 3000;
  {
    PostureGenerator gen(balls, &env, p);
    const PostureResult r = gen.generate(flat.stance, balls.defaultPosture());
    EXPECT_TRUE(r.success) << r.message;
  }
  for (const auto& c : flat.stance.contacts) src.ball_feet[c.frame] = 0.0;
  const Robot points(src);
  Stance on_floor = flat.stance;  // the frames' points on the floor's plane
  for (auto& c : on_floor.contacts) c.position.z() = flat.floor_height;
  EXPECT_NEAR(points.frameDepth(points.frameId(on_floor.contacts[0].frame)), 0.02, 1e-6);
  PostureGenerator gen(points, &env, p);
  const PostureResult r = gen.generate(on_floor, points.defaultPosture());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 0);
  for (const std::string& part :
       {"contact 0 (frame '" + on_floor.contacts[0].frame + "') can't be realized",
        std::string("20.0 mm inside link"), std::string("half-space 'floor'"),
        std::string("10.0 mm"), std::string("ball_feet")})
    EXPECT_NE(r.message.find(part), std::string::npos) << r.message;
  // A frame on its link's surface (ANYmal's ground frames in examples/hard/) is not refused.
  EXPECT_LT(anymal().frameDepth(anymal().frameId("LF_FOOT")), 0.01);
}

TEST(BallFeet, TheCommandLineWarnsOfAFootFrameOffTheGroundAndRefusesASinkingOne) {
  // Go1's own frames on the floor's plane: as balls a posture at once; as points (ball_feet 0)
  // `nspg generate` prints what `nspg robot info` knows of each frame, then fails at once.
  test::TempDir dir;
  const std::string stance = R"(q: standing
stance:
  - {frame: FL_foot, type: point, position: [0.1881, 0.1300, -0.3], friction: 0.5}
  - {frame: FR_foot, type: point, position: [0.1881, -0.1300, -0.3], friction: 0.5}
  - {frame: RL_foot, type: point, position: [-0.1881, 0.1300, -0.3], friction: 0.5}
  - {frame: RR_foot, type: point, position: [-0.1881, -0.1300, -0.3], friction: 0.5}
environment:
  - {name: floor, type: halfspace, position: [0, 0, -0.3]}
)";
  const std::string balls = dir.write("balls.yaml", "robot: go1\n" + stance);
  const std::string points = dir.write(
      "points.yaml",
      "robot: {name: go1, ball_feet: {FL_foot: 0, FR_foot: 0, RL_foot: 0, RR_foot: 0}}\n" + stance);
  const test::CliRun ok = test::runCli("generate " + balls);
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(ok.out.find("above the lowest point"), std::string::npos) << ok.out;
  const test::CliRun bad = test::runCli("generate " + points);
  EXPECT_NE(bad.status, 0) << bad.out;
  for (const char* part : {"points.yaml: contact 0 (frame 'FL_foot'): contact frame 'FL_foot'",
                           "20.0 mm above the lowest point of link 'FL_foot' at posture 'standing'",
                           "0 iterations", "contact 0 (frame 'FL_foot') can't be realized"})
    EXPECT_NE(bad.out.find(part), std::string::npos) << part << "\n" << bad.out;
}

}  // namespace
}  // namespace nspg
