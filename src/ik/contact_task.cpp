#include "nspg/ik/contact_task.hpp"

#include <Eigen/Geometry>

namespace nspg {
namespace {

/// log(R) as a rotation vector (axis · angle), robust near 0 and π.
Eigen::Vector3d log3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

}  // namespace

ContactTask::ContactTask(const RobotModel& model, const Contact& contact)
    : frame_(model.frameId(contact.frame)),
      rows_(contact.type == ContactType::Point ? 3 : 6),
      p_d_(contact.position),
      R_d_(contact.rotation()),
      J6_(6, model.nv()) {}

void ContactTask::setTarget(const Contact& contact) {
  p_d_ = contact.position;
  R_d_ = contact.rotation();
}

void ContactTask::compute(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> e,
                          Eigen::Ref<Eigen::MatrixXd> J) {
  const Eigen::Isometry3d T = framePlacement(model, data, frame_);
  frameJacobian(model, data, frame_, J6_);
  e.head<3>() = p_d_ - T.translation();
  if (rows_ == 6) e.tail<3>() = log3(R_d_ * T.linear().transpose());  // ω with R_d = exp(ω) R
  J = J6_.topRows(rows_);
}

void ContactTask::residual(const RobotModel& model, const RobotData& data, double* position,
                           double* orientation) const {
  const Eigen::Isometry3d T = framePlacement(model, data, frame_);
  *position = (p_d_ - T.translation()).norm();
  *orientation = rows_ == 6 ? Eigen::AngleAxisd(R_d_ * T.linear().transpose()).angle() : 0.0;
}

}  // namespace nspg
