#pragma once
// Private: what the QP backends share.

#include <Eigen/Core>
#include <memory>

#include "nspg/qp/qp_solver.hpp"

namespace nspg::detail {

// Defined in qpoases_solver.cpp, proxqp_solver.cpp and eiquadprog_solver.cpp.
std::unique_ptr<QpSolver> makeQpOasesSolver(int n, int m, const QpSettings& settings);
std::unique_ptr<QpSolver> makeProxQpSolver(int n, int m, const QpSettings& settings);
std::unique_ptr<QpSolver> makeEiquadprogSolver(int n, int m, const QpSettings& settings);

/// Throws nspg::Error when an argument of QpSolver::solve() does not have the sizes the
/// solver was created for.
void checkQpSizes(const char* backend, int n, int m, const Eigen::Ref<const Eigen::MatrixXd>& H,
                  const Eigen::Ref<const Eigen::VectorXd>& g,
                  const Eigen::Ref<const Eigen::MatrixXd>& A,
                  const Eigen::Ref<const Eigen::VectorXd>& lbA,
                  const Eigen::Ref<const Eigen::VectorXd>& ubA,
                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                  const Eigen::Ref<const Eigen::VectorXd>& ub,
                  const Eigen::Ref<Eigen::VectorXd>& x);

}  // namespace nspg::detail
