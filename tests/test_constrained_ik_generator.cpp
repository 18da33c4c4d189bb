// The constrained-IK baseline (paper Table 4): inequality rows A Δ ≤ b held by every IK step,
// the velocity-damper row against finite differences of the distance, and the generator's own
// options (what it shares with the NSPG: test_generator.cpp).

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>

#include "nspg/generator/constrained_ik_generator.hpp"
#include "nspg/io/problem.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

#include "alloc_counter.hpp"

namespace nspg {
namespace {

using test::box;
using test::budget;
using test::expectFeasibleOnItsOwn;
using test::floorPlane;

int vIndex(const Robot& m, const std::string& joint) {
  return m.jointIdxV()[static_cast<std::size_t>(m.jointIndex(joint))];
}

/// Fixed rows: one pushes an arm joint down every step (against its reference), one couples
/// a leg joint with the base (columns the contacts tie), one mixes an arm and a leg.
class FixedRows final : public IKConstraintProvider {
 public:
  explicit FixedRows(const Robot& m) : A_(3, m.nv()), b_(3) {
    A_.setZero();
    A_(0, vIndex(m, "j_arm1_1")) = 1.0;
    b_[0] = -0.002;  // Δ_arm ≤ −0.002 rad
    A_(1, 0) = 1.0;
    A_(1, vIndex(m, "hip_pitch_1")) = 0.5;
    b_[1] = -0.001;  // Δx_base + ½ Δ_hip ≤ −1 mm
    A_(2, vIndex(m, "j_arm2_2")) = -1.0;
    A_(2, vIndex(m, "knee_pitch_2")) = 1.0;
    b_[2] = -0.001;
  }
  int maxRows() const override { return 5; }  // more room than used
  int update(const Stance&, const Eigen::VectorXd&, RobotData&, Eigen::MatrixXd& A,
             Eigen::VectorXd& b) override {
    ++calls;
    if (rows == 0) return 0;
    A.topRows(rows) = A_.topRows(rows);
    b.head(rows) = b_.head(rows);
    return rows;
  }
  int rows = 3;
  long calls = 0;

 private:
  Eigen::MatrixXd A_;
  Eigen::VectorXd b_;
};

class IKInequalities : public ::testing::TestWithParam<QpBackend> {};

TEST_P(IKInequalities, EveryStepHoldsTheRowsAndTheContacts) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = test::wheelContacts(m, q0);
  Eigen::VectorXd ref = q0;
  ref[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("j_arm1_1"))]] += 0.5;  // pulls up
  IKOptions o;
  o.backend = GetParam();
  o.max_iterations = 1;  // one step per call: each step is inspected
  HierarchicalIK ik(m, o);
  FixedRows rows(m);
  ik.setInequalityProvider(&rows);
  const double tol = GetParam() == QpBackend::ProxQp ? 1e-8 : 1e-9;  // ProxQP's eps_abs is 1e-9
  Eigen::VectorXd q = q0;
  int qp_steps = 0;
  for (int k = 0; k < 20; ++k) {
    const IKResult& r = ik.solve(s, q, ref);
    ASSERT_EQ(r.iterations, 1);
    ASSERT_EQ(ik.lastInequalityMatrix().rows(), 3);
    const Eigen::VectorXd slack =
        ik.lastInequalityMatrix() * ik.lastStep() - ik.lastInequalityBound();
    EXPECT_LE(slack.maxCoeff(), tol) << "step " << k;
    EXPECT_EQ(r.relaxed_steps, 0);
    EXPECT_EQ(r.inequality_failures, 0);
    qp_steps += r.qp_steps;
    q = r.q;
  }
  EXPECT_GT(qp_steps, 0);
  EXPECT_LT(ik.evaluate(s, q).worst_position, 1e-4);  // the contacts held meanwhile
  EXPECT_GE(JointLimitsConstraint::limitMargin(m, q), -1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllBackends, IKInequalities,
                         ::testing::Values(QpBackend::QpOases, QpBackend::ProxQp,
                                           QpBackend::Eiquadprog),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(IKInequalities, NoRowsIsTheUnconstrainedIKBitForBit) {
  const auto& m = test::talos();
  const Eigen::VectorXd q0 = m.referencePosture("half_sitting");
  RobotData d(m);
  forwardKinematics(m, d, q0);
  Stance s;
  for (const char* f : {"left_sole_link", "right_sole_link"}) {
    Contact c;
    c.frame = f;
    c.type = ContactType::Surface;
    const Eigen::Isometry3d T = framePlacement(m, d, m.frameId(f));
    c.position = T.translation() + Eigen::Vector3d(0.03, 0.0, 0.0);
    c.orientation = Eigen::Quaterniond(T.linear());
    c.half_size = {0.1, 0.05};
    s.contacts.push_back(c);
  }
  HierarchicalIK plain(m), with(m);
  FixedRows none(test::centauro());  // its rows are never used
  none.rows = 0;
  with.setInequalityProvider(&none);
  const IKResult a = plain.solve(s, q0, q0);
  const IKResult b = with.solve(s, q0, q0);
  EXPECT_TRUE(a.converged) << a.message;
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_TRUE(a.q == b.q);
  EXPECT_EQ(none.calls, b.iterations);
  EXPECT_EQ(b.inequality_steps, 0);
}

TEST(IKInequalities, InfeasibleRowsAreRelaxedToNoApproach) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = test::wheelContacts(m, q0);
  IKOptions o;
  o.max_iterations = 1;
  HierarchicalIK ik(m, o);
  FixedRows rows(m);
  ik.setInequalityProvider(&rows);
  rows.rows = 1;           // Δ_arm ≤ −0.002 rad ...
  Eigen::VectorXd q = q0;  // ... at the joint's lower limit: impossible
  const int iq = m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("j_arm1_1"))];
  q[iq] = m.lowerPositionLimits()[iq];
  const IKResult& r = ik.solve(s, q, q);
  EXPECT_EQ(r.relaxed_steps, 1);
  EXPECT_EQ(r.inequality_failures, 0);
  EXPECT_LE(ik.lastStep()[vIndex(m, "j_arm1_1")], 1e-12);  // b relaxed to 0, still held
  EXPECT_GE(JointLimitsConstraint::limitMargin(m, r.q), -1e-12);
}

