// The NSPG (Algorithm 1): a colliding free chain moves alone; a wheeled robot squeezes
// between walls; an unstable biped moves its base; impossible requests fail with reasons;
// runs repeat with a seed and an iteration budget; every success passes every check.

#include <Eigen/Geometry>

#include "nspg/generator/posture_generator.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/io/problem.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::box;
using test::budget;
using test::expectFeasibleOnItsOwn;
using test::floorPlane;

constexpr double kCentauroHeight = 0.780628;  // base z with homing_balanced's wheels on z = 0

Eigen::VectorXd centauroOnFloor() {
  Eigen::VectorXd q = test::centauro().referencePosture("homing_balanced");
  q[2] = kCentauroHeight;
  return q;
}

/// Point contacts at the frames' current positions (projected onto z = 0 for the wheels).
Stance wheelStance(const Eigen::VectorXd& q, double y_scale = 1.0) {
  const auto& m = test::centauro();
  RobotData d(m);
  forwardKinematics(m, d, q);
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = framePlacement(m, d, m.frameId(c.frame)).translation();
    c.position.y() *= y_scale;
    c.position.z() = 0.0;
    c.friction = 0.7;
    s.contacts.push_back(c);
  }
  return s;
}

/// q projected onto the stance: a previous posture that meets its contacts exactly.
Eigen::VectorXd projected(const Robot& m, const Stance& s, const Eigen::VectorXd& q) {
  const IKResult r = solveIK(m, s, q, q);
  EXPECT_TRUE(r.converged) << r.message;
  return r.q;
}

TEST(NSPG, FeasibleNominalIsReturnedAsIs) {
  const auto& m = test::centauro();
  const Stance s = wheelStance(centauroOnFloor());
  const Eigen::VectorXd q = projected(m, s, centauroOnFloor());
  Environment env;
  env.add(floorPlane());
  PostureGenerator nspg(m, &env, budget(100));
  const PostureResult r = nspg.generate(s, q);
  expectFeasibleOnItsOwn(m, env, s, r);
  EXPECT_EQ(r.iterations, 0);
  Eigen::VectorXd dq;
  difference(m, q, r.q, dq);
  EXPECT_LT(dq.norm(), 1e-3);
}

TEST(NSPG, ArmInCollisionMovesOnlyThatArmAndTheTorsoBetweenItAndTheBase) {
  const auto& m = test::centauro();
  const Stance s = wheelStance(centauroOnFloor());
  const Eigen::VectorXd q = projected(m, s, centauroOnFloor());
  RobotData d(m);
  forwardKinematics(m, d, q);
  const Eigen::Vector3d hand = framePlacement(m, d, m.frameId("arm1_8")).translation();
  Environment env;
  env.add(floorPlane());
  env.add(box("crate", hand + Eigen::Vector3d(0, 0, -0.02), {0.12, 0.12, 0.12}));
  ASSERT_FALSE(checkPosture(m, &env, s, s, q).collision_free);
  PostureGenerator nspg(m, &env, budget(3000));
  const PostureResult r = nspg.generate(s, q);
  expectFeasibleOnItsOwn(m, env, s, r);
  EXPECT_GT(r.iterations, 0);
  const Chain* arm = nullptr;
  for (const auto& c : m.chains())
    if (c.name == "left_arm") arm = &c;
  ASSERT_NE(arm, nullptr);
  // The default tip-to-base chain: the arm's joints and the torso yaw between it and the base.
  const std::vector<int>& moved = arm->velocityIndices(ChainReading::TipToBase);
  EXPECT_EQ(moved.size(), arm->v_indices.size() + 1);
  Eigen::VectorXd dq;
  difference(m, q, r.q, dq);
  double arm_motion = 0;
  for (int k = 0; k < m.nv(); ++k) {
    const bool in_arm = std::find(moved.begin(), moved.end(), k) != moved.end();
    if (in_arm)
      arm_motion += std::abs(dq[k]);
    else
      EXPECT_LT(std::abs(dq[k]), 1e-4) << "tangent index " << k << " moved";
  }
  EXPECT_GT(arm_motion, 0.01);
}

// examples/centauro_corridor.yaml: homing_balanced narrowed for a 0.7 m corridor (legs turned
// to point forward and back, arms raised in), the left shoulder rolled out so that the left
// hand is 4 cm into the left wall.
TEST(NSPG, CentauroFitsBetweenWallsSevenTenthsApart) {
  const auto& m = test::centauro();
  const ProblemFile problem =
      readProblemFile(test::sourceDir() + "/examples/centauro_corridor.yaml");
  const Eigen::VectorXd q = problemConfiguration(problem, m);
  const Stance& s = problem.stance;
  const Environment env = problemEnvironment(problem);
  for (const auto& c : s.contacts) EXPECT_LT(std::abs(c.position.y()), 0.35 - 0.02) << c.frame;
  const PostureCheck nominal = checkPosture(m, &env, s, s, q);
  ASSERT_FALSE(nominal.collision_free);  // the nominal posture touches the left wall
  bool left_wall = false;
  for (const auto& p : nominal.collisions.pairs) left_wall |= p.second == "wall_left";
  EXPECT_TRUE(left_wall) << nominal.reasons;
  PostureGenerator nspg(m, &env, budget(5000));
  const PostureResult r = nspg.generate(s, q);
  expectFeasibleOnItsOwn(m, env, s, r);
}

