// The NSPG (Algorithm 1) beyond what every generator promises (test_generator.cpp): a
// colliding free chain moves alone; the timeout stops a search whose contacts can't be met;
// a sequence's statistics and stability stances.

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

using test::projected;

Eigen::VectorXd centauroOnFloor() { return test::centauroOnFloor(test::centauro()); }

Stance wheelStance(const Eigen::VectorXd& q) { return test::wheelStance(test::centauro(), q); }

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

TEST(NSPG, StopsAtTheTimeoutWhenTheContactsCannotBeMet) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q = centauroOnFloor();
  Stance far = wheelStance(q);
  far.contacts[0].position.x() += 3.0;
  Environment env;
  env.add(floorPlane());
  NSPGParameters p;
  p.timeout = 0.3;
  PostureGenerator nspg(m, &env, p);
  const PostureResult r = nspg.generate(far, q);
  EXPECT_FALSE(r.success);
  // Stops at T: the deadline is checked every iteration (~30 µs; the last iteration and the
  // re-check overshoot T by under 1 ms here). The bound is a safety net a loaded machine can't
  // break (a starved process may overshoot by a scheduler's slice); the figure is bench_nspg's.
  EXPECT_LT(r.time_s, 0.3 + 3.0);
  EXPECT_GT(r.failures.ik, 0);
  EXPECT_NE(r.message.find("timeout"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("contacts not met"), std::string::npos) << r.message;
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
