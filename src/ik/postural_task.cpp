#include "nspg/ik/postural_task.hpp"

#include "nspg/robot/kinematics.hpp"

namespace nspg {

const Eigen::VectorXd& PosturalTask::desiredStep(const RobotModel& model, const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& q_ref, double gain) {
  difference(model, q, q_ref, dq_);  // q_ref ⊖ q
  dq_ *= gain;
  return dq_;
}

}  // namespace nspg
