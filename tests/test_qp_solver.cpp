// The three QpSolver backends on small QPs whose solutions are known in closed form.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/qp/qp_solver.hpp"

#include "alloc_counter.hpp"

namespace nspg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Qp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd lbA, ubA, lb, ub;

  Qp(int n, int m)
      : H(Eigen::MatrixXd::Identity(n, n)),
        g(Eigen::VectorXd::Zero(n)),
        A(Eigen::MatrixXd::Zero(m, n)),
        lbA(Eigen::VectorXd::Constant(m, -kInf)),
        ubA(Eigen::VectorXd::Constant(m, kInf)),
        lb(Eigen::VectorXd::Constant(n, -kInf)),
        ub(Eigen::VectorXd::Constant(n, kInf)) {}
  int n() const { return static_cast<int>(g.size()); }
  int m() const { return static_cast<int>(lbA.size()); }
};

QpStatus solve(QpSolver& s, const Qp& qp, Eigen::VectorXd& x) {
  x.setConstant(qp.n(), std::numeric_limits<double>::quiet_NaN());
  return s.solve(qp.H, qp.g, qp.A, qp.lbA, qp.ubA, qp.lb, qp.ub, x);
}

/// A fixed, well-conditioned positive definite matrix.
Eigen::MatrixXd spd(int n) {
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = std::sin(1.0 + i * 3.0 + j * 7.0);
  return M * M.transpose() + Eigen::MatrixXd::Identity(n, n);
}

class QpSolverTest : public ::testing::TestWithParam<QpBackend> {};

TEST_P(QpSolverTest, UnconstrainedIsMinusHInverseG) {
  for (int m : {0, 2}) {  // without rows, and with rows whose bounds are all infinite
    Qp qp(4, m);
    qp.H = spd(4);
    qp.g << 1.0, -2.0, 0.5, 3.0;
    if (m > 0) qp.A.setOnes();
    const Eigen::VectorXd expected = -qp.H.ldlt().solve(qp.g);
    auto s = makeQpSolver(GetParam(), 4, m);
    Eigen::VectorXd x;
    ASSERT_EQ(solve(*s, qp, x), QpStatus::Solved) << "m = " << m;
    EXPECT_LT((x - expected).norm(), 1e-6) << "m = " << m << ": x = " << x.transpose();
  }
}

TEST_P(QpSolverTest, ActiveBoundsClampTheProjection) {
  // min ½‖x − a‖², −1 ≤ x ≤ 1: x = clamp(a).
  Qp qp(3, 0);
  const Eigen::Vector3d a(2.0, -3.0, 0.5);
  qp.g = -a;
  qp.lb.setConstant(-1.0);
  qp.ub.setConstant(1.0);
  auto s = makeQpSolver(GetParam(), 3, 0);
  Eigen::VectorXd x;
  ASSERT_EQ(solve(*s, qp, x), QpStatus::Solved);
  EXPECT_LT((x - Eigen::Vector3d(1.0, -1.0, 0.5)).norm(), 1e-6) << x.transpose();
}

TEST_P(QpSolverTest, EqualityAndActiveInequality) {
  // min ½‖x‖² s.t. x1 + x2 + x3 = 3, x1 − x2 ≥ 1. KKT: x = λ(1,1,1) + ν(1,−1,0) with
  // 3λ = 3 and 2ν = 1 (the inequality is active): x = (1.5, 0.5, 1).
  Qp qp(3, 2);
  qp.A << 1, 1, 1, 1, -1, 0;
  qp.lbA << 3, 1;
  qp.ubA << 3, kInf;
  auto s = makeQpSolver(GetParam(), 3, 2);
  Eigen::VectorXd x;
  ASSERT_EQ(solve(*s, qp, x), QpStatus::Solved);
  EXPECT_LT((x - Eigen::Vector3d(1.5, 0.5, 1.0)).norm(), 1e-6) << x.transpose();

  // Without the inequality's effect (bound far away) the equality alone gives (1, 1, 1).
  qp.lbA[1] = -10.0;
  ASSERT_EQ(solve(*s, qp, x), QpStatus::Solved);
  EXPECT_LT((x - Eigen::Vector3d(1.0, 1.0, 1.0)).norm(), 1e-6) << x.transpose();
}

