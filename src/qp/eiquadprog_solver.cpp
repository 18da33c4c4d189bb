/// eiquadprog (Goldfarb-Idnani dual active set, EiquadprogFast) backend of QpSolver.
///
/// eiquadprog solves  min ½xᵀHx + g0ᵀx  s.t.  CE x + ce0 = 0,  CI x + ci0 ≥ 0.  Each row of
/// lbA ≤ Ax ≤ ubA and each bound lb ≤ x ≤ ub becomes an equality when its two sides are equal,
/// else one inequality per finite side (A_i x − lbA_i ≥ 0, −A_i x + ubA_i ≥ 0); infinite sides
/// are dropped. CI has the maximal 2(m + n) rows from construction: the rows left unused are
/// padded with 0·x + 1 ≥ 0, never violated, so the inequality count (and eiquadprog's own
/// workspace) never changes. CE is sized to the number of equalities, which eiquadprog needs
/// exactly (a padded equality would be linearly dependent): it is reallocated only when that
/// number changes between calls.
///
/// H must be positive definite (eiquadprog factorizes it); otherwise solve() returns Failed.
/// eiquadprog has no warm start: every solve is cold and reset() has nothing to drop.

#include <eiquadprog/eiquadprog-fast.hpp>

#include <cmath>
#include <memory>

#include "nspg/qp/qp_solver.hpp"
#include "qp/qp_detail.hpp"

namespace nspg {
namespace detail {

namespace {

namespace eq = eiquadprog::solvers;

class EiquadprogSolver final : public QpSolver {
 public:
  EiquadprogSolver(int n, int m, const QpSettings& s)
      : QpSolver(n, m, s),
        H_(n, n),
        g_(n),
        CE_(0, n),
        ce0_(0),
        CI_(2 * (m + n), n),
        ci0_(2 * (m + n)),
        x_(n),
        llt_(n) {
    qp_.setMaxIter(s.max_iterations);
    qp_.reset(static_cast<size_t>(n), 0, static_cast<size_t>(2 * (m + n)));
  }

  QpStatus solve(
      const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
      const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lbA,
      const Eigen::Ref<const Eigen::VectorXd>& ubA, const Eigen::Ref<const Eigen::VectorXd>& lb,
      const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> x) override {
    checkQpSizes("eiquadprog", n_, m_, H, g, A, lbA, ubA, lb, ub, x);
    H_ = H;
    g_ = g;
    llt_.compute(H_);
    if (llt_.info() != Eigen::Success) return QpStatus::Failed;  // not positive definite

    // Count the equalities first: CE must have exactly that many rows.
    int n_eq = 0;
    for (int i = 0; i < m_; ++i) n_eq += isEquality(lbA[i], ubA[i]);
    for (int j = 0; j < n_; ++j) n_eq += isEquality(lb[j], ub[j]);
    if (CE_.rows() != n_eq) {
      CE_.resize(n_eq, n_);
      ce0_.resize(n_eq);
    }

    int ie = 0, ii = 0;
    auto addRow = [&](const auto& row, double lo, double hi) {
      if (isEquality(lo, hi)) {
        CE_.row(ie) = row;
        ce0_[ie++] = -lo;
        return;
      }
      if (std::isfinite(lo)) {
        CI_.row(ii) = row;
        ci0_[ii++] = -lo;
      }
      if (std::isfinite(hi)) {
        CI_.row(ii) = -row;
        ci0_[ii++] = hi;
      }
    };
    for (int i = 0; i < m_; ++i) addRow(A.row(i), lbA[i], ubA[i]);
    for (int j = 0; j < n_; ++j) addUnitRow(j, lb[j], ub[j], ie, ii);
    const int n_in = ii;
    CI_.bottomRows(CI_.rows() - n_in).setZero();
    ci0_.tail(ci0_.size() - n_in).setOnes();

    const eq::EiquadprogFast_status st = qp_.solve_quadprog(H_, g_, CE_, ce0_, CI_, ci0_, x_);
    const QpStatus status = toStatus(st);
    if (status == QpStatus::Solved) x = x_;
    return status;
  }

  void reset() override {}

  QpBackend backend() const override { return QpBackend::Eiquadprog; }

 private:
  static bool isEquality(double lo, double hi) { return std::isfinite(lo) && lo == hi; }

  // Rows of the bound lo ≤ x_j ≤ hi (a unit row e_j).
  void addUnitRow(int j, double lo, double hi, int& ie, int& ii) {
    if (isEquality(lo, hi)) {
      CE_.row(ie).setZero();
      CE_(ie, j) = 1.0;
      ce0_[ie++] = -lo;
      return;
    }
    if (std::isfinite(lo)) {
      CI_.row(ii).setZero();
      CI_(ii, j) = 1.0;
      ci0_[ii++] = -lo;
    }
    if (std::isfinite(hi)) {
      CI_.row(ii).setZero();
      CI_(ii, j) = -1.0;
      ci0_[ii++] = hi;
    }
  }

  static QpStatus toStatus(eq::EiquadprogFast_status st) {
    switch (st) {
      case eq::EIQUADPROG_FAST_OPTIMAL:
        return QpStatus::Solved;
      case eq::EIQUADPROG_FAST_MAX_ITER_REACHED:
        return QpStatus::MaxIterations;
      // eiquadprog reports an infeasible problem as INFEASIBLE or, when no primal or dual step
      // can restore a violated constraint (the dual is unbounded), as UNBOUNDED.
      case eq::EIQUADPROG_FAST_INFEASIBLE:
      case eq::EIQUADPROG_FAST_UNBOUNDED:
        return QpStatus::Infeasible;
      case eq::EIQUADPROG_FAST_REDUNDANT_EQUALITIES:
        return QpStatus::Failed;
    }
    return QpStatus::Failed;
  }

  eq::EiquadprogFast qp_;
  Eigen::MatrixXd H_;
  Eigen::VectorXd g_;
  Eigen::MatrixXd CE_;
  Eigen::VectorXd ce0_;
  Eigen::MatrixXd CI_;
  Eigen::VectorXd ci0_;
  Eigen::VectorXd x_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace

std::unique_ptr<QpSolver> makeEiquadprogSolver(int n, int m, const QpSettings& settings) {
  return std::make_unique<EiquadprogSolver>(n, m, settings);
}

}  // namespace detail
}  // namespace nspg
