#pragma once
// A contact task's rows against central differences on the manifold (test_ik, test_ball_feet).

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "nspg/collision/robot.hpp"
#include "nspg/ik/contact_task.hpp"

namespace nspg::test {

/// e = target − value, so de/dq = −J: every column of J at q against (e(q − h v) − e(q + h v))
/// / 2h, v the k-th tangent direction, to 1e-6. Leaves `d` at q's kinematics.
inline void expectRowsAreTheDerivative(const Robot& m, RobotData& d, ContactTask& task,
                                       const Eigen::VectorXd& q) {
  const Eigen::Index rows = task.rows();
  Eigen::VectorXd e(rows), ep(rows), em(rows);
  Eigen::MatrixXd J(rows, m.nv()), Jt(rows, m.nv());
  computeFrameJacobians(m, d, q);
  task.compute(m, d, e, J);
  const double h = 1e-6;
  Eigen::VectorXd qp, qm;
  for (int k = 0; k < m.nv(); ++k) {
    const Eigen::VectorXd v = Eigen::VectorXd::Unit(m.nv(), k);
    integrate(m, q, v, h, qp);
    integrate(m, q, v, -h, qm);
    computeFrameJacobians(m, d, qp);
    task.compute(m, d, ep, Jt);
    computeFrameJacobians(m, d, qm);
    task.compute(m, d, em, Jt);
    const Eigen::VectorXd fd = -(ep - em) / (2 * h);
    EXPECT_LT((fd - J.col(k)).norm(), 1e-6)
        << "column " << k << ": " << fd.transpose() << " vs " << J.col(k).transpose();
  }
  computeFrameJacobians(m, d, q);
}

}  // namespace nspg::test
