#include "nspg/qp/qp_solver.hpp"

#include <string>

#include "nspg/core/error.hpp"
#include "qp/qp_detail.hpp"

namespace nspg {
namespace detail {
void checkQpSizes(const char* backend, int n, int m, const Eigen::Ref<const Eigen::MatrixXd>& H,
                  const Eigen::Ref<const Eigen::VectorXd>& g,
                  const Eigen::Ref<const Eigen::MatrixXd>& A,
                  const Eigen::Ref<const Eigen::VectorXd>& lbA,
                  const Eigen::Ref<const Eigen::VectorXd>& ubA,
                  const Eigen::Ref<const Eigen::VectorXd>& lb,
                  const Eigen::Ref<const Eigen::VectorXd>& ub,
                  const Eigen::Ref<Eigen::VectorXd>& x) {
  auto fail = [&](const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                  Eigen::Index want_cols) {
    throw Error(std::string(backend) + " QP solver (n = " + std::to_string(n) +
                ", m = " + std::to_string(m) + "): " + what + " is " + std::to_string(rows) + "x" +
                std::to_string(cols) + ", expected " + std::to_string(want_rows) + "x" +
                std::to_string(want_cols));
  };
  if (H.rows() != n || H.cols() != n) fail("H", H.rows(), H.cols(), n, n);
  if (g.size() != n) fail("g", g.size(), 1, n, 1);
  if (A.rows() != m || (m > 0 && A.cols() != n)) fail("A", A.rows(), A.cols(), m, n);
  if (lbA.size() != m) fail("lbA", lbA.size(), 1, m, 1);
  if (ubA.size() != m) fail("ubA", ubA.size(), 1, m, 1);
  if (lb.size() != n) fail("lb", lb.size(), 1, n, 1);
  if (ub.size() != n) fail("ub", ub.size(), 1, n, 1);
  if (x.size() != n) fail("x", x.size(), 1, n, 1);
}
}  // namespace detail

std::unique_ptr<QpSolver> makeQpSolver(QpBackend backend, int n, int m,
                                       const QpSettings& settings) {
  if (n <= 0 || m < 0)
    throw Error(std::string("makeQpSolver(") + toString(backend) +
                "): needs n > 0 variables and m >= 0 constraints, got n = " + std::to_string(n) +
                ", m = " + std::to_string(m));
  if (settings.max_iterations <= 0)
    throw Error(std::string("makeQpSolver(") + toString(backend) +
                "): QpSettings::max_iterations must be positive, got " +
                std::to_string(settings.max_iterations));
  if (!(settings.tolerance > 0.0))
    throw Error(std::string("makeQpSolver(") + toString(backend) +
                "): QpSettings::tolerance must be positive, got " +
                std::to_string(settings.tolerance));
  switch (backend) {
    case QpBackend::QpOases:
      return detail::makeQpOasesSolver(n, m, settings);
    case QpBackend::ProxQp:
      return detail::makeProxQpSolver(n, m, settings);
    case QpBackend::Eiquadprog:
      return detail::makeEiquadprogSolver(n, m, settings);
  }
  throw Error("makeQpSolver: unknown QP backend");
}

const char* toString(QpBackend backend) {
  switch (backend) {
    case QpBackend::QpOases:
      return "qpoases";
    case QpBackend::ProxQp:
      return "proxqp";
    case QpBackend::Eiquadprog:
      return "eiquadprog";
  }
  return "unknown";
}

QpBackend qpBackendFromString(const std::string& name) {
  for (QpBackend b : {QpBackend::QpOases, QpBackend::ProxQp, QpBackend::Eiquadprog})
    if (name == toString(b)) return b;
  throw Error("unknown QP backend '" + name + "' (known: qpoases, proxqp, eiquadprog)");
}

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Solved:
      return "solved";
    case QpStatus::MaxIterations:
      return "max iterations";
    case QpStatus::Infeasible:
      return "infeasible";
    case QpStatus::Failed:
      return "failed";
  }
  return "unknown";
}

}  // namespace nspg
