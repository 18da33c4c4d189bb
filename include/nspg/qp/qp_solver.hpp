#pragma once
/// \file qp/qp_solver.hpp
/// One small interface for the dense QPs nspg solves (IK steps, centroidal statics):
///
///   min_x ½ xᵀ H x + gᵀ x   s.t.   lb ≤ x ≤ ub,   lbA ≤ A x ≤ ubA
///
/// An equality row has lbA = ubA; ±infinity marks a missing bound. A solver is created for
/// fixed sizes (n variables, m general constraints), keeps its workspace between calls,
/// warm-starts from the previous solution when the sizes are unchanged, and does not
/// allocate in solve().

#include <Eigen/Core>
#include <memory>
#include <string>

namespace nspg {

enum class QpBackend { QpOases, ProxQp, Eiquadprog };

enum class QpStatus { Solved, MaxIterations, Infeasible, Failed };

struct QpSettings {
  int max_iterations = 1000;
  double tolerance = 1e-9;
  bool warm_start = true;
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;

  int numVariables() const { return n_; }
  int numConstraints() const { return m_; }

  /// Solves the QP; `x` (size n) receives the solution. H must be symmetric positive
  /// (semi-)definite; A is m x n. Returns the status; x is meaningful only when Solved.
  virtual QpStatus solve(
      const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
      const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& lbA,
      const Eigen::Ref<const Eigen::VectorXd>& ubA, const Eigen::Ref<const Eigen::VectorXd>& lb,
      const Eigen::Ref<const Eigen::VectorXd>& ub, Eigen::Ref<Eigen::VectorXd> x) = 0;

  /// Forgets the warm start (the next solve is cold).
  virtual void reset() = 0;

  virtual QpBackend backend() const = 0;

 protected:
  QpSolver(int n, int m, const QpSettings& s) : n_(n), m_(m), settings_(s) {}
  int n_, m_;
  QpSettings settings_;
};

/// Creates a solver for n variables and m general constraints.
std::unique_ptr<QpSolver> makeQpSolver(QpBackend backend, int n, int m,
                                       const QpSettings& settings = {});

const char* toString(QpBackend backend);
/// "qpoases", "proxqp", "eiquadprog"; throws nspg::Error listing them when unknown.
QpBackend qpBackendFromString(const std::string& name);
const char* toString(QpStatus status);

}  // namespace nspg
