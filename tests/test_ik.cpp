// The hierarchical IK (Eq. 13): contacts reached from perturbed seeds on CENTAURO and Talos,
// strict priority of the contacts over the postural task, joint limits never crossed.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "nspg/ik/contact_task.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "task_derivative.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

Contact contactAt(const Robot& m, RobotData& d, const std::string& frame, ContactType type) {
  Contact c;
  c.frame = frame;
  c.type = type;
  const Eigen::Isometry3d T = framePlacement(m, d, m.frameId(frame));
  c.position = T.translation();
  c.orientation = Eigen::Quaterniond(T.linear());
  c.friction = 0.7;
  if (type == ContactType::Surface) c.half_size = {0.1, 0.05};
  return c;
}

/// The stance realized by q: every listed frame where q puts it.
Stance stanceAt(const Robot& m, const Eigen::VectorXd& q,
                const std::vector<std::pair<std::string, ContactType>>& frames) {
  RobotData d(m);
  forwardKinematics(m, d, q);
  Stance s;
  for (const auto& [f, t] : frames) s.contacts.push_back(contactAt(m, d, f, t));
  return s;
}

/// q with its base moved by 5 cm and turned by 0.2 rad: every contact ends up centimetres away.
Eigen::VectorXd perturbedBase(const Eigen::VectorXd& q, const Eigen::Vector3d& axis) {
  Eigen::VectorXd p = q;
  p.head<3>() += 0.05 * axis.normalized();
  const Eigen::Quaterniond r(Eigen::AngleAxisd(0.2, axis.normalized()));
  Eigen::Quaterniond b(q[6], q[3], q[4], q[5]);
  p.segment<4>(3) = (r * b).normalized().coeffs();
  return p;
}

std::vector<std::pair<std::string, ContactType>> centauroWheels() {
  return {{"contact_1", ContactType::Point},
          {"contact_2", ContactType::Point},
          {"contact_3", ContactType::Point},
          {"contact_4", ContactType::Point}};
}

std::vector<std::pair<std::string, ContactType>> talosFeet(bool hands) {
  std::vector<std::pair<std::string, ContactType>> f{{"left_sole_link", ContactType::Surface},
                                                     {"right_sole_link", ContactType::Surface}};
  if (hands) {
    f.emplace_back("gripper_left_base_link", ContactType::Point);
    f.emplace_back("gripper_right_base_link", ContactType::Point);
  }
  return f;
}

void expectReached(const IKResult& r, double pos = 1e-4, double rot = 1e-3) {
  EXPECT_TRUE(r.converged) << r.message;
  for (const auto& c : r.residuals) {
    EXPECT_LT(c.position, pos) << c.frame;
    EXPECT_LT(c.orientation, rot) << c.frame;
  }
}

/// The real contact errors of q, measured afresh.
double worstError(const Robot& m, const Stance& s, const Eigen::VectorXd& q) {
  HierarchicalIK ik(m);
  const auto& r = ik.evaluate(s, q);
  return std::max(r.worst_position, r.worst_orientation);
}

class IKBackends : public ::testing::TestWithParam<QpBackend> {};

TEST_P(IKBackends, CentauroWheelsReachedFromPerturbedSeeds) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = stanceAt(m, q0, centauroWheels());
  IKOptions o;
  o.backend = GetParam();
  HierarchicalIK ik(m, o);
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(1, -1, 0.5)}) {
    const Eigen::VectorXd seed = perturbedBase(q0, axis);
    ASSERT_GT(worstError(m, s, seed), 0.04);  // really centimetres away
    const auto& r = ik.solve(s, seed, seed);
    expectReached(r);
    EXPECT_LT(worstError(m, s, r.q), 1e-4);
  }
}

