// Centroidal statics (paper Eq. 14) against cases whose answer is known from mechanics.
// Every "stable" answer is also checked as a certificate, independently of the library: the
// returned wrenches are verified in their cones and the balance residual is recomputed here.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/statics/centroidal_statics.hpp"

#include "alloc_counter.hpp"

namespace nspg {
namespace {

constexpr double kG = 9.81;

Contact point(const std::string& frame, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
              double mu) {
  Contact c;
  c.frame = frame;
  c.type = ContactType::Point;
  c.position = p;
  c.orientation = q;
  c.friction = mu;
  return c;
}

Contact surface(const std::string& frame, const Eigen::Vector3d& p, const Eigen::Quaterniond& q,
                double mu, double X, double Y) {
  Contact c = point(frame, p, q, mu);
  c.type = ContactType::Surface;
  c.half_size = Eigen::Vector2d(X, Y);
  return c;
}

Eigen::Quaterniond rotX(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Eigen::Quaterniond rotY(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
}
Eigen::Quaterniond rotZ(double a) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
const Eigen::Quaterniond kFlat = Eigen::Quaterniond::Identity();
/// A contact on a wall facing −x (its normal, the frame's z, points along −x).
const Eigen::Quaterniond kWallFacingMinusX = rotY(-M_PI / 2);

/// Balance residual vector [Σf + m g; Σ(p − c)×f + Στ] from the returned wrenches.
Eigen::Matrix<double, 6, 1> residual(const Stance& s, const Eigen::Vector3d& com, double mass,
                                     const StaticsResult& r) {
  Eigen::Matrix<double, 6, 1> e;
  e << 0, 0, -mass * kG, 0, 0, 0;
  for (int i = 0; i < s.size(); ++i) {
    const Contact& c = s.contacts[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& w = r.wrenches[static_cast<std::size_t>(i)];
    const Eigen::Vector3d f = w.head<3>();
    e.head<3>() += f;
    e.tail<3>() += (c.position - com).cross(f);
    if (c.type == ContactType::Surface) e.tail<3>() += w.tail<3>();
  }
  return e;
}

/// A stable result is a certificate: wrenches of the right sizes, stacked in F, each in its
/// cone, and balancing gravity about the CoM.
void expectCertificate(const Stance& s, const Eigen::Vector3d& com, double mass,
                       const StaticsResult& r) {
  ASSERT_EQ(static_cast<int>(r.wrenches.size()), s.size());
  ASSERT_EQ(r.F.size(), s.wrenchSize());
  int k = 0;
  for (int i = 0; i < s.size(); ++i) {
    const Contact& c = s.contacts[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& w = r.wrenches[static_cast<std::size_t>(i)];
    ASSERT_EQ(w.size(), c.wrenchSize()) << "contact " << i;
    EXPECT_LT((r.F.segment(k, w.size()) - w).norm(), 1e-12) << "contact " << i;
    k += static_cast<int>(w.size());
    std::string why;
    EXPECT_TRUE(wrenchSatisfiesContact(c, w, 1e-9, &why)) << "contact " << i << ": " << why;
  }
  const Eigen::Matrix<double, 6, 1> e = residual(s, com, mass, r);
  EXPECT_LE(e.head<3>().norm() / (mass * kG), 1e-3);
  EXPECT_LE(e.tail<3>().norm() / (mass * kG), 1e-3);
  EXPECT_NEAR(e.head<3>().norm() / (mass * kG), r.force_residual, 1e-9);
  EXPECT_NEAR(e.tail<3>().norm() / (mass * kG), r.moment_residual, 1e-9);
}

class StaticsTest : public ::testing::TestWithParam<QpBackend> {
 protected:
  StaticsOptions options() const {
    StaticsOptions o;
    o.backend = GetParam();
    return o;
  }
};

// A rigid box on its four bottom corners (point contacts, flat floor).
Stance box(double a, double b, double mu = 0.6) {
  Stance s;
  int i = 0;
  for (double sx : {1.0, -1.0})
    for (double sy : {1.0, -1.0})
      s.contacts.push_back(
          point("corner_" + std::to_string(i++), Eigen::Vector3d(sx * a, sy * b, 0.0), kFlat, mu));
  return s;
}

TEST_P(StaticsTest, BoxOnFourCornersSplitsItsWeightEvenly) {
  const double m = 20.0;
  CentroidalStatics cs(m, options());
  const Stance s = box(0.3, 0.2);
  const Eigen::Vector3d com(0.0, 0.0, 0.25);
  const StaticsResult& r = cs.solve(s, com);
  ASSERT_TRUE(r.solved);
  ASSERT_TRUE(r.stable) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  expectCertificate(s, com, m, r);
  // By symmetry the smallest balancing forces are m g/4 each, vertical.
  for (const auto& w : r.wrenches)
    EXPECT_LE((w - Eigen::Vector3d(0, 0, m * kG / 4)).norm(), 1e-3 * m * kG / 4) << w.transpose();
}

TEST_P(StaticsTest, BoxWithCoMOutsideItsSupportFalls) {
  const double m = 20.0;
  CentroidalStatics cs(m, options());
  const Stance s = box(0.3, 0.2);
  // Just inside the support rectangle: stable (the corners near the CoM carry the load).
  const Eigen::Vector3d inside(0.28, -0.18, 0.25);
  const StaticsResult& in = cs.solve(s, inside);
  ASSERT_TRUE(in.stable) << in.reason;
  expectCertificate(s, inside, m, in);
  // Beyond an edge, at the same height: only a pull on the far corners could hold it.
  for (const Eigen::Vector3d& out :
       {Eigen::Vector3d(0.4, 0.0, 0.25), Eigen::Vector3d(0.0, 0.25, 0.25)}) {
    const StaticsResult& r = cs.solve(s, out);
    EXPECT_TRUE(r.solved);
    EXPECT_FALSE(r.stable) << out.transpose();
    EXPECT_GT(std::max(r.force_residual, r.moment_residual), 1e-3);
    EXPECT_FALSE(r.reason.empty());
  }
}

TEST_P(StaticsTest, BlockOnATiltedPlaneSlidesBeyondTheInscribedPyramid) {
  // One point contact on a plane tilted by θ about x (normal (0, −sin θ, cos θ)), CoM above
  // the contact: only a vertical force balances, and in the contact frame its tangential part
  // over its normal part is tan θ. The inscribed pyramid holds it iff tan θ ≤ μ/√2.
  const double m = 5.0, mu = 0.5;
  const double boundary = std::atan(mu / std::sqrt(2.0));
  CentroidalStatics cs(m, options());
  const Eigen::Vector3d p(0.1, -0.2, 0.3);
  const Eigen::Vector3d com = p + Eigen::Vector3d(0, 0, 0.2);
  for (double delta : {-0.01, 0.01}) {
    Stance s;
    s.contacts.push_back(point("block", p, rotX(boundary + delta), mu));
    const StaticsResult& r = cs.solve(s, com);
    ASSERT_TRUE(r.solved);
    if (delta < 0) {
      EXPECT_TRUE(r.stable) << "theta = boundary - 0.01: " << r.reason;
      expectCertificate(s, com, m, r);
    } else {
      EXPECT_FALSE(r.stable) << "theta = boundary + 0.01";
    }
  }
  // The same slope with the contact frame turned 45° about its normal: the slope direction is
  // then the pyramid's diagonal, which reaches the true cone, so θ up to atan μ holds.
  const double diagonal_boundary = std::atan(mu);
  for (double delta : {-0.01, 0.01}) {
    Stance s;
    s.contacts.push_back(point("block", p, rotX(diagonal_boundary + delta) * rotZ(M_PI / 4), mu));
    const StaticsResult& r = cs.solve(s, com);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.stable, delta < 0) << "diagonal, delta = " << delta << ": " << r.reason;
    if (r.stable) expectCertificate(s, com, m, r);
  }
}

TEST_P(StaticsTest, SurfaceFootHoldsTheCoMOnlyAboveItsSole) {
  // A flat foot of half-sizes X = 0.1 (along x), Y = 0.05 (along y). With one contact the
  // centre of pressure must be under the CoM: CoP = (−τ_y, τ_x)/f_z.
  const double m = 40.0, X = 0.1, Y = 0.05;
  CentroidalStatics cs(m, options());
  Stance s;
  s.contacts.push_back(surface("sole", Eigen::Vector3d(0.5, 0.2, 0.0), kFlat, 0.7, X, Y));
  const Eigen::Vector3d foot = s.contacts[0].position;
  const Eigen::Vector3d inside = foot + Eigen::Vector3d(0.095, -0.046, 0.8);  // near a corner
  const StaticsResult& r = cs.solve(s, inside);
  ASSERT_TRUE(r.stable) << r.reason;
  expectCertificate(s, inside, m, r);
  const Eigen::VectorXd& w = r.wrenches[0];
  EXPECT_NEAR(-w[4] / w[2], 0.095, 1e-4);
  EXPECT_NEAR(w[3] / w[2], -0.046, 1e-4);
  // 5 mm beyond the front edge, beyond a side edge (0.055 > Y, though 0.055 < X: the CoP
  // limits are not swapped), and beyond a corner.
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(0.105, 0.0, 0.8), Eigen::Vector3d(0.0, 0.055, 0.8),
        Eigen::Vector3d(-0.103, -0.052, 0.8)}) {
    const StaticsResult& out = cs.solve(s, foot + d);
    EXPECT_TRUE(out.solved);
    EXPECT_FALSE(out.stable) << "CoM offset " << d.transpose();
  }
}

TEST_P(StaticsTest, YawTorqueBeyondTheCaronBoundIsNotBalanced) {
  // A flat foot at the origin (X = 0.1, Y = 0.05, μ = 0.8, μ' = μ/√2) with the CoM at
  // c = (0.15, 0, 0.9), 0.05 m beyond its front edge, and a hand on a wall in front: a point
  // contact at (0.6, y_h, 1) with normal −x and (almost) no friction, so its force is a push
  // (−h, 0, 0). In units of m g:
  //  - forces: the foot takes f = (h, 0, 1);
  //  - roll: nothing makes a moment about x (the push is horizontal), so τ_x = 0;
  //  - pitch: τ_y = 1·h − 0.15 (hand height times h, minus c_x times the weight), and the CoP
  //    limit |τ_y| ≤ X f_z = 0.1 asks h ∈ [0.05, 0.25];
  //  - yaw: the push, y_h to the side of the CoM, makes a moment y_h·h about z, which only the
  //    foot's yaw torque can cancel: τ_z = −y_h·h.
  // The Caron bound for this wrench is |τ_z| ≤ μ'(X+Y) − Y h − μ'|τ_y|, i.e. 0.516·h for
  // h ≤ 0.15 and less beyond. So balance exists iff y_h ≤ 0.516: y_h only enters the yaw row,
  // and a hand 0.45 to the side is held while one 0.65 to the side is not.
  const double m = 50.0;
  CentroidalStatics cs(m, options());
  const Eigen::Vector3d com(0.15, 0.0, 0.9);
  for (double y_hand : {0.0, 0.45, 0.65, 1.0}) {
    Stance s;
    s.contacts.push_back(surface("foot", Eigen::Vector3d::Zero(), kFlat, 0.8, 0.1, 0.05));
    s.contacts.push_back(point("hand", Eigen::Vector3d(0.6, y_hand, 1.0), kWallFacingMinusX, 1e-3));
    const StaticsResult& r = cs.solve(s, com);
    ASSERT_TRUE(r.solved);
    if (y_hand < 0.516) {
      EXPECT_TRUE(r.stable) << "y_h = " << y_hand << ": " << r.reason;
      expectCertificate(s, com, m, r);
      EXPECT_GT(r.wrenches[1].norm(), 0.049 * m * kG) << "the hand must push";
    } else {
      EXPECT_FALSE(r.stable) << "y_h = " << y_hand;
    }
  }
  // Without the hand the CoM is simply beyond the sole.
  Stance foot_only;
  foot_only.contacts.push_back(surface("foot", Eigen::Vector3d::Zero(), kFlat, 0.8, 0.1, 0.05));
  EXPECT_FALSE(cs.solve(foot_only, com).stable);
}

// Biped-like: a flat left foot, a right foot on a 0.15 m step tilted 10° about y, and two
// hands on a vertical wall in front (normals horizontal, −x). The CoM is 0.25 m ahead of the
// feet's front edge (x = 0.35).
Stance bipedWithHands(bool hands) {
  Stance s;
  s.contacts.push_back(surface("l_sole", Eigen::Vector3d(0.0, 0.1, 0.0), kFlat, 0.6, 0.1, 0.05));
  s.contacts.push_back(surface("r_sole", Eigen::Vector3d(0.25, -0.1, 0.15), rotY(10.0 * M_PI / 180),
                               0.6, 0.1, 0.05));
  if (hands) {
    s.contacts.push_back(point("l_hand", Eigen::Vector3d(0.75, 0.25, 1.2), kWallFacingMinusX, 0.6));
    s.contacts.push_back(
        point("r_hand", Eigen::Vector3d(0.75, -0.25, 1.2), kWallFacingMinusX, 0.6));
  }
  return s;
}

TEST_P(StaticsTest, BipedLeaningOnAWallNeedsItsHands) {
  const double m = 60.0;
  CentroidalStatics cs(m, options());
  const Eigen::Vector3d com(0.6, 0.0, 0.9);
  const Stance with = bipedWithHands(true);
  const StaticsResult& r = cs.solve(with, com);
  ASSERT_TRUE(r.stable) << r.reason;
  expectCertificate(with, com, m, r);
  // The hands push: their normal force points into the robot, along −x in the world.
  for (int i : {2, 3}) EXPECT_LT(r.wrenches[static_cast<std::size_t>(i)][0], -0.02 * m * kG);

  // Without the hands: the feet alone can only exchange horizontal internal forces (at most
  // about (μ/√2 + tan 10°)·m g) over their 0.15 m height difference, which moves the
  // admissible CoM by less than 0.1 m, short of the 0.25 m needed.
  const Stance without = bipedWithHands(false);
  const StaticsResult& r2 = cs.solve(without, com);
  EXPECT_TRUE(r2.solved);
  EXPECT_FALSE(r2.stable);
  // With the CoM back above the feet, the feet alone hold it.
  const Eigen::Vector3d over_feet(0.12, 0.0, 0.9);
  const StaticsResult& r3 = cs.solve(without, over_feet);
  EXPECT_TRUE(r3.stable) << r3.reason;
  expectCertificate(without, over_feet, m, r3);
}

TEST_P(StaticsTest, WarmStartedSolvesMatchFreshOnes) {
  // Repeated solves on one layout (warm) and alternating layouts give what a fresh object
  // gives.
  const double m = 60.0;
  CentroidalStatics warm(m, options());
  const Stance a = bipedWithHands(true), b = bipedWithHands(false);
  for (int k = 0; k < 12; ++k) {
    const Eigen::Vector3d com(0.1 + 0.05 * k, 0.02 * std::sin(k), 0.9);
    const Stance& s = (k % 3 == 2) ? b : a;
    const StaticsResult rw = warm.solve(s, com);  // a copy: the next solve overwrites
    CentroidalStatics fresh(m, options());
    const StaticsResult& rf = fresh.solve(s, com);
    ASSERT_TRUE(rw.solved && rf.solved) << "k = " << k;
    EXPECT_EQ(rw.stable, rf.stable) << "k = " << k;
    EXPECT_NEAR(rw.force_residual, rf.force_residual, 1e-6) << "k = " << k;
    EXPECT_NEAR(rw.moment_residual, rf.moment_residual, 1e-6) << "k = " << k;
    // The minimizer is unique, but only the regularization (1e-6) curves the cost along the
    // internal forces, so a solver that stops on a 1e-9 dual residual (ProxQP) fixes them to
    // about 1e-3 m g only; the active-set solvers land on the same vertex.
    if (GetParam() != QpBackend::ProxQp)
      EXPECT_LT((rw.F - rf.F).norm(), 1e-6 * m * kG) << "k = " << k;
    else
      EXPECT_LT((rw.F - rf.F).norm(), 1e-2 * m * kG) << "k = " << k;
  }
}

TEST_P(StaticsTest, RepeatedSolvesOnOneLayoutDoNotAllocate) {
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  const double m = 60.0;
  CentroidalStatics cs(m, options());
  const Stance s = bipedWithHands(true);
  for (int k = 0; k < 3; ++k) cs.solve(s, Eigen::Vector3d(0.5, 0.0, 0.9));
  long per_solve_max = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d com(0.5 + 0.002 * k, 0.001 * k, 0.9);
    g_allocations = 0;
    g_counting = true;
    const StaticsResult& r = cs.solve(s, com);
    g_counting = false;
    per_solve_max = std::max<long>(per_solve_max, g_allocations);
    ASSERT_TRUE(r.solved);
  }
  if (GetParam() == QpBackend::QpOases)
    EXPECT_LE(per_solve_max, 300) << "qpOASES allocates inside its hotstart (see qp tests)";
  else
    EXPECT_EQ(per_solve_max, 0);
  // An unstable answer (its reason is formatted) allocates nothing either.
  const Stance feet = bipedWithHands(false);
  cs.solve(feet, Eigen::Vector3d(0.6, 0.0, 0.9));
  g_allocations = 0;
  g_counting = true;
  const StaticsResult& r = cs.solve(feet, Eigen::Vector3d(0.61, 0.0, 0.9));
  g_counting = false;
  EXPECT_FALSE(r.stable);
  if (GetParam() != QpBackend::QpOases) {
    EXPECT_EQ(g_allocations, 0);
  }
}

TEST_P(StaticsTest, InfeasibleQpIsReportedNotSolved) {
  // A minimum normal force above the force bound (force_limit = 10 m g per component) leaves
  // the QP without any feasible point: the backend must say so, and no wrench is returned.
  const double m = 20.0;
  CentroidalStatics cs(m, options());
  Stance s = box(0.3, 0.2);
  s.contacts[2].min_normal_force = 20.0 * m * kG;
  const StaticsResult& r = cs.solve(s, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_FALSE(r.solved) << toString(r.qp_status);
  EXPECT_NE(r.qp_status, QpStatus::Solved);
  EXPECT_FALSE(r.stable);
  EXPECT_NE(r.reason.find("not solved"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.F.isZero());
  // The same object then solves the feasible stance of the same layout.
  s.contacts[2].min_normal_force = 0.0;
  const StaticsResult& ok = cs.solve(s, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_TRUE(ok.stable) << ok.reason;
}

INSTANTIATE_TEST_SUITE_P(Backends, StaticsTest,
                         ::testing::Values(QpBackend::QpOases, QpBackend::ProxQp,
                                           QpBackend::Eiquadprog),
                         [](const ::testing::TestParamInfo<QpBackend>& info) {
                           return std::string(toString(info.param));
                         });

TEST(Statics, BackendsAgree) {
  // The QP has a unique minimizer (positive definite Hessian): the three backends must find
  // the same residuals, stable or not.
  const double m = 60.0;
  StaticsOptions o;
  o.backend = QpBackend::QpOases;
  CentroidalStatics qpoases(m, o);
  o.backend = QpBackend::ProxQp;
  CentroidalStatics proxqp(m, o);
  o.backend = QpBackend::Eiquadprog;
  CentroidalStatics eiquadprog(m, o);
  int stable = 0, unstable = 0;
  for (bool hands : {true, false})
    for (int k = 0; k < 10; ++k) {
      const Stance s = bipedWithHands(hands);
      const Eigen::Vector3d com(-0.2 + 0.1 * k, 0.03 * (k % 3 - 1), 0.85);
      const StaticsResult a = qpoases.solve(s, com);
      const StaticsResult b = proxqp.solve(s, com);
      const StaticsResult& c = eiquadprog.solve(s, com);
      ASSERT_TRUE(a.solved && b.solved && c.solved);
      EXPECT_EQ(a.stable, b.stable) << k;
      EXPECT_EQ(a.stable, c.stable) << k;
      EXPECT_NEAR(a.force_residual, b.force_residual, 1e-6) << k;
      EXPECT_NEAR(a.force_residual, c.force_residual, 1e-6) << k;
      EXPECT_NEAR(a.moment_residual, b.moment_residual, 1e-6) << k;
      EXPECT_NEAR(a.moment_residual, c.moment_residual, 1e-6) << k;
      (a.stable ? stable : unstable)++;
    }
  EXPECT_GT(stable, 0);
  EXPECT_GT(unstable, 0);
}

TEST(Statics, BadInputThrows) {
  EXPECT_THROW(CentroidalStatics(0.0), Error);
  EXPECT_THROW(CentroidalStatics(std::nan("")), Error);
  StaticsOptions o;
  o.eps_force = -1.0;
  EXPECT_THROW(CentroidalStatics(10.0, o), Error);
  CentroidalStatics cs(10.0);
  Stance s = box(0.2, 0.2);
  EXPECT_THROW(cs.solve(s, Eigen::Vector3d(0, 0, std::nan(""))), Error);
  s.contacts[1].friction = 0.0;
  EXPECT_THROW(cs.solve(s, Eigen::Vector3d(0, 0, 0.3)), Error);
  const StaticsResult& none = cs.solve(Stance{}, Eigen::Vector3d(0, 0, 0.3));
  EXPECT_FALSE(none.stable);
  EXPECT_FALSE(none.reason.empty());
}

TEST(Statics, NormalForceBoundsAreHonoured) {
  // A box whose corner 0 may carry at most 10 % of the weight, CoM near that corner. Writing
  // the CoM as a convex combination of the corners, corner 0 needs at least 79 % of the
  // weight (and 79 % + λ_3 when corner 3 carries λ_3): unstable at 10 %, stable at 90 %.
  const double m = 20.0;
  CentroidalStatics cs(m);
  Stance s = box(0.3, 0.2);
  const Eigen::Vector3d com(0.25, 0.15, 0.3);  // near corner 0 at (0.3, 0.2)
  s.contacts[0].max_normal_force = 0.1 * m * kG;
  EXPECT_FALSE(cs.solve(s, com).stable);
  s.contacts[0].max_normal_force = 0.9 * m * kG;
  const StaticsResult& r = cs.solve(s, com);
  ASSERT_TRUE(r.stable) << r.reason;
  expectCertificate(s, com, m, r);
  EXPECT_LE(r.wrenches[0][2], 0.9 * m * kG * (1 + 1e-6));
  // A minimum normal force on a far corner is met.
  s.contacts[3].min_normal_force = 0.05 * m * kG;
  const StaticsResult& r2 = cs.solve(s, com);
  ASSERT_TRUE(r2.stable) << r2.reason;
  EXPECT_GE(r2.wrenches[3][2], 0.05 * m * kG * (1 - 1e-6));
}

// --- wrenchSatisfiesContact -----------------------------------------------------------------

TEST(WrenchCone, SumsOfVertexForcesInThePyramidsAreInTheCone) {
  // The Caron et al. cone is the set of wrenches of forces at the rectangle's four corners,
  // each in its pyramid |f_x|, |f_y| ≤ μ' f_z. Random such forces, in a tilted contact frame:
  // their wrench about the centre must pass; the same wrench with τ_z pushed just beyond the
  // bound must fail on the yaw row.
  const double mu = 0.7, X = 0.12, Y = 0.06, mup = mu / std::sqrt(2.0);
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const Contact c = surface("sole", Eigen::Vector3d(1, 2, 3), q, mu, X, Y);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  std::srand(7);
  auto uniform = [] { return 2.0 * std::rand() / RAND_MAX - 1.0; };
  int rejected_yaw = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
    for (double sx : {1.0, -1.0})
      for (double sy : {1.0, -1.0}) {
        const double fz = 1.0 + 50.0 * (uniform() + 1.0);
        // Extreme samples (on the pyramid's edges) half of the time, to reach the boundary.
        const bool edge = trial % 2 == 0;
        const Eigen::Vector3d fi(mup * fz * (edge ? (uniform() > 0 ? 1 : -1) : uniform()),
                                 mup * fz * (edge ? (uniform() > 0 ? 1 : -1) : uniform()), fz);
        f += fi;
        t += Eigen::Vector3d(sx * X, sy * Y, 0.0).cross(fi);
      }
    Eigen::VectorXd w(6);
    w << R * f, R * t;
    std::string why;
    ASSERT_TRUE(wrenchSatisfiesContact(c, w, 1e-9, &why)) << "trial " << trial << ": " << why;
    // Push τ_z beyond the largest admissible value for this (f, τ_x, τ_y).
    const double tau_max = mup * (X + Y) * f.z() - std::abs(Y * f.x() + mup * t.x()) -
                           std::abs(X * f.y() + mup * t.y());
    Eigen::Vector3d t2 = t;
    t2.z() = tau_max + 1e-3 * f.z();
    w << R * f, R * t2;
    if (!wrenchSatisfiesContact(c, w, 1e-9, &why)) {
      EXPECT_NE(why.find("yaw"), std::string::npos) << why;
      ++rejected_yaw;
    }
  }
  EXPECT_EQ(rejected_yaw, 500);
}

TEST(WrenchCone, PointContactChecks) {
  Contact c = point("p", Eigen::Vector3d::Zero(), rotX(0.3), 0.5);
  const Eigen::Matrix3d R = c.rotation();
  const double mup = 0.5 / std::sqrt(2.0);
  std::string why;
  Eigen::VectorXd w(3);
  w = R * Eigen::Vector3d(0.99 * mup * 100, 0.0, 100);
  EXPECT_TRUE(wrenchSatisfiesContact(c, w, 1e-9, &why)) << why;
  w = R * Eigen::Vector3d(0.0, 1.01 * mup * 100, 100);
  EXPECT_FALSE(wrenchSatisfiesContact(c, w, 1e-9, &why));
  EXPECT_NE(why.find("f_y"), std::string::npos) << why;
  w = R * Eigen::Vector3d(0.0, 0.0, -1.0);  // pulling
  EXPECT_FALSE(wrenchSatisfiesContact(c, w, 1e-9, &why));
  c.max_normal_force = 50.0;
  w = R * Eigen::Vector3d(0.0, 0.0, 60.0);
  EXPECT_FALSE(wrenchSatisfiesContact(c, w, 1e-9, &why));
  EXPECT_NE(why.find("max_normal_force"), std::string::npos) << why;
  EXPECT_FALSE(wrenchSatisfiesContact(c, Eigen::VectorXd::Zero(6), 1e-9, &why));
  EXPECT_NE(why.find("components"), std::string::npos) << why;
}

TEST(WrenchCone, CoPLimitsUseTheRightHalfSizes) {
  // X bounds τ_y (a CoP offset along x), Y bounds τ_x.
  const Contact c = surface("s", Eigen::Vector3d::Zero(), kFlat, 1.0, 0.2, 0.05);
  std::string why;
  Eigen::VectorXd w(6);
  w << 0, 0, 100, 0, -0.15 * 100, 0;  // CoP at x = 0.15 < X
  EXPECT_TRUE(wrenchSatisfiesContact(c, w, 1e-9, &why)) << why;
  w << 0, 0, 100, 0.1 * 100, 0, 0;  // CoP at y = 0.1 > Y
  EXPECT_FALSE(wrenchSatisfiesContact(c, w, 1e-9, &why));
  EXPECT_NE(why.find("tau_x"), std::string::npos) << why;
}

}  // namespace
}  // namespace nspg
