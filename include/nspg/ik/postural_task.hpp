#pragma once
/// \file ik/postural_task.hpp
/// PosturalTask (paper Eqs. 10–11): tracks a reference configuration q_r with the whole
/// tangent space, the base included. Desired step Δq_d = λ_v (q_r ⊖ q), J = I (nv x nv):
/// radians for joints, metres and radians for the base. It sits below the contact tasks.

#include <Eigen/Core>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

class PosturalTask {
 public:
  explicit PosturalTask(const RobotModel& model) : dq_(model.nv()) {}

  /// Δq_d = gain · (q_ref ⊖ q).
  const Eigen::VectorXd& desiredStep(const RobotModel& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& q_ref, double gain);

 private:
  Eigen::VectorXd dq_;
};

}  // namespace nspg