TEST_P(IKBackends, TalosFeetWithAndWithoutHands) {
  const auto& m = test::talos();
  const Eigen::VectorXd q0 = m.referencePosture("half_sitting");
  IKOptions o;
  o.backend = GetParam();
  for (bool hands : {false, true}) {
    const Stance s = stanceAt(m, q0, talosFeet(hands));
    HierarchicalIK ik(m, o);
    for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0)}) {
      const Eigen::VectorXd seed = perturbedBase(q0, axis);
      ASSERT_GT(worstError(m, s, seed), 0.04);
      const auto& r = ik.solve(s, seed, seed);
      expectReached(r);
      EXPECT_LT(worstError(m, s, r.q), 1e-3);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, IKBackends,
                         ::testing::Values(QpBackend::QpOases, QpBackend::ProxQp,
                                           QpBackend::Eiquadprog),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(IK, PosturalActsOnlyInTheNullSpaceOfTheContacts) {
  const auto& m = test::talos();
  const Eigen::VectorXd q0 = m.referencePosture("half_sitting");
  const Stance s = stanceAt(m, q0, talosFeet(false));
  HierarchicalIK ik(m);
  Eigen::VectorXd ref_a = q0, ref_b = q0;
  ref_b[m.jointIdxQ()[m.jointIndex("arm_left_2_joint")]] += 0.4;
  ref_b[m.jointIdxQ()[m.jointIndex("torso_2_joint")]] += 0.2;
  const Eigen::VectorXd qa = ik.solve(s, q0, ref_a).q;
  EXPECT_LT(worstError(m, s, qa), 1e-4);
  const auto& rb = ik.solve(s, q0, ref_b);
  expectReached(rb);
  EXPECT_LT(worstError(m, s, rb.q), 1e-4);
  // The posture changed toward ref_b ...
  Eigen::VectorXd diff;
  difference(m, qa, rb.q, diff);
  EXPECT_GT(diff.norm(), 0.3);
  EXPECT_NEAR(rb.q[m.jointIdxQ()[m.jointIndex("arm_left_2_joint")]],
              ref_b[m.jointIdxQ()[m.jointIndex("arm_left_2_joint")]], 1e-3);  // a free arm: reached
  // ... but not the feet: they stay where they were.
}

TEST(IK, SeedMeetingTheContactsStillMovesTowardTheReference) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = stanceAt(m, q0, centauroWheels());
  Eigen::VectorXd ref = q0;
  const int arm = m.jointIdxQ()[m.jointIndex("j_arm2_1")];
  ref[arm] += 0.3;
  HierarchicalIK ik(m);
  const auto& r = ik.solve(s, q0, ref);
  expectReached(r);
  EXPECT_GE(r.iterations, 1);
  EXPECT_NEAR(r.q[arm], ref[arm], 1e-4);
}

// ---------------------------------------------------------------------------------------
// Upright point contacts (wheels)

/// q0 with the ankle of CENTAURO's front-left leg pitched and its hip yawed: contact_1's z
/// axis leaves the vertical.
Eigen::VectorXd tiltedWheel(const Robot& m, const Eigen::VectorXd& q0) {
  Eigen::VectorXd q = q0;
  q[m.jointIdxQ()[m.jointIndex("ankle_pitch_1")]] += 0.35;
  q[m.jointIdxQ()[m.jointIndex("hip_yaw_1")]] += 0.2;
  return q;
}

TEST(ContactTask, UprightRowsAreTheDerivativeOfTheirError) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q = tiltedWheel(m, m.referencePosture("homing_balanced"));
  RobotData d(m);
  forwardKinematics(m, d, q);
  Contact c = contactAt(m, d, "contact_1", ContactType::Point);
  c.upright = true;
  // A normal away from both the world's z and the frame's.
  c.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()));
  ContactTask task(m, c);
  ASSERT_EQ(task.rows(), 5);
  EXPECT_EQ(ContactTask::rowsOf(c), 5);
  Eigen::VectorXd e(5);
  Eigen::MatrixXd J(5, m.nv());
  computeFrameJacobians(m, d, q);
  task.compute(m, d, e, J);
  EXPECT_GT(task.tilt(), 0.1);
  EXPECT_GT(e.tail<2>().norm(), 0.1);
  test::expectRowsAreTheDerivative(m, d, task, q);
  // The residual is the angle between the frame's z axis and the normal.
  computeFrameJacobians(m, d, q);
  double pos = 0, rot = 0;
  task.residual(m, d, &pos, &rot);
  task.compute(m, d, e, J);
  EXPECT_NEAR(rot, task.tilt(), 1e-12);
  const Eigen::Vector3d z = framePlacement(m, d, task.frameId()).linear().col(2);
  EXPECT_NEAR(rot, std::acos(std::clamp(z.dot(c.rotation().col(2)), -1.0, 1.0)), 1e-9);
}