TEST_P(QpSolverTest, UpperRowBoundAndFixedVariable) {
  // min ½‖x − (3, 3, 0)‖² s.t. x1 + x2 ≤ 2, x3 fixed to 0.25 by lb = ub: x = (1, 1, 0.25).
  Qp qp(3, 1);
  qp.g << -3, -3, 0;
  qp.A << 1, 1, 0;
  qp.ubA << 2;
  qp.lb[2] = qp.ub[2] = 0.25;
  auto s = makeQpSolver(GetParam(), 3, 1);
  Eigen::VectorXd x;
  ASSERT_EQ(solve(*s, qp, x), QpStatus::Solved);
  EXPECT_LT((x - Eigen::Vector3d(1.0, 1.0, 0.25)).norm(), 1e-6) << x.transpose();
}

TEST_P(QpSolverTest, InfeasibleIsNotSolvedAndTheSolverRecovers) {
  // x1 + x2 ≥ 3 with 0 ≤ x ≤ 1 has no solution.
  Qp bad(2, 1);
  bad.A << 1, 1;
  bad.lbA << 3;
  bad.lb.setZero();
  bad.ub.setOnes();
  auto s = makeQpSolver(GetParam(), 2, 1);
  Eigen::VectorXd x;
  const QpStatus st = solve(*s, bad, x);
  EXPECT_NE(st, QpStatus::Solved) << toString(st);

  // Two contradicting equality rows.
  Qp bad_eq(2, 2);
  bad_eq.A << 1, 0, 1, 0;
  bad_eq.lbA << 1, 2;
  bad_eq.ubA << 1, 2;
  auto s2 = makeQpSolver(GetParam(), 2, 2);
  const QpStatus st2 = solve(*s2, bad_eq, x);
  EXPECT_NE(st2, QpStatus::Solved) << toString(st2);

  // The same solver object then solves a feasible problem of the same size.
  Qp good = bad;
  good.lbA << 1.5;
  good.g << -1, 0;
  ASSERT_EQ(solve(*s, good, x), QpStatus::Solved);
  // min ½‖x‖² − x1, x1 + x2 ≥ 1.5, 0 ≤ x ≤ 1: x1 = 1 (bound), x2 = 0.5 (row).
  EXPECT_LT((x - Eigen::Vector2d(1.0, 0.5)).norm(), 1e-6) << x.transpose();
}

TEST_P(QpSolverTest, WarmStartGivesTheColdAnswer) {
  // A sequence of neighbouring QPs (H, g, A and bounds all moving): the warm-started solver,
  // a fresh solver per QP, and the warm solver after reset() must agree.
  const int n = 6, m = 4;
  auto warm = makeQpSolver(GetParam(), n, m);
  Eigen::VectorXd xw, xc, xr;
  for (int k = 0; k < 20; ++k) {
    const double t = 0.05 * k;
    Qp qp(n, m);
    qp.H = spd(n) + t * Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) qp.g[i] = std::cos(1.0 + i + t) * 3.0;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) qp.A(i, j) = std::sin(2.0 * i + j + t);
    qp.lbA.setConstant(-0.5 - t);
    qp.ubA.setConstant(0.5);
    qp.lb.setConstant(-1.0);
    qp.ub.setConstant(1.0 - 0.02 * k);
    ASSERT_EQ(solve(*warm, qp, xw), QpStatus::Solved) << "k = " << k;
    auto cold = makeQpSolver(GetParam(), n, m);
    ASSERT_EQ(solve(*cold, qp, xc), QpStatus::Solved) << "k = " << k;
    EXPECT_LT((xw - xc).norm(), 1e-6) << "k = " << k;
    // The answer is a constrained minimizer: the rows and bounds hold.
    const Eigen::VectorXd Ax = qp.A * xw;
    EXPECT_TRUE((Ax.array() >= qp.lbA.array() - 1e-7).all() &&
                (Ax.array() <= qp.ubA.array() + 1e-7).all())
        << "k = " << k;
    EXPECT_TRUE((xw.array() >= qp.lb.array() - 1e-7).all() &&
                (xw.array() <= qp.ub.array() + 1e-7).all())
        << "k = " << k;
    if (k % 5 == 4) {
      warm->reset();
      ASSERT_EQ(solve(*warm, qp, xr), QpStatus::Solved) << "k = " << k;
      EXPECT_LT((xr - xc).norm(), 1e-6) << "k = " << k;
    }
  }
}

