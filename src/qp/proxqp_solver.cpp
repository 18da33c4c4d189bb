/// ProxQP (ProxSuite, dense backend) backend of QpSolver. The QP is posed with no equality
/// block, the m general rows as ProxQP's inequalities l ≤ C x ≤ u (an equality is a row with
/// l = u) and the variable bounds as its box constraints. init() runs once; later solves
/// update() the model and warm-start from the previous primal-dual result.
///
/// The KKT backend is fixed to PrimalDualLDLT. The automatic choice picks PrimalLDLT for
/// these shapes, which forms Cᵀ C / μ: on the statics QP (a Hessian with eigenvalues from
/// 1e-6 to 10) it needed thousands of iterations for 1e-9 (0.3 s per solve instead of 40 µs),
/// and its refactorization allocates a temporary for AᵀA.
///
/// Allocation: ProxQP takes row-major matrix views, so H and A are copied into preallocated
/// row-major buffers (a column-major argument would be copied into a temporary). Its update()
/// evaluates the vectors g, l, u into temporaries; they are written into its (public) model in
/// place instead, and update() only receives the matrices and the box bounds.
/// ProxQP clips ±infinity to ±1e20 itself.
///
/// ProxQP stops on primal and dual residuals; a warm start from a previous solution whose
/// active set no longer holds can meet both with a stale multiplier (complementarity is not in
/// them), so the duality gap is checked as well.

#include <algorithm>
#include <memory>
#include <proxsuite/proxqp/dense/dense.hpp>

#include "nspg/qp/qp_solver.hpp"
#include "qp/qp_detail.hpp"

namespace nspg {
namespace detail {

namespace {

namespace pq = proxsuite::proxqp;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class ProxQpSolver final : public QpSolver {
 public:
  ProxQpSolver(int n, int m, const QpSettings& s)
      : QpSolver(n, m, s),
        qp_(n, 0, m, /*box_constraints=*/true, pq::DenseBackend::PrimalDualLDLT),
        H_(n, n),
        A_(m, n) {
    qp_.settings.eps_abs = s.tolerance;
    qp_.settings.eps_rel = 0.0;
    qp_.settings.max_iter = s.max_iterations;
    qp_.settings.verbose = false;
    qp_.settings.compute_timings = false;
    qp_.settings.check_duality_gap = true;
    qp_.settings.eps_duality_gap_abs = s.tolerance;
    qp_.settings.eps_duality_gap_rel = 0.0;
    qp_.settings.initial_guess = s.warm_start
                                     ? pq::InitialGuessStatus::WARM_START_WITH_PREVIOUS_RESULT
                                     : pq::InitialGuessStatus::NO_INITIAL_GUESS;
  }

  QpStatus solve(
      const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
      const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lbA,
      const Eigen::Ref<const Eigen::VectorXd>& ubA, const Eigen::Ref<const Eigen::VectorXd>& lb,
      const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> x) override {
    checkQpSizes("proxqp", n_, m_, H, g, A, lbA, ubA, lb, ub, x);
    H_ = H;
    if (m_ > 0) A_ = A;
    using OptMat = proxsuite::optional<pq::dense::MatRef<double>>;
    using OptVec = proxsuite::optional<pq::dense::VecRef<double>>;
    const OptMat none_mat = proxsuite::nullopt;
    const OptVec none_vec = proxsuite::nullopt;
    const OptMat C = m_ > 0 ? OptMat(A_) : none_mat;
    const OptVec l = m_ > 0 ? OptVec(lbA) : none_vec;
    const OptVec u = m_ > 0 ? OptVec(ubA) : none_vec;

    const bool warm = initialized_ && settings_.warm_start;
    if (warm) {
      qp_.model.g = g;
      if (m_ > 0) {
        qp_.model.l = lbA;
        qp_.model.u = ubA;
      }
      // The matrices change between calls: re-equilibrate (Ruiz) on the new data.
      qp_.update(OptMat(H_), none_vec, none_mat, none_vec, C, none_vec, none_vec, OptVec(lb),
                 OptVec(ub), /*update_preconditioner=*/true);
    } else {
      qp_.init(OptMat(H_), OptVec(g), none_mat, none_vec, C, l, u, OptVec(lb), OptVec(ub));
    }
    qp_.solve();
    QpStatus status = toStatus(qp_.results.info.status);
    if (warm && status != QpStatus::Solved) {
      // A warm start from a far-away result may stall: a failure is only reported cold.
      qp_.cleanup();
      qp_.init(OptMat(H_), OptVec(g), none_mat, none_vec, C, l, u, OptVec(lb), OptVec(ub));
      qp_.solve();
      status = toStatus(qp_.results.info.status);
    }
    initialized_ = status == QpStatus::Solved;
    if (status == QpStatus::Solved)
      x = qp_.results.x;
    else
      qp_.cleanup();
    return status;
  }

  void reset() override {
    qp_.cleanup();
    initialized_ = false;
  }

  QpBackend backend() const override { return QpBackend::ProxQp; }

 private:
  static QpStatus toStatus(pq::QPSolverOutput out) {
    switch (out) {
      case pq::QPSolverOutput::PROXQP_SOLVED:
        return QpStatus::Solved;
      case pq::QPSolverOutput::PROXQP_MAX_ITER_REACHED:
        return QpStatus::MaxIterations;
      case pq::QPSolverOutput::PROXQP_PRIMAL_INFEASIBLE:
      case pq::QPSolverOutput::PROXQP_SOLVED_CLOSEST_PRIMAL_FEASIBLE:
        return QpStatus::Infeasible;
      case pq::QPSolverOutput::PROXQP_DUAL_INFEASIBLE:  // unbounded below
      case pq::QPSolverOutput::PROXQP_NOT_RUN:
        return QpStatus::Failed;
    }
    return QpStatus::Failed;
  }

  pq::dense::QP<double> qp_;
  RowMajorMatrix H_, A_;
  bool initialized_ = false;
};

}  // namespace

std::unique_ptr<QpSolver> makeProxQpSolver(int n, int m, const QpSettings& settings) {
  return std::make_unique<ProxQpSolver>(n, m, settings);
}

}  // namespace detail
}  // namespace nspg
