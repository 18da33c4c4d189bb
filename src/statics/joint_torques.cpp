#include "nspg/statics/joint_torques.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "nspg/core/error.hpp"
#include "util/numeric.hpp"

namespace nspg {
namespace {

/// The limit as the statics uses it: +∞ unless finite and > 0.
double limitOrInf(double v) { return std::isfinite(v) && v > 0.0 ? v : kInf; }

}  // namespace

JointTorques::JointTorques(const RobotModel& robot) : robot_(&robot) {
  joint_of_v_.assign(static_cast<std::size_t>(robot.nv()), -1);
  for (std::size_t j = 0; j < robot.jointNames().size(); ++j)
    for (int k = 0; k < robot.jointNv()[j]; ++k)
      joint_of_v_[static_cast<std::size_t>(robot.jointIdxV()[j] + k)] = static_cast<int>(j);
  g_.setZero(robot.nv());
  setEffortLimits(nspg::effortLimits(robot));
}

void JointTorques::setEffortLimits(const Eigen::VectorXd& limits) {
  const RobotModel& r = *robot_;
  if (limits.size() != r.nv())
    throw Error("JointTorques::setEffortLimits: expected " + std::to_string(r.nv()) +
                " limits (nv), got " + std::to_string(limits.size()));
  limits_.resize(r.nv());
  limited_.clear();
  for (int v = 0; v < r.nv(); ++v) {
    // The floating base (the first joint, nv = 6) is not actuated: its rows are the balance.
    const bool base = joint_of_v_[static_cast<std::size_t>(v)] == 0 && r.jointNv()[0] == 6;
    limits_[v] = base ? kInf : limitOrInf(limits[v]);
    if (std::isfinite(limits_[v])) limited_.push_back(v);
  }
}

template <class FrameIdOf>
void JointTorques::updateWith(RobotData& data, const Eigen::VectorXd& q, const Stance& stance,
                              FrameIdOf&& frame_id_of) {
  const RobotModel& r = *robot_;
  generalizedGravity(r, data, q, g_);
  const std::size_t n = stance.contacts.size();
  if (jacobians_.size() < n) {
    jacobians_.resize(n, Matrix6Xd::Zero(6, r.nv()));
    sizes_.resize(n, 0);
  }
  contacts_ = static_cast<int>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Contact& c = stance.contacts[i];
    const int frame = frame_id_of(i);
    Matrix6Xd& J = jacobians_[i];
    frameJacobian(r, data, frame, J);
    // The linear rows at the contact point p rather than at the frame's origin o:
    // v_p = v_o + ω × (p − o) = v_o − [p − o]× ω.
    const Eigen::Vector3d d = c.position - framePlacement(r, data, frame).translation();
    for (int k = 0; k < r.nv(); ++k) {
      const Eigen::Vector3d w = J.block<3, 1>(3, k);
      J.block<3, 1>(0, k) += w.cross(d);
    }
    sizes_[i] = c.wrenchSize();
  }
}

void JointTorques::update(RobotData& data, const Eigen::VectorXd& q, const BoundStance& stance) {
  updateWith(data, q, stance.stance(), [&](std::size_t i) { return stance.frameIds()[i]; });
}

void JointTorques::update(RobotData& data, const Eigen::VectorXd& q, const Stance& stance) {
  updateWith(data, q, stance,
             [&](std::size_t i) { return robot_->frameId(stance.contacts[i].frame); });
}

void JointTorques::torques(const std::vector<Eigen::VectorXd>& wrenches,
                           Eigen::VectorXd& tau) const {
  if (static_cast<int>(wrenches.size()) != contacts_)
    throw Error("JointTorques::torques: " + std::to_string(wrenches.size()) + " wrenches for the " +
                std::to_string(contacts_) + " contacts of the last update");
  tau = g_;
  for (int i = 0; i < contacts_; ++i) {
    const int size = sizes_[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& w = wrenches[static_cast<std::size_t>(i)];
    if (w.size() != size)
      throw Error("JointTorques::torques: contact " + std::to_string(i) + " has a wrench of " +
                  std::to_string(w.size()) + " components, expected " + std::to_string(size));
    tau.noalias() -= jacobians_[static_cast<std::size_t>(i)].topRows(size).transpose() * w;
  }
}

double JointTorques::worstRatio(const Eigen::VectorXd& tau, int* v_index) const {
  double worst = 0.0;
  int at = -1;
  for (int v : limited_) {
    const double ratio = std::abs(tau[v]) / limits_[v];
    if (at < 0 || ratio > worst) {
      worst = ratio;
      at = v;
    }
  }
  if (v_index) *v_index = at;
  return worst;
}

}  // namespace nspg
