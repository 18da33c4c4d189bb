// The segment interpolation (Appendix A) against its definition: end points reached exactly,
// zero end velocities, the velocity the derivative of the configuration (central finite
// differences on the manifold), velocity limits respected and reached by the limiting joint,
// the base's path the SE(3) geodesic (its midpoint composed with itself is the end), and
// samples projected back onto the contacts.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "nspg/error.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/kinematics.hpp"
#include "nspg/trajectory/contact_projection.hpp"
#include "nspg/trajectory/cubic_segment.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

double manifoldDistance(const RobotModel& m, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d;
  difference(m, a, b, d);
  return d.lpNorm<Eigen::Infinity>();
}

/// Talos's half_sitting and a posture 0.6 rad away on every arm joint, the base turned and
/// moved: a segment touching every kind of coordinate.
struct TalosSegment {
  const RobotModel& m = talos();
  Eigen::VectorXd q0 = m.referencePosture("half_sitting"), q1 = q0;
  TalosSegment() {
    for (const char* j : {"arm_left_1_joint", "arm_left_4_joint", "arm_right_2_joint",
                          "torso_1_joint", "head_2_joint"}) {
      const int k = m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex(j))];
      q1[k] += 0.3;
    }
    q1.head<3>() += Eigen::Vector3d(0.4, -0.2, -0.05);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
    Eigen::Quaterniond r(q1[6], q1[3], q1[4], q1[5]);
    r = turn * r;
    q1.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  }
};

TEST(CubicSegment, EndsExactlyAtRestAndIsTheDerivativeOfItsPath) {
  TalosSegment s;
  const double T = minimumCubicDuration(s.m, s.q0, s.q1);
  ASSERT_GT(T, 0);
  const CubicSegment seg(s.m, s.q0, s.q1, T);
  Eigen::VectorXd q, v, qa, qb, fd;
  seg.configuration(0, q);
  EXPECT_EQ(q, s.q0);
  seg.configuration(T, q);
  EXPECT_EQ(q, s.q1);
  seg.configuration(T * (1 - 1e-12), q);
  EXPECT_LT(manifoldDistance(s.m, q, s.q1), 1e-9);
  seg.velocity(0, v);
  EXPECT_EQ(v.norm(), 0);
  seg.velocity(T, v);
  EXPECT_EQ(v.norm(), 0);
  const double h = 1e-6 * T;
  for (double f : {1e-3, 0.1, 0.37, 0.5, 0.81, 0.999}) {
    seg.configuration(f * T - h, qa);
    seg.configuration(f * T + h, qb);
    difference(s.m, qa, qb, fd);
    fd /= 2 * h;
    seg.configuration(f * T, q);
    seg.velocity(f * T, v);
    // v is the tangent at q0 carried along; on the base the geodesic's tangent is the same
    // in the moving frame (exp of a multiple of one twist), so it matches at every t.
    EXPECT_LT((fd - v).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + v.lpNorm<Eigen::Infinity>()))
        << "t = " << f << " T";
  }
}

TEST(CubicSegment, TheSmallestDurationKeepsEveryJointWithinItsLimitAndReachesOne) {
  TalosSegment s;
  const Eigen::VectorXd& vmax = s.m.velocityLimits();
  for (double factor : {1.0, 2.5}) {
    const double T = minimumCubicDuration(s.m, s.q0, s.q1, factor);
    const CubicSegment seg(s.m, s.q0, s.q1, T);
    double worst = 0;  // the largest |v_k| / v̄_k over the samples
    Eigen::VectorXd v;
    for (int i = 0; i <= 1000; ++i) {
      seg.velocity(T * i / 1000.0, v);
      for (int k = 6; k < s.m.nv(); ++k) {
        ASSERT_LE(std::abs(v[k]), vmax[k] * (1 + 1e-12)) << "tangent " << k;
        worst = std::max(worst, std::abs(v[k]) / vmax[k]);
      }
    }
    EXPECT_NEAR(worst, 1.0 / factor, 1e-9);  // at t = T/2 the limiting joint is at v̄ / factor
  }
  EXPECT_EQ(minimumCubicDuration(s.m, s.q0, s.q0), 0.0);
  EXPECT_THROW(minimumCubicDuration(s.m, s.q0, s.q1, 0.5), Error);
  EXPECT_THROW(CubicSegment(s.m, s.q0, s.q1, -1.0), Error);
  EXPECT_THROW(CubicSegment(s.m, s.q0, Eigen::VectorXd::Zero(3), 1.0), Error);
}

