#pragma once
#include <cmath>

namespace nspg {

namespace detail {
void fillRandomJointsFromUniform(const RobotModel& model, const double* u, Eigen::VectorXd& q);
}

template <class Uniform01>
Eigen::VectorXd randomConfiguration(const RobotModel& model, Uniform01&& u01) {
  Eigen::VectorXd u(model.nq());
  for (int i = 0; i < model.nq(); ++i) u[i] = u01();
  Eigen::VectorXd q;
  detail::fillRandomJointsFromUniform(model, u.data(), q);
  return q;
}

}  // namespace nspg