TEST(NSPG, UnstableBipedMovesItsBase) {
  const auto& m = test::talos();
  const Eigen::VectorXd q = m.referencePosture("half_sitting");
  RobotData d(m);
  forwardKinematics(m, d, q);
  Stance s;
  Contact foot;
  foot.frame = "left_sole_link";
  foot.type = ContactType::Surface;
  const Eigen::Isometry3d T = framePlacement(m, d, m.frameId(foot.frame));
  foot.position = T.translation();
  foot.orientation = Eigen::Quaterniond(T.linear());
  foot.friction = 0.8;
  foot.half_size = {0.1, 0.05};
  s.contacts.push_back(foot);
  Environment none;
  ASSERT_FALSE(checkPosture(m, &none, s, s, q).statics.stable);  // CoM between the feet
  PostureGenerator nspg(m, &none, budget(5000));
  const PostureResult r = nspg.generate(s, q);
  expectFeasibleOnItsOwn(m, none, s, r);
  EXPECT_GT(r.failures.stability, 0);
  EXPECT_NE(r.q.head<3>(), q.head<3>());  // the base moved over the foot
}

TEST(NSPG, ImpossibleRequestsFailWithReasons) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q = centauroOnFloor();
  Stance far = wheelStance(q);
  far.contacts[0].position.x() += 3.0;
  Environment env;
  env.add(floorPlane());
  NSPGParameters p;
  p.timeout = 0.3;
  PostureGenerator nspg(m, &env, p);
  PostureResult r = nspg.generate(far, q);
  EXPECT_FALSE(r.success);
  // Stops at T: the deadline is checked every iteration (~30 µs; the last iteration and the
  // re-check overshoot T by under 1 ms here). The bound is a safety net a loaded machine can't
  // break (a starved process may overshoot by a scheduler's slice); the figure is bench_nspg's.
  EXPECT_LT(r.time_s, 0.3 + 3.0);
  EXPECT_GT(r.failures.ik, 0);
  EXPECT_NE(r.message.find("timeout"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("contacts not met"), std::string::npos) << r.message;

  Environment cage;
  cage.add(box("cage", {0.1, 0.0, 0.6}, {2.0, 2.0, 1.6}));
  PostureGenerator trapped(m, &cage, budget(200));
  r = trapped.generate(wheelStance(q), q);
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.failures.collision, 0);
  EXPECT_NE(r.message.find("in collision"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cage"), std::string::npos) << r.message;
}

TEST(NSPG, SameSeedSameResultOtherSeedsExploreDifferently) {
  const auto& m = test::centauro();
  const Stance s = wheelStance(centauroOnFloor());
  const Eigen::VectorXd q = projected(m, s, centauroOnFloor());
  RobotData d(m);
  forwardKinematics(m, d, q);
  Environment env;
  env.add(
      box("crate", framePlacement(m, d, m.frameId("arm1_8")).translation(), {0.12, 0.12, 0.12}));
  PostureGenerator a(m, &env, budget(3000, 7)), b(m, &env, budget(3000, 7)),
      c(m, &env, budget(3000, 8));
  const PostureResult ra = a.generate(s, q), rb = b.generate(s, q), rc = c.generate(s, q);
  ASSERT_TRUE(ra.success && rb.success && rc.success) << ra.message << rb.message << rc.message;
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_TRUE(ra.q == rb.q);  // bit for bit
  EXPECT_FALSE(ra.q == rc.q);
}

TEST(NSPG, SequenceStatisticsAndStabilityStance) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q = centauroOnFloor();
  std::vector<Stance> stances;
  for (int i = 0; i < 3; ++i) {
    Stance s = wheelStance(q);
    for (auto& c : s.contacts) c.position.x() += 0.05 * i;  // rolling forward
    stances.push_back(s);
  }
  Environment env;
  env.add(floorPlane());
  PostureGenerator nspg(m, &env, budget(2000));
  const SequenceResult seq = generateSequence(nspg, stances, q);
  ASSERT_EQ(seq.postures.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) expectFeasibleOnItsOwn(m, env, stances[i], seq.postures[i]);
  EXPECT_EQ(seq.stats.calls, 3);
  EXPECT_DOUBLE_EQ(seq.stats.success_rate, 100.0);
  EXPECT_GT(seq.stats.t_hik_ms, 0);
  EXPECT_GT(seq.stats.t_cc_ms, 0);
  EXPECT_GT(seq.stats.t_cs_ms, 0);
  EXPECT_GT(seq.displacement[1], 0.01);

  // The smaller of two stances that differ by one contact.
  Stance three = stances[0];
  three.contacts.pop_back();
  EXPECT_EQ(stabilityStance(stances[0], three).size(), 3);
  EXPECT_EQ(stabilityStance(three, stances[0]).size(), 3);
  EXPECT_EQ(stabilityStance(stances[0], stances[1]).size(), 4);
}

}  // namespace
}  // namespace nspg