TEST(IK, UprightWheelsAreStoodUpOnTheirContacts) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  Stance s = stanceAt(m, q0, centauroWheels());
  // On a level floor: the contacts' normals along world z (homing_balanced's own contact
  // frames lean by up to 0.06 rad, which stanceAt would take as the normals).
  for (auto& c : s.contacts) c.orientation = Eigen::Quaterniond::Identity();
  const Eigen::VectorXd seed = tiltedWheel(m, q0);
  HierarchicalIK ik(m);
  // A point contact: the tilt of the seed, which is also the postural reference, mostly
  // stays (the IK takes the contact point back and undoes part of it: 0.087 rad remain).
  const IKResult free_tilt = ik.solve(s, seed, seed);
  expectReached(free_tilt);
  RobotData d(m);
  forwardKinematics(m, d, free_tilt.q);
  const int f1 = m.frameId("contact_1");
  EXPECT_GT(std::acos(framePlacement(m, d, f1).linear()(2, 2)), 0.05);
  EXPECT_EQ(free_tilt.residuals[0].orientation, 0.0);
  // Upright: the same solve stands every wheel up, and the tilt is counted in "contacts met".
  for (auto& c : s.contacts) c.upright = true;
  ASSERT_FALSE(ik.evaluate(s, seed).contacts_met);
  EXPECT_GT(ik.evaluate(s, seed).worst_orientation, 0.1);
  const IKResult& r = ik.solve(s, seed, seed);
  expectReached(r, 1e-4, 1e-4);
  EXPECT_TRUE(r.contacts_met);
  forwardKinematics(m, d, r.q);
  for (const auto& c : s.contacts) {
    const Eigen::Isometry3d T = framePlacement(m, d, m.frameId(c.frame));
    EXPECT_LT(std::acos(std::min(T.linear()(2, 2), 1.0)), 1e-4) << c.frame;
    EXPECT_LT((T.translation() - c.position).norm(), 1e-4) << c.frame;
    // The wheel's rolling axis (contact frame y) lies in the floor's plane.
    EXPECT_LT(std::abs(T.linear()(2, 1)), 1e-4) << c.frame;
  }
  EXPECT_LT(worstError(m, s, r.q), 1e-4);
}

class IKLimits : public ::testing::TestWithParam<QpBackend> {};

/// q0 with the reference of every bounded joint whose name passes `pick` 0.5 rad beyond
/// alternately its upper and its lower limit.
Eigen::VectorXd referenceBeyondLimits(const Robot& m, const Eigen::VectorXd& q0,
                                      const std::function<bool(const std::string&)>& pick) {
  Eigen::VectorXd ref = q0;
  for (std::size_t j = 1; j < m.jointNames().size(); ++j) {
    const int iq = m.jointIdxQ()[j];
    if (!std::isfinite(m.upperPositionLimits()[iq]) || !pick(m.jointNames()[j])) continue;
    ref[iq] = (j % 2 ? m.upperPositionLimits()[iq] + 0.5 : m.lowerPositionLimits()[iq] - 0.5);
  }
  return ref;
}

