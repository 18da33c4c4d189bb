#include "nspg/robot/kinematics.hpp"

#include <cmath>
#include <pinocchio/algorithm/center-of-mass.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "robot/robot_model_impl.hpp"

namespace nspg {

RobotData::Impl::Impl(const RobotModel::Impl& m) : data(m.model), q_tmp(m.model.nq) {}

RobotData::RobotData(const RobotModel& model)
    : impl_(std::make_unique<Impl>(RobotModelAccess::impl(model))) {}
RobotData::~RobotData() = default;
RobotData::RobotData(RobotData&&) noexcept = default;
RobotData& RobotData::operator=(RobotData&&) noexcept = default;

const pinocchio::Model& pinocchioModel(const RobotModel& model) {
  return RobotModelAccess::impl(model).model;
}
pinocchio::Data& pinocchioData(RobotData& data) { return RobotModelAccess::impl(data).data; }
const pinocchio::Data& pinocchioData(const RobotData& data) {
  return RobotModelAccess::impl(data).data;
}

void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  const auto& m = pinocchioModel(model);
  auto& d = pinocchioData(data);
  pinocchio::forwardKinematics(m, d, q);
  pinocchio::updateFramePlacements(m, d);
}

void computeKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  const auto& m = pinocchioModel(model);
  auto& d = pinocchioData(data);
  pinocchio::computeJointJacobians(m, d, q);  // includes forward kinematics
  pinocchio::updateFramePlacements(m, d);
  pinocchio::jacobianCenterOfMass(m, d, false);  // from the placements just computed
}

void computeFrameJacobians(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  const auto& m = pinocchioModel(model);
  auto& d = pinocchioData(data);
  pinocchio::computeJointJacobians(m, d, q);
  pinocchio::updateFramePlacements(m, d);
}

Eigen::Isometry3d framePlacement(const RobotModel&, const RobotData& data, int frame_id) {
  const auto& M = pinocchioData(data).oMf[static_cast<std::size_t>(frame_id)];
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = M.rotation();
  T.translation() = M.translation();
  return T;
}

void frameJacobian(const RobotModel& model, RobotData& data, int frame_id,
                   Eigen::Ref<Matrix6Xd> J) {
  J.setZero();
  pinocchio::getFrameJacobian(pinocchioModel(model), pinocchioData(data),
                              static_cast<pinocchio::FrameIndex>(frame_id),
                              pinocchio::LOCAL_WORLD_ALIGNED, J);
}

Eigen::Vector3d centerOfMass(const RobotData& data) { return pinocchioData(data).com[0]; }

void centerOfMassJacobian(const RobotData& data, Eigen::Ref<Matrix3Xd> J) {
  J = pinocchioData(data).Jcom;
}

Eigen::Vector3d updateCenterOfMass(const RobotModel& model, RobotData& data) {
  return pinocchio::centerOfMass(pinocchioModel(model), pinocchioData(data), pinocchio::POSITION,
                                 false);
}

Eigen::Vector3d centerOfMass(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q) {
  return pinocchio::centerOfMass(pinocchioModel(model), pinocchioData(data), q, false);
}

void generalizedGravity(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                        Eigen::VectorXd& g) {
  if (q.size() != model.nq())
    throw Error("generalizedGravity: q has " + std::to_string(q.size()) +
                " entries, nq = " + std::to_string(model.nq()));
  g = pinocchio::computeGeneralizedGravity(pinocchioModel(model), pinocchioData(data), q);
}

Eigen::VectorXd effortLimits(const RobotModel& model) {
  return pinocchioModel(model).upperEffortLimit;
}

void integrate(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
               double dt, Eigen::VectorXd& q_out) {
  q_out.resize(model.nq());  // a no-op once sized
  pinocchio::integrate(pinocchioModel(model), q, v * dt, q_out);
}

void difference(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                Eigen::VectorXd& v) {
  v.resize(model.nv());
  pinocchio::difference(pinocchioModel(model), q0, q1, v);
}

void normalize(const RobotModel& model, Eigen::VectorXd& q) {
  pinocchio::normalize(pinocchioModel(model), q);
}

void validateConfiguration(const RobotModel& model, const Eigen::VectorXd& q,
                           const std::string& what) {
  if (q.size() != model.nq())
    throw Error(what + ": expected " + std::to_string(model.nq()) + " numbers (nq of robot '" +
                model.name() + "'), got " + std::to_string(q.size()));
  for (int i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw Error(what + ": entry " + std::to_string(i) + " is not a finite number");
  const auto& names = model.jointNames();
  for (std::size_t j = 0; j < names.size(); ++j) {
    const int nq = model.jointNq()[j], nv = model.jointNv()[j], iq = model.jointIdxQ()[j];
    if (nq == 7 && nv == 6) {
      const double n = q.segment<4>(iq + 3).norm();
      if (std::abs(n - 1.0) > 1e-6)
        throw Error(what + ": the quaternion of joint '" + names[j] + "' has norm " +
                    std::to_string(n) + ", not 1");
    }
  }
}

namespace detail {
void fillRandomJointsFromUniform(const RobotModel& model, const double* u, Eigen::VectorXd& q) {
  randomConfigurationFromUniform(RobotModelAccess::impl(model), u, q);
}
}  // namespace detail

void randomConfigurationFromUniform(const RobotModel::Impl& r, const double* u,
                                    Eigen::VectorXd& q) {
  const auto& m = r.model;
  q = pinocchio::neutral(m);
  for (std::size_t j = 0; j < r.joint_names.size(); ++j) {
    const int iq = r.idx_q[j], nq = r.nq_j[j], nv = r.nv_j[j];
    if (nq == 7 && nv == 6) continue;  // the free-flyer stays at the origin
    if (nq == 2 && nv == 1) {          // continuous: an angle in [-π, π]
      const double a = (2 * u[iq] - 1) * M_PI;
      q[iq] = std::cos(a);
      q[iq + 1] = std::sin(a);
      continue;
    }
    for (int k = 0; k < nq; ++k) {
      double lo = r.lower[iq + k], hi = r.upper[iq + k];
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = -M_PI;
        hi = M_PI;
      }
      q[iq + k] = lo + u[iq + k] * (hi - lo);
    }
    if (nq == 4) q.segment(iq, 4).normalize();
  }
}

}  // namespace nspg
