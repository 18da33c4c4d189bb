#include "nspg/ik/contact_task.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "nspg/stance/stance.hpp"

namespace nspg {
namespace {

/// log(R) as a rotation vector (axis · angle), robust near 0 and π.
Eigen::Vector3d log3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// The angle between unit vectors a and b.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

Eigen::Vector3d contactPoint(const RobotModel& model, const RobotData& data, int frame,
                             const Contact& contact) {
  const Eigen::Isometry3d T = framePlacement(model, data, frame);
  const BallFoot* ball = contactBall(model, frame, contact);
  if (ball == nullptr) return T.translation();
  return T * ball->centre - ball->radius * contact.rotation().col(2);
}

int ContactTask::rowsOf(const Contact& contact) {
  if (contact.type == ContactType::Surface) return 6;
  return contact.upright ? 5 : 3;
}

ContactTask::ContactTask(const RobotModel& model, const Contact& contact)
    : frame_(model.frameId(contact.frame)),
      rows_(rowsOf(contact)),
      ball_(contactBall(model, frame_, contact)),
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
  if (ball_ != nullptr) {
    // v_x = v_o + ω × (R c) = v_o − [R c]× ω
    const Eigen::Vector3d Rc = T.linear() * ball_->centre;
    e = p_d_ + ball_->radius * R_d_.col(2) - (T.translation() + Rc);
    for (Eigen::Index k = 0; k < J.cols(); ++k)
      J.col(k) = J6_.block<3, 1>(0, k) + J6_.block<3, 1>(3, k).cross(Rc);
    return;
  }
  e.head<3>() = p_d_ - T.translation();
  if (rows_ == 6) {
    e.tail<3>() = log3(R_d_ * T.linear().transpose());  // ω with R_d = exp(ω) R
    J = J6_;
    return;
  }
  J.topRows<3>() = J6_.topRows<3>();
  if (rows_ == 5) {
    // d(n·x)/dt = n·(ω × x) = (x × n)·ω.
    const Eigen::Vector3d n = R_d_.col(2), x = T.linear().col(0), y = T.linear().col(1);
    e[3] = -n.dot(x);
    e[4] = -n.dot(y);
    J.row(3).noalias() = x.cross(n).transpose() * J6_.bottomRows<3>();
    J.row(4).noalias() = y.cross(n).transpose() * J6_.bottomRows<3>();
    tilt_ = angleBetween(T.linear().col(2), n);
  }
}

void ContactTask::residual(const RobotModel& model, const RobotData& data, double* position,
                           double* orientation) const {
  const Eigen::Isometry3d T = framePlacement(model, data, frame_);
  *position = ball_ != nullptr ? (p_d_ + ball_->radius * R_d_.col(2) - T * ball_->centre).norm()
                               : (p_d_ - T.translation()).norm();
  *orientation = rows_ == 6   ? Eigen::AngleAxisd(R_d_ * T.linear().transpose()).angle()
                 : rows_ == 5 ? angleBetween(T.linear().col(2), R_d_.col(2))
                              : 0.0;
}

}  // namespace nspg