TEST(IKInequalities, StepsWithRowsDoNotAllocate) {
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = test::wheelContacts(m, q0);
  Eigen::VectorXd ref = q0;
  ref[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("j_arm1_1"))]] += 0.5;
  IKOptions o;
  o.settle_postural = false;  // converged after a step (a failure message would allocate)
  HierarchicalIK ik(m, o);
  FixedRows rows(m);
  ik.setInequalityProvider(&rows);
  Eigen::VectorXd q = ik.solve(s, q0, ref).q;  // sizes everything
  g_allocations = 0;
  g_counting = true;
  const IKResult& r = ik.solve(s, q, ref);
  g_counting = false;
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_GT(r.qp_steps, 0);
  EXPECT_EQ(r.relaxed_steps, 0);
  EXPECT_EQ(g_allocations.load(), 0);
}

std::string examplePath(const std::string& name) {
  return test::dataDir() + "/../../examples/" + name;
}

struct Corridor {
  ProblemFile problem = readProblemFile(examplePath("centauro_corridor.yaml"));
  const Robot& robot = test::centauro();
  Environment env = problemEnvironment(problem);
  Eigen::VectorXd q = problemConfiguration(problem, robot);
};

/// d(q ⊕ Δ) − d(q) ≈ −row·Δ for every damper row, Δ small and random.
void expectRowsMatchFiniteDifferences(const Robot& m, const Environment& env, const Stance& s,
                                      const Eigen::VectorXd& q, bool want_penetrating) {
  CollisionChecker checker(m, env);
  VelocityDamperConstraint damper(m, checker);
  RobotData data(m);
  computeFrameJacobians(m, data, q);
  Eigen::MatrixXd A(damper.maxRows(), m.nv());
  Eigen::VectorXd b(damper.maxRows());
  const int rows = damper.update(s, q, data, A, b);
  ASSERT_GT(rows, 0);
  const auto pairs = damper.pairs();
  bool penetrating = false;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd dq(m.nv());
    for (int k = 0; k < m.nv(); ++k) dq[k] = 1e-5 * u(rng);
    Eigen::VectorXd q2;
    integrate(m, q, dq, 1.0, q2);
    const auto after = checker.distances(q2, s, 1.0);
    ASSERT_EQ(static_cast<std::size_t>(rows), pairs.size() + damper.selfPairs().size());
    for (int i = 0; i < static_cast<int>(pairs.size()); ++i) {
      const auto& p = pairs[static_cast<std::size_t>(i)];
      penetrating |= p.distance < 0;
      const double predicted = -A.row(i).dot(dq);
      bool found = false;
      for (const auto& a : after) {
        if (a.link != p.link || a.obstacle != p.obstacle) continue;
        found = true;
        const double change = a.distance - p.distance;
        EXPECT_NEAR(change, predicted, 1e-8 + 0.02 * std::abs(predicted))
            << m.collision().links()[static_cast<std::size_t>(p.link)] << " / "
            << env.obstacles()[static_cast<std::size_t>(p.obstacle)].name
            << " at d = " << p.distance;
      }
      EXPECT_TRUE(found);
      EXPECT_NEAR(b[i], 0.05 * (p.distance - 0.01) / 0.09, 1e-15);
    }
  }
  EXPECT_EQ(penetrating, want_penetrating);
}