TEST_P(QpSolverTest, RepeatedSolvesDoNotAllocate) {
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  const int n = 12, m = 20;
  auto s = makeQpSolver(GetParam(), n, m);
  Qp qp(n, m);
  qp.H = spd(n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) qp.A(i, j) = std::sin(1.0 + 3.0 * i + j);
  qp.ubA.setConstant(0.3);
  qp.lb.setConstant(-1.0);
  qp.ub.setConstant(1.0);
  Eigen::VectorXd x(n);
  for (int k = 0; k < 3; ++k) {  // first calls may set the solver up
    qp.g.setConstant(1.0 + 0.1 * k);
    ASSERT_EQ(s->solve(qp.H, qp.g, qp.A, qp.lbA, qp.ubA, qp.lb, qp.ub, x), QpStatus::Solved);
  }
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10; ++k) {
    qp.g.setConstant(1.3 + 0.01 * k);
    qp.H(0, 0) += 0.01;  // the matrices change too
    if (s->solve(qp.H, qp.g, qp.A, qp.lbA, qp.ubA, qp.lb, qp.ub, x) != QpStatus::Solved) break;
  }
  g_counting = false;
  const long allocations = g_allocations;
  if (GetParam() == QpBackend::QpOases) {
    // qpOASES allocates inside the library: SQProblem::hotstart copies its Bounds and
    // Constraints objects and its homotopy steps allocate their work vectors (about 55 small
    // arrays per solve here). The wrapper itself adds none; this bounds the library's share so
    // that a regression (a copy of H or A per call, a leak) shows.
    EXPECT_LE(allocations, 10 * 80) << "allocations in 10 qpOASES solves";
    RecordProperty("qpoases_allocations_per_solve", std::to_string(allocations / 10));
  } else {
    EXPECT_EQ(allocations, 0) << "allocations in 10 solves";
  }
}

TEST_P(QpSolverTest, WrongSizesThrow) {
  auto s = makeQpSolver(GetParam(), 3, 1);
  Qp qp(3, 1);
  Eigen::VectorXd x(3);
  Eigen::VectorXd g2 = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(s->solve(qp.H, g2, qp.A, qp.lbA, qp.ubA, qp.lb, qp.ub, x), Error);
  Eigen::MatrixXd A2 = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THROW(s->solve(qp.H, qp.g, A2, qp.lbA, qp.ubA, qp.lb, qp.ub, x), Error);
  Eigen::VectorXd x2(2);
  EXPECT_THROW(s->solve(qp.H, qp.g, qp.A, qp.lbA, qp.ubA, qp.lb, qp.ub, x2), Error);
  EXPECT_EQ(s->numVariables(), 3);
  EXPECT_EQ(s->numConstraints(), 1);
  EXPECT_EQ(s->backend(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Backends, QpSolverTest,
                         ::testing::Values(QpBackend::QpOases, QpBackend::ProxQp,
                                           QpBackend::Eiquadprog),
                         [](const ::testing::TestParamInfo<QpBackend>& info) {
                           return std::string(toString(info.param));
                         });

TEST(QpSolver, EiquadprogRejectsASemidefiniteHessian) {
  auto s = makeQpSolver(QpBackend::Eiquadprog, 2, 0);
  Qp qp(2, 0);
  qp.H << 1, 0, 0, 0;
  qp.lb.setConstant(-1.0);
  qp.ub.setConstant(1.0);
  Eigen::VectorXd x;
  EXPECT_EQ(solve(*s, qp, x), QpStatus::Failed);
}

TEST(QpSolver, BackendNames) {
  for (QpBackend b : {QpBackend::QpOases, QpBackend::ProxQp, QpBackend::Eiquadprog})
    EXPECT_EQ(qpBackendFromString(toString(b)), b);
  try {
    qpBackendFromString("osqp");
    FAIL() << "no exception";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("osqp"), std::string::npos) << msg;
    EXPECT_NE(msg.find("qpoases"), std::string::npos) << msg;
    EXPECT_NE(msg.find("eiquadprog"), std::string::npos) << msg;
  }
  EXPECT_THROW(makeQpSolver(QpBackend::QpOases, 0, 1), Error);
  EXPECT_THROW(makeQpSolver(QpBackend::ProxQp, 2, -1), Error);
  EXPECT_STREQ(toString(QpStatus::Infeasible), "infeasible");
}

}  // namespace
}  // namespace nspg