TEST_P(IKLimits, JointLimitsNeverCrossedEvenWithAReferenceBeyondThem) {
  for (const Robot* m : {&test::centauro(), &test::talos()}) {
    const Eigen::VectorXd q0 = m->defaultPosture();
    const Stance s = m == &test::centauro() ? stanceAt(*m, q0, centauroWheels())
                                            : stanceAt(*m, q0, talosFeet(false));
    IKOptions o;
    o.backend = GetParam();
    o.max_iterations = 400;  // big reference changes at the velocity limits take ~100 steps
    HierarchicalIK ik(*m, o);
    // Free chains (arms, torso, head) pulled beyond their limits: they stop at the limits
    // and the contacts are still met.
    const auto free_chain = [](const std::string& j) {
      return j.find("arm") != std::string::npos || j.find("torso") != std::string::npos ||
             j.find("head") != std::string::npos || j.find("velodyne") != std::string::npos ||
             j.find("d435") != std::string::npos;
    };
    const auto& r = ik.solve(s, q0, referenceBeyondLimits(*m, q0, free_chain));
    EXPECT_GE(JointLimitsConstraint::limitMargin(*m, r.q), -1e-12) << m->name();
    EXPECT_GT(r.qp_steps, 0) << "bounds were active: the QP cascade must have run";
    EXPECT_TRUE(r.converged) << m->name() << ": " << r.message;
    EXPECT_LT(worstError(*m, s, r.q), 1e-4) << m->name() << ": " << r.message;
    // Every joint, legs included, pulled beyond its limits: the limits still hold (the
    // contacts may jam against them; then the result says so).
    const auto& all =
        ik.solve(s, q0, referenceBeyondLimits(*m, q0, [](const std::string&) { return true; }));
    EXPECT_GE(JointLimitsConstraint::limitMargin(*m, all.q), -1e-12) << m->name();
    if (!all.converged) {
      EXPECT_FALSE(all.message.empty());
    }
    // A seed beyond the limits is clamped into them first.
    Eigen::VectorXd seed = q0;
    const int iq = m->jointIdxQ()[3];
    seed[iq] = m->upperPositionLimits()[iq] + 0.3;
    const auto& r2 = ik.solve(s, seed, seed);
    EXPECT_GE(JointLimitsConstraint::limitMargin(*m, r2.q), -1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, IKLimits,
                         ::testing::Values(QpBackend::QpOases, QpBackend::ProxQp,
                                           QpBackend::Eiquadprog),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(IK, UnreachableContactFailsWithAReason) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  Stance s = stanceAt(m, q0, centauroWheels());
  s.contacts[0].position.x() += 3.0;
  IKOptions o;
  o.max_iterations = 30;
  HierarchicalIK ik(m, o);
  const auto& r = ik.solve(s, q0, q0);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.contacts_met);
  EXPECT_EQ(r.iterations, 30);
  EXPECT_GT(r.worst_position, 0.5);
  EXPECT_NE(r.message.find("contacts not met"), std::string::npos) << r.message;
  EXPECT_GE(JointLimitsConstraint::limitMargin(m, r.q), -1e-12);
}

TEST(IK, DeterministicBitForBit) {
  const auto& m = test::centauro();
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  const Stance s = stanceAt(m, q0, centauroWheels());
  const Eigen::VectorXd seed = perturbedBase(q0, {1, 1, 0});
  const IKResult a = solveIK(m, s, seed, seed);
  const IKResult b = solveIK(m, s, seed, seed);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_TRUE(a.q == b.q);
}

TEST(HierarchicalIK, ARefusedLevelTwoQpStillMovesTowardTheContacts) {
  // Talos on both feet reaching forward-left with its gripper: steps where the backends refuse
  // level 2 take level 1's step, so the IK converges instead of standing still.
  const auto& m = test::talos();
  Stance s;
  for (const auto& [frame, y] :
       {std::pair<const char*, double>{"left_sole_link", 0.085}, {"right_sole_link", -0.085}}) {
    Contact c;
    c.frame = frame;
    c.type = ContactType::Surface;
    c.position = {0, y, 0};
    c.friction = 0.8;
    c.half_size = {0.1, 0.05};
    s.contacts.push_back(c);
  }
  Contact hand;
  hand.frame = "gripper_left_base_link";
  hand.position = {0.3, 0.4, 0.9};
  s.contacts.push_back(hand);
  const Eigen::VectorXd q = m.referencePosture("half_sitting");
  for (const QpBackend b : {QpBackend::Eiquadprog, QpBackend::QpOases, QpBackend::ProxQp}) {
    IKOptions o;
    o.backend = b;
    const IKResult r = solveIK(m, s, q, q, o);
    EXPECT_TRUE(r.contacts_met) << toString(b) << ": " << r.message;
    EXPECT_LT(r.worst_position, 1e-5) << toString(b);
    for (int i = 0; i < m.nq(); ++i) {
      EXPECT_GE(r.q[i], m.lowerPositionLimits()[i] - 1e-9) << i;
      EXPECT_LE(r.q[i], m.upperPositionLimits()[i] + 1e-9) << i;
    }
  }
}

TEST(HierarchicalIK, StopsAtItsTimeBudget) {
  const auto& m = test::talos();
  Stance s;
  Contact foot;
  foot.frame = "left_sole_link";
  foot.type = ContactType::Surface;
  foot.position = {0.3, 0.2, 0.1};  // far: many steps
  foot.friction = 0.8;
  foot.half_size = {0.1, 0.05};
  s.contacts.push_back(foot);
  const Eigen::VectorXd q = m.referencePosture("half_sitting");
  IKOptions o;
  o.contact_gain = 0.05;
  const IKResult full = solveIK(m, s, q, q, o);
  ASSERT_GT(full.iterations, 5);
  o.max_time = 1e-9;
  const IKResult cut = solveIK(m, s, q, q, o);
  EXPECT_LE(cut.iterations, 1);
  EXPECT_FALSE(cut.converged);
  EXPECT_NE(cut.message.find("time budget"), std::string::npos) << cut.message;
}

}  // namespace
}  // namespace nspg