TEST(VelocityDamper, RowsMatchFiniteDifferencesSeparatedAndPenetrating) {
  Corridor c;
  // The example's left hand is 4 cm into the left wall.
  expectRowsMatchFiniteDifferences(c.robot, c.env, c.problem.stance, c.q, true);
  // Walls 8 cm further out: every pair separated.
  Environment wide;
  for (Obstacle o : c.env.obstacles()) {
    if (o.type == ObstacleType::Box) o.pose.translation().y() *= (0.45 + 0.08) / 0.45;
    wide.add(o);
  }
  expectRowsMatchFiniteDifferences(c.robot, wide, c.problem.stance, c.q, false);
}

/// Talos on both feet, as it stands at q.
Stance twoFeet(const Robot& m, const Eigen::VectorXd& q) {
  return test::solesAt(m, q, {"left_sole_link", "right_sole_link"});
}

/// Talos's left arm from half_sitting (amount 0) to hanging straight down (amount 1): the
/// gripper comes down into the left thigh, self pairs within d_i on the way, through at 1.
Eigen::VectorXd armIn(const Robot& m, double amount) {
  Eigen::VectorXd q = m.referencePosture("half_sitting");
  auto set = [&](const char* joint, double v) {
    double& x = q[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex(joint))]];
    x += amount * (v - x);
  };
  set("arm_left_1_joint", 0.0);
  set("arm_left_2_joint", 0.05);
  set("arm_left_4_joint", 0.0);
  return q;
}

/// The velocity indices of Talos's left arm joints.
std::vector<int> leftArm(const Robot& m) {
  std::vector<int> v;
  for (const char* j :
       {"arm_left_1_joint", "arm_left_2_joint", "arm_left_3_joint", "arm_left_4_joint",
        "arm_left_5_joint", "arm_left_6_joint", "arm_left_7_joint"})
    v.push_back(m.jointIdxV()[static_cast<std::size_t>(m.jointIndex(j))]);
  return v;
}

double selfDistance(const Robot& m, CollisionChecker& checker, const Eigen::VectorXd& q, int first,
                    int second) {
  RobotData d(m);
  forwardKinematics(m, d, q);
  for (const auto& p : checker.selfDistances(d, 1.0))
    if (p.first == first && p.second == second) return p.distance;
  return 1.0;
}

/// Talos on both feet with its left gripper near the thigh (armIn 0.7), no obstacle: the
/// damper's self rows and their workspace at that q.
struct SelfRowsScene {
  const Robot& m = test::talos();
  const Eigen::VectorXd q = armIn(m, 0.7);
  const Stance s = twoFeet(m, q);
  Environment none;
  CollisionChecker checker{m, none};
  VelocityDamperConstraint damper{m, checker};
  RobotData data{m};
  Eigen::MatrixXd A = Eigen::MatrixXd(damper.maxRows(), m.nv());
  Eigen::VectorXd b = Eigen::VectorXd(damper.maxRows());
  SelfRowsScene() { computeFrameJacobians(m, data, q); }
};

