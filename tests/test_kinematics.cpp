// Frame and CoM Jacobians against finite differences of forward kinematics; integrate and
// difference on the free-flyer and on continuous joints.

#include <Eigen/Geometry>
#include <random>

#include "nspg/robot/kinematics.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

/// A random configuration with a random base pose, from a fixed seed.
Eigen::VectorXd randomPose(const Robot& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::VectorXd q = randomConfiguration(m, [&] { return u(rng); });
  q.head<3>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  q.segment<4>(3) = Eigen::Quaterniond::UnitRandom().coeffs();
  return q;
}

/// Central differences of the frame's position and orientation along each tangent
/// direction: ṗ = (p(q ⊕ h e_k) − p(q ⊖ h e_k)) / 2h, ω = log(R₊ R₋ᵀ) / 2h.
Matrix6Xd finiteDifferenceJacobian(const Robot& m, RobotData& d, const Eigen::VectorXd& q,
                                   int frame, double h) {
  Matrix6Xd J(6, m.nv());
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(m.nv()), qp, qm;
  for (int k = 0; k < m.nv(); ++k) {
    dq.setZero();
    dq[k] = h;
    integrate(m, q, dq, 1.0, qp);
    integrate(m, q, -dq, 1.0, qm);
    forwardKinematics(m, d, qp);
    const Eigen::Isometry3d Tp = framePlacement(m, d, frame);
    forwardKinematics(m, d, qm);
    const Eigen::Isometry3d Tm = framePlacement(m, d, frame);
    J.col(k).head<3>() = (Tp.translation() - Tm.translation()) / (2 * h);
    const Eigen::AngleAxisd aa(Tp.linear() * Tm.linear().transpose());
    J.col(k).tail<3>() = aa.axis() * aa.angle() / (2 * h);
  }
  return J;
}

void checkFrameJacobians(const Robot& m, const std::vector<std::string>& frames) {
  RobotData d(m);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Eigen::VectorXd q = randomPose(m, seed);
    for (const auto& f : frames) {
      const int id = m.frameId(f);
      computeKinematics(m, d, q);
      Matrix6Xd J(6, m.nv());
      frameJacobian(m, d, id, J);
      const Matrix6Xd Jfd = finiteDifferenceJacobian(m, d, q, id, 1e-6);
      EXPECT_LT((J - Jfd).cwiseAbs().maxCoeff(), 1e-6) << m.name() << " frame " << f;
      EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.1);  // not trivially zero
    }
  }
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferencesOnCentauro) {
  checkFrameJacobians(test::centauro(), {"contact_1", "wheel_2", "ankle2_3", "arm1_8", "arm2_8",
                                         "torso_2", "pelvis"});
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferencesOnTalos) {
  checkFrameJacobians(test::talos(), {"left_sole_link", "right_sole_link", "gripper_left_base_link",
                                      "torso_2_link"});
}

TEST(Kinematics, FrameJacobiansMatchFiniteDifferencesOnContinuousJoints) {
  checkFrameJacobians(Robot(test::walkerSource()), {"wheel", "arm", "l_foot"});
}

void checkComJacobian(const Robot& m) {
  RobotData d(m);
  const double h = 1e-6;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Eigen::VectorXd q = randomPose(m, seed);
    computeKinematics(m, d, q);
    const Eigen::Vector3d c = centerOfMass(d);
    EXPECT_LT((c - centerOfMass(m, d, q)).norm(), 1e-12);
    Matrix3Xd J(3, m.nv());
    centerOfMassJacobian(d, J);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(m.nv()), qp, qm;
    for (int k = 0; k < m.nv(); ++k) {
      dq.setZero();
      dq[k] = h;
      integrate(m, q, dq, 1.0, qp);
      integrate(m, q, -dq, 1.0, qm);
      const Eigen::Vector3d fd = (centerOfMass(m, d, qp) - centerOfMass(m, d, qm)) / (2 * h);
      EXPECT_LT((J.col(k) - fd).norm(), 1e-6) << m.name() << " column " << k;
    }
  }
}

TEST(Kinematics, ComJacobianMatchesFiniteDifferences) {
  checkComJacobian(test::centauro());
  checkComJacobian(test::talos());
}

TEST(Kinematics, IntegrateDifferenceRoundTrip) {
  for (const Robot* m : {&test::centauro(), &test::talos()}) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0, 0.5);
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Eigen::VectorXd q0 = randomPose(*m, seed);
      Eigen::VectorXd v(m->nv());
      for (int i = 0; i < v.size(); ++i) v[i] = n(rng);
      Eigen::VectorXd q1, back;
      integrate(*m, q0, v, 0.5, q1);
      difference(*m, q0, q1, back);
      EXPECT_LT((back - 0.5 * v).norm(), 1e-9) << m->name();
      EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-12);
    }
  }
}

TEST(Kinematics, ContinuousJointIntegratesOnTheCircle) {
  const Robot m(test::walkerSource());
  const int s = m.jointIndex("shoulder");
  const int iq = m.jointIdxQ()[s], iv = m.jointIdxV()[s];
  Eigen::VectorXd q0 = m.referencePosture("stand"), q1, v = Eigen::VectorXd::Zero(m.nv()), back;
  v[iv] = 3.0;  // past π: wraps around
  integrate(m, q0, v, 1.0, q1);
  EXPECT_NEAR(q1[iq], std::cos(0.5 + 3.0), 1e-12);
  EXPECT_NEAR(q1[iq + 1], std::sin(0.5 + 3.0), 1e-12);
  difference(m, q0, q1, back);
  EXPECT_NEAR(back[iv], 3.0, 1e-9);
}

TEST(Kinematics, FreeFlyerTangentIsInTheBaseFrame) {
  const auto& m = test::centauro();
  Eigen::VectorXd q = m.referencePosture("homing_nominal"), q1;
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  q.segment<4>(3) = yaw90.coeffs();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv());
  v[0] = 1.0;  // along the base's x axis, which points along world y
  integrate(m, q, v, 0.1, q1);
  EXPECT_NEAR(q1[0] - q[0], 0.0, 1e-12);
  EXPECT_NEAR(q1[1] - q[1], 0.1, 1e-12);
}

TEST(Kinematics, ValidateConfiguration) {
  const auto& m = test::centauro();
  Eigen::VectorXd q = m.referencePosture("homing_nominal");
  EXPECT_NO_THROW(validateConfiguration(m, q, "q"));
  test::expectError([&] { validateConfiguration(m, q.head(10), "start"); }, {"start", "46", "10"});
  Eigen::VectorXd bad = q;
  bad[12] = std::nan("");
  test::expectError([&] { validateConfiguration(m, bad, "q"); }, {"entry 12"});
  bad = q;
  bad[3] = 0.5;
  test::expectError([&] { validateConfiguration(m, bad, "q"); }, {"quaternion", "root_joint"});
}

}  // namespace
}  // namespace nspg
