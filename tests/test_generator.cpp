// What every posture generator promises, tested once on each through the Generator interface
// (makeGenerator): the NSPG and the constrained-IK baseline return a feasible nominal as it
// is, fit CENTAURO between walls 0.7 m apart, move an unstable biped's base, repeat bit for
// bit with a seed and differ with another, fail with reasons when they must, and every success
// passes every check afresh.

#include <Eigen/Geometry>

#include "nspg/generator/make_generator.hpp"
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

/// What differs between the generators: the method, and the budgets their searches need (the
/// baseline's constrained IK does in one candidate what the NSPG's random search does in many).
template <class G>
struct Kind;
template <>
struct Kind<PostureGenerator> {
  static constexpr Method method = Method::NSPG;
  static constexpr long corridor = 5000, unstable = 5000;
};
template <>
struct Kind<ConstrainedIKGenerator> {
  static constexpr Method method = Method::ConstrainedIK;
  static constexpr long corridor = 200, unstable = 300;
};

template <class G>
class GeneratorContract : public ::testing::Test {
 protected:
  static std::unique_ptr<Generator> make(const Robot& robot, const Environment* env,
                                         const NSPGParameters& p) {
    auto g = makeGenerator(Kind<G>::method, robot, env, p);
    EXPECT_NE(dynamic_cast<G*>(g.get()), nullptr);
    EXPECT_EQ(&g->robot(), &robot);
    return g;
  }
};

using Generators = ::testing::Types<PostureGenerator, ConstrainedIKGenerator>;
TYPED_TEST_SUITE(GeneratorContract, Generators);

/// CENTAURO on its wheels, point contacts where they touch z = 0, q projected onto them.
struct OnFloor {
  const Robot& robot = test::centauro();
  Stance stance = test::wheelStance(robot, test::centauroOnFloor(robot));
  Eigen::VectorXd q = test::projected(robot, stance, test::centauroOnFloor(robot));
  Environment env;
  OnFloor() { env.add(floorPlane()); }
};

/// Talos on its left foot only, as it stands in half_sitting: the CoM between the feet.
struct OneFoot {
  const Robot& robot = test::talos();
  Eigen::VectorXd q = robot.referencePosture("half_sitting");
  Stance stance = test::solesAt(robot, q, {"left_sole_link"});
  Environment none;
};

TYPED_TEST(GeneratorContract, FeasibleNominalIsReturnedAsIs) {
  const OnFloor f;
  const auto gen = TestFixture::make(f.robot, &f.env, budget(100));
  const PostureResult r = gen->generate(f.stance, f.q);
  expectFeasibleOnItsOwn(f.robot, f.env, f.stance, r);
  EXPECT_EQ(r.iterations, 0);
  Eigen::VectorXd dq;
  difference(f.robot, f.q, r.q, dq);
  EXPECT_LT(dq.norm(), 1e-3);
}

// examples/centauro_corridor.yaml: homing_balanced narrowed for a 0.7 m corridor (legs turned
// to point forward and back, arms raised in), the left shoulder rolled out so that the left
// hand is 4 cm into the left wall.
TYPED_TEST(GeneratorContract, CentauroFitsBetweenWallsSevenTenthsApart) {
  const Robot& m = test::centauro();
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
  const auto gen = TestFixture::make(m, &env, budget(Kind<TypeParam>::corridor));
  const PostureResult r = gen->generate(s, q);
  expectFeasibleOnItsOwn(m, env, s, r);
  EXPECT_GT(r.ik_calls, 0);
  EXPECT_EQ(r.cc_calls, r.cs_calls);  // each candidate checked for both, once
}

TYPED_TEST(GeneratorContract, UnstableBipedMovesItsBase) {
  const OneFoot f;
  ASSERT_FALSE(checkPosture(f.robot, &f.none, f.stance, f.stance, f.q).statics.stable);
  const auto gen = TestFixture::make(f.robot, &f.none, budget(Kind<TypeParam>::unstable));
  const PostureResult r = gen->generate(f.stance, f.q);
  expectFeasibleOnItsOwn(f.robot, f.none, f.stance, r);
  EXPECT_GT(r.failures.stability, 0);
  EXPECT_NE(r.q.head<3>(), f.q.head<3>());  // the base moved over the foot
}

TYPED_TEST(GeneratorContract, SameSeedSameResultOtherSeedsExploreDifferently) {
  const OneFoot f;
  const long n = Kind<TypeParam>::unstable;
  const auto a = TestFixture::make(f.robot, &f.none, budget(n, 7));
  const auto b = TestFixture::make(f.robot, &f.none, budget(n, 7));
  const auto c = TestFixture::make(f.robot, &f.none, budget(n, 8));
  const PostureResult ra = a->generate(f.stance, f.q), rb = b->generate(f.stance, f.q),
                      rc = c->generate(f.stance, f.q);
  EXPECT_EQ(ra.success, rb.success);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_TRUE(ra.q == rb.q);  // bit for bit
  EXPECT_GT(ra.iterations, 0);
  EXPECT_FALSE(ra.q == rc.q);  // another seed explores differently
  // The same generator again: the same answer (its state is reset per call).
  EXPECT_TRUE(a->generate(f.stance, f.q).q == ra.q);
}

TYPED_TEST(GeneratorContract, ImpossibleRequestsFailWithReasons) {
  const OnFloor f;
  Environment cage;
  cage.add(box("cage", {0.1, 0.0, 0.6}, {2.0, 2.0, 1.6}));
  const auto trapped = TestFixture::make(f.robot, &cage, budget(10));
  const PostureResult r = trapped->generate(f.stance, f.q);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 10);
  EXPECT_GT(r.failures.collision, 0);
  EXPECT_FALSE(r.check.feasible);
  EXPECT_NE(r.message.find("iteration budget"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("in collision"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("cage"), std::string::npos) << r.message;
}

TYPED_TEST(GeneratorContract, SequenceSeedsEachCallWithThePreviousPosture) {
  const OnFloor f;
  const std::vector<Stance> stances{f.stance, f.stance};
  const auto gen = TestFixture::make(f.robot, &f.env, budget(100));
  const SequenceResult seq = generateSequence(*gen, stances, f.q);
  ASSERT_EQ(seq.postures.size(), 2u);
  for (const auto& r : seq.postures) expectFeasibleOnItsOwn(f.robot, f.env, f.stance, r);
  EXPECT_LT(seq.displacement[1], 1e-3);  // the second call starts at the first's answer
  EXPECT_EQ(seq.stats.calls, 2);
  EXPECT_DOUBLE_EQ(seq.stats.success_rate, 100.0);
}

}  // namespace
}  // namespace nspg