TEST(VelocityDamper, SelfRowsMatchFiniteDifferencesOfTheLinkLinkDistance) {
  SelfRowsScene scene;
  const auto& m = scene.m;
  const Eigen::VectorXd& q = scene.q;
  const Stance& s = scene.s;
  CollisionChecker& checker = scene.checker;
  VelocityDamperConstraint& damper = scene.damper;
  RobotData& data = scene.data;
  Eigen::MatrixXd& A = scene.A;
  Eigen::VectorXd& b = scene.b;
  const int rows = damper.update(s, q, data, A, b);
  EXPECT_TRUE(damper.pairs().empty());
  const auto self = damper.selfPairs();
  ASSERT_EQ(static_cast<std::size_t>(rows), self.size());
  ASSERT_GT(rows, 0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int moving = 0;
  for (int trial = 0; trial < 4; ++trial) {
    // Only the arm moves: the pairs it is not on (the feet's parallel faces, where the distance
    // is not differentiable) neither change nor are predicted to.
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(m.nv());
    for (int k : leftArm(m)) dq[k] = 1e-5 * u(rng);
    Eigen::VectorXd q2;
    integrate(m, q, dq, 1.0, q2);
    for (int i = 0; i < rows; ++i) {
      const auto& p = self[static_cast<std::size_t>(i)];
      const double change = selfDistance(m, checker, q2, p.first, p.second) - p.distance;
      const double predicted = -A.row(i).dot(dq);
      moving += std::abs(predicted) > 1e-7;
      EXPECT_NEAR(change, predicted, 1e-8 + 0.02 * std::abs(predicted))
          << m.collision().links()[static_cast<std::size_t>(p.first)] << " / "
          << m.collision().links()[static_cast<std::size_t>(p.second)] << " at d = " << p.distance;
      EXPECT_NEAR(b[i], 0.05 * (p.distance - 0.01) / 0.09, 1e-15);
    }
  }
  EXPECT_GT(moving, 0);  // both links' Jacobians at work, not a row of zeros
  // Off: no self rows.
  damper.options().self_collision = false;
  EXPECT_EQ(damper.update(s, q, data, A, b), 0);
}

TEST(VelocityDamper, SelfRowsHoldTwoApproachingLinksAtTheSafetyDistance) {
  const auto& m = test::talos();
  const Eigen::VectorXd q0 = armIn(m, 0.0), ref = armIn(m, 1.0);
  const Stance s = twoFeet(m, q0);
  Environment none;
  CollisionChecker checker(m, none);
  // The reference brings the gripper down into the thigh: without rows the IK goes through.
  auto onArm = [&](int link) {
    const std::string& n = m.collision().links()[static_cast<std::size_t>(link)];
    return n.find("arm_left") == 0 || n.find("wrist_left") == 0 || n.find("gripper_left") == 0;
  };
  auto closest = [&](const Eigen::VectorXd& q) {
    RobotData d(m);
    forwardKinematics(m, d, q);
    double best = 1.0;
    for (const auto& p : checker.selfDistances(d, 1.0))
      if (onArm(p.first) != onArm(p.second)) best = std::min(best, p.distance);
    return best;
  };
  ASSERT_GT(closest(q0), 0.01);
  ASSERT_LT(closest(ref), 0.0);
  IKOptions o;
  o.max_iterations = 1;
  o.backend = QpBackend::QpOases;
  auto walk = [&](IKConstraintProvider* rows, double& lowest) {
    HierarchicalIK ik(m, o);
    ik.setInequalityProvider(rows);
    Eigen::VectorXd q = q0;
    lowest = 1.0;
    for (int k = 0; k < 200; ++k) {
      const IKResult& r = ik.solve(s, q, ref);
      if (rows) {
        const Eigen::VectorXd slack =
            ik.lastInequalityMatrix() * ik.lastStep() - ik.lastInequalityBound();
        if (slack.size() > 0) {
          EXPECT_LE(slack.maxCoeff(), 1e-9) << "step " << k;
        }
        EXPECT_EQ(r.inequality_failures, 0);
      }
      q = r.q;
      lowest = std::min(lowest, closest(q));
    }
    return q;
  };
  double free_lowest = 1.0, held_lowest = 1.0;
  walk(nullptr, free_lowest);
  EXPECT_LT(free_lowest, 0.0);  // the links collide without the rows
  VelocityDamperConstraint damper(m, checker);
  const Eigen::VectorXd q = walk(&damper, held_lowest);
  EXPECT_GE(held_lowest, 0.01 - 2e-3);  // d_s, to second order of a step
  EXPECT_LT(closest(q), 0.02);          // pressed up against d_s, not kept away
  HierarchicalIK check(m, o);
  EXPECT_LT(check.evaluate(s, q).worst_position, 1e-4);  // the feet held meanwhile
}

TEST(VelocityDamper, BoundScalingIsTheAuthorsGain) {
  VelocityDamperOptions o;
  EXPECT_NEAR(o.boundScaling(), 0.05 / 0.09, 1e-15);  // ours: 56 % of d − d_s per step
  o.setBoundScaling(0.1);                             // OpenSoT's, the authors'
  EXPECT_NEAR(o.gain, 0.009, 1e-15);
  EXPECT_NEAR(o.boundScaling(), 0.1, 1e-15);
}

// Coal's GJK allocates on every distance query in release builds (its COAL_ASSERT builds the
// std::invalid_argument of GJK::reset's check, message string included, even when the check
// passes), which is not ours to remove: the damper's own rows must add nothing to it.
TEST(VelocityDamper, SelfRowsAllocateNothingBeyondCoalsDistanceQueries) {
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  SelfRowsScene scene;
  const Eigen::VectorXd& q = scene.q;
  const Stance& s = scene.s;
  CollisionChecker& checker = scene.checker;
  VelocityDamperConstraint& damper = scene.damper;
  RobotData& data = scene.data;
  Eigen::MatrixXd& A = scene.A;
  Eigen::VectorXd& b = scene.b;
  damper.update(s, q, data, A, b);  // sizes everything
  g_allocations = 0;
  g_counting = true;
  checker.selfDistances(data, damper.options().influence_distance);
  g_counting = false;
  const long coal = g_allocations.load();
  g_allocations = 0;
  g_counting = true;
  const int rows = damper.update(s, q, data, A, b);
  g_counting = false;
  EXPECT_GT(rows, 0);
  EXPECT_FALSE(damper.selfPairs().empty());
  EXPECT_EQ(g_allocations.load(), coal);
}

TEST(VelocityDamper, StepsHoldTheRowsAndPushTheHandOut) {
  Corridor c;
  CollisionChecker checker(c.robot, c.env);
  VelocityDamperConstraint damper(c.robot, checker);
  IKOptions o;
  o.max_iterations = 1;
  HierarchicalIK ik(c.robot, o);
  ik.setInequalityProvider(&damper);
  auto deepest = [&](const Eigen::VectorXd& q) {
    double d = 1.0;
    for (const auto& p : checker.distances(q, c.problem.stance, 0.1)) d = std::min(d, p.distance);
    return d;
  };
  Eigen::VectorXd q = c.q;
  const double d0 = deepest(q);
  ASSERT_LT(d0, -0.03);  // 4 cm into the wall
  for (int k = 0; k < 5; ++k) {
    const IKResult& r = ik.solve(c.problem.stance, q, c.q);  // the reference pulls back in
    ASSERT_GT(ik.lastInequalityMatrix().rows(), 0);
    const Eigen::VectorXd slack =
        ik.lastInequalityMatrix() * ik.lastStep() - ik.lastInequalityBound();
    EXPECT_LE(slack.maxCoeff(), 1e-9) << "step " << k;
    EXPECT_EQ(r.inequality_failures, 0);
    q = r.q;
  }
  EXPECT_GT(deepest(q), 0.0);  // out of the wall, against the postural reference
  EXPECT_LT(ik.evaluate(c.problem.stance, q).worst_position, 1e-5);
}

TEST(ConstrainedIKGenerator, BadDamperOptionsAreErrors) {
  const auto& m = test::centauro();
  const Environment none;
  ConstrainedIKOptions bad;
  bad.damper.safety_distance = 0.2;  // above d_i
  test::expectError([&] { ConstrainedIKGenerator g(m, &none, {}, bad); },
                    {"influence_distance", "safety_distance"});
  bad = {};
  bad.damper.safety_distance = 0.001;  // not above the collision security margin
  NSPGParameters p;
  p.check.collision.security_margin = 0.005;
  test::expectError([&] { ConstrainedIKGenerator g(m, &none, p, bad); },
                    {"safety_distance", "security margin"});
}

}  // namespace
}  // namespace nspg
