/// qpOASES backend of QpSolver: an SQProblem (varying H and A) solved by the online active-set
/// strategy. The first solve (and the first after reset() or a failure) is a cold init(); later
/// solves hotstart() from the previous active set. qpOASES keeps shallow pointers to the
/// row-major buffers and matrix wrappers below, so they live as long as the solver.
///
/// Allocation: nothing is allocated here after construction. qpOASES itself copies its
/// working-set objects (Bounds, Constraints) inside SQProblem::hotstart, which allocates a few
/// small arrays per call; that is inside the library and cannot be avoided from outside.

#include <qpOASES.hpp>

#include <algorithm>
#include <memory>

#include "nspg/qp/qp_solver.hpp"
#include "qp/qp_detail.hpp"

namespace nspg {
namespace detail {

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class QpOasesSolver final : public QpSolver {
 public:
  QpOasesSolver(int n, int m, const QpSettings& s)
      : QpSolver(n, m, s),
        qp_(n, m),
        H_(n, n),
        A_(m, n),
        g_(n),
        lb_(n),
        ub_(n),
        lbA_(m),
        ubA_(m),
        x_(n),
        H_mat_(n, n, n, H_.data()),
        A_mat_(m, n, n, A_.data()) {
    qpOASES::Options options;
    options.setToDefault();
    options.printLevel = qpOASES::PL_NONE;
    qp_.setOptions(options);
    qp_.setPrintLevel(qpOASES::PL_NONE);
  }

  QpStatus solve(
      const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
      const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lbA,
      const Eigen::Ref<const Eigen::VectorXd>& ubA, const Eigen::Ref<const Eigen::VectorXd>& lb,
      const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> x) override {
    checkQpSizes("qpoases", n_, m_, H, g, A, lbA, ubA, lb, ub, x);
    // qpOASES reads dense matrices row-major and takes ±INFTY (1e20) for a missing bound.
    H_ = H;
    if (m_ > 0) A_ = A;
    g_ = g;
    const double inf = qpOASES::INFTY;
    lb_ = lb.cwiseMax(-inf).cwiseMin(inf);
    ub_ = ub.cwiseMax(-inf).cwiseMin(inf);
    lbA_ = lbA.cwiseMax(-inf).cwiseMin(inf);
    ubA_ = ubA.cwiseMax(-inf).cwiseMin(inf);

    qpOASES::returnValue ret = qpOASES::RET_HOTSTART_FAILED;
    if (initialized_ && settings_.warm_start) {
      qpOASES::int_t nwsr = settings_.max_iterations;
      ret = qp_.hotstart(&H_mat_, g_.data(), &A_mat_, lb_.data(), ub_.data(), lbA_.data(),
                         ubA_.data(), nwsr);
    }
    // Cold start: the first call, after reset(), or when the hotstart did not succeed (its
    // homotopy can stop on a problem a fresh init solves, so a failure is only reported cold).
    if (ret != qpOASES::SUCCESSFUL_RETURN) {
      qpOASES::int_t nwsr = settings_.max_iterations;
      ret = qp_.init(&H_mat_, g_.data(), &A_mat_, lb_.data(), ub_.data(), lbA_.data(), ubA_.data(),
                     nwsr);
    }
    const QpStatus status = toStatus(ret);
    initialized_ = status == QpStatus::Solved;
    if (status == QpStatus::Solved) {
      qp_.getPrimalSolution(x_.data());
      x = x_;
    }
    return status;
  }

  void reset() override { initialized_ = false; }

  QpBackend backend() const override { return QpBackend::QpOases; }

 private:
  QpStatus toStatus(qpOASES::returnValue ret) const {
    switch (ret) {
      case qpOASES::SUCCESSFUL_RETURN:
        return qp_.isSolved() ? QpStatus::Solved : QpStatus::Failed;
      case qpOASES::RET_MAX_NWSR_REACHED:
        return QpStatus::MaxIterations;
      case qpOASES::RET_INIT_FAILED_INFEASIBILITY:
      case qpOASES::RET_HOTSTART_STOPPED_INFEASIBILITY:
      case qpOASES::RET_QP_INFEASIBLE:
        return QpStatus::Infeasible;
      default:
        return qp_.isInfeasible() ? QpStatus::Infeasible : QpStatus::Failed;
    }
  }

  qpOASES::SQProblem qp_;
  RowMajorMatrix H_, A_;
  Eigen::VectorXd g_, lb_, ub_, lbA_, ubA_, x_;
  qpOASES::SymDenseMat H_mat_;  // shallow views of H_ and A_ handed to qpOASES
  qpOASES::DenseMatrix A_mat_;
  bool initialized_ = false;
};

}  // namespace

std::unique_ptr<QpSolver> makeQpOasesSolver(int n, int m, const QpSettings& settings) {
  return std::make_unique<QpOasesSolver>(n, m, settings);
}

}  // namespace detail
}  // namespace nspg