TEST(CubicSegment, TheBaseFollowsTheSE3Geodesic) {
  TalosSegment s;
  Eigen::VectorXd q1 = s.q0;
  q1.head<7>() = s.q1.head<7>();  // the base alone moves
  Eigen::VectorXd q0 = s.q0;
  q0.head<7>() << 0, 0, 0, 0, 0, 0, 1;  // from the identity
  q1.head<3>() -= s.q0.head<3>();
  const CubicSegment seg(s.m, q0, q1, 1.0);
  Eigen::VectorXd mid;
  seg.configuration(0.5, mid);  // s(½) = ½: the geodesic's midpoint M, with M·M = M1
  const Eigen::Quaterniond r(mid[6], mid[3], mid[4], mid[5]);
  const Eigen::Vector3d p = mid.head<3>();
  const Eigen::Quaterniond r1(q1[6], q1[3], q1[4], q1[5]);
  EXPECT_LT((r * r).angularDistance(r1), 1e-12);
  EXPECT_LT((r * p + p - q1.head<3>()).norm(), 1e-12);
  // not the straight line: the screw motion bends the base's path
  EXPECT_GT((p - 0.5 * q1.head<3>()).norm(), 1e-3);
}

TEST(ContactProjection, SamplesDriftAndAreProjectedBackOntoTheContacts) {
  const RobotModel& m = talos();
  // Two postures on the same two feet: standing, and crouched with the torso turned.
  const Eigen::VectorXd hs = m.referencePosture("half_sitting");
  const Stance stance = solesAt(m, hs, {"left_sole_link", "right_sole_link"});
  HierarchicalIK ik(m);
  Eigen::VectorXd ref = hs;
  auto add = [&](const char* joint, double v) {
    ref[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex(joint))]] += v;
  };
  for (const char* side : {"left", "right"}) {
    const std::string leg = std::string("leg_") + side + "_";
    add((leg + "3_joint").c_str(), -0.4);  // hip pitch
    add((leg + "4_joint").c_str(), 0.8);   // knee
    add((leg + "5_joint").c_str(), -0.4);  // ankle pitch
  }
  add("torso_1_joint", 0.5);
  const IKResult a = ik.solve(stance, hs, hs);
  const IKResult b = ik.solve(stance, hs, ref);
  ASSERT_TRUE(a.contacts_met && b.contacts_met);
  ASSERT_GT(manifoldDistance(m, a.q, b.q), 0.3);
  const CubicSegment seg(m, a.q, b.q, minimumCubicDuration(m, a.q, b.q));
  ContactProjection projection(m);
  double drift = 0;
  Eigen::VectorXd q;
  for (int i = 1; i < 10; ++i) {
    seg.configuration(seg.duration() * i / 10.0, q);
    drift = std::max(drift, ik.evaluate(stance, q).worst_position);
    const IKResult& p = projection.project(stance, q);
    EXPECT_TRUE(p.contacts_met) << "sample " << i << ": " << p.message;
    EXPECT_LE(p.worst_position, 1e-5);
    EXPECT_LT(manifoldDistance(m, p.q, q), 0.05);  // a correction, not another posture
  }
  EXPECT_GT(drift, 1e-4);  // the interpolated joints alone do drift the feet
}

}  // namespace
}  // namespace nspg::test
