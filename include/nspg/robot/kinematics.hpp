#pragma once
/// \file kinematics.hpp
/// Forward kinematics, frame and CoM Jacobians, and configuration-space integration, as
/// free functions on (RobotModel, RobotData) in Pinocchio's manner. Every function works in
/// preallocated buffers of RobotData: none allocates.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// Scratch space for one thread: Pinocchio's Data (the collision model's: CollisionData).
class RobotData {
 public:
  explicit RobotData(const RobotModel& model);
  ~RobotData();
  RobotData(RobotData&&) noexcept;
  RobotData& operator=(RobotData&&) noexcept;

  struct Impl;

 private:
  friend struct RobotModelAccess;
  std::unique_ptr<Impl> impl_;
};

/// Placements of every joint and frame at q.
void forwardKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Placements, all joint Jacobians, the CoM and its Jacobian at q: after this call the
/// frame and CoM queries below are valid.
void computeKinematics(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// Placements and all joint Jacobians at q (no CoM): enough for framePlacement and
/// frameJacobian.
void computeFrameJacobians(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// ^wT_f: the frame's placement in the world (after forwardKinematics or computeKinematics).
Eigen::Isometry3d framePlacement(const RobotModel& model, const RobotData& data, int frame_id);

/// ^wJ_f (6 x nv), world-aligned at the frame origin: [v; ω] = J v, linear part first
/// (after computeKinematics).
void frameJacobian(const RobotModel& model, RobotData& data, int frame_id, Eigen::Ref<Matrix6Xd> J);

/// p_CoM and J_CoM (3 x nv), d p_CoM / dt = J_CoM v (after computeKinematics).
Eigen::Vector3d centerOfMass(const RobotData& data);
void centerOfMassJacobian(const RobotData& data, Eigen::Ref<Matrix3Xd> J);

/// p_CoM from the joint placements `data` already holds (forwardKinematics, computeKinematics
/// or computeFrameJacobians at some q): the CoM of that q, no kinematics recomputed.
Eigen::Vector3d updateCenterOfMass(const RobotModel& model, RobotData& data);

/// p_CoM at q, computing only what it needs.
Eigen::Vector3d centerOfMass(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q);

/// g(q) (size nv): the generalized gravity, Pinocchio's computeGeneralizedGravity (RNEA
/// with v = a = 0; the root joint's entries in its local frame). It rewrites only the RNEA's
/// buffers of `data`: the placements, frames and Jacobians it held stay valid. No allocation
/// once `g` has size nv.
void generalizedGravity(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                        Eigen::VectorXd& g);

/// The URDF's effort limits per tangent index (size nv, Pinocchio's upperEffortLimit): 0 or
/// +∞ where the URDF gives none; the root joint's entries are whatever Pinocchio sets.
Eigen::VectorXd effortLimits(const RobotModel& model);

/// q_out = I(q, v, dt): q ⊕ (v dt) on the configuration manifold (Eq. 6). The free-flyer
/// tangent is Pinocchio's: linear and angular velocity in the base frame.
void integrate(const RobotModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
               double dt, Eigen::VectorXd& q_out);

/// v = q1 ⊖ q0, the tangent vector with integrate(q0, v, 1) = q1.
void difference(const RobotModel& model, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                Eigen::VectorXd& v);

/// Normalizes quaternions and continuous-joint (cos, sin) pairs in place.
void normalize(const RobotModel& model, Eigen::VectorXd& q);

/// A uniformly random configuration within the position limits (unbounded joints in
/// [-π, π], base at the origin), from a caller-provided uniform [0,1) generator.
template <class Uniform01>
Eigen::VectorXd randomConfiguration(const RobotModel& model, Uniform01&& u01);

/// Checks a configuration's size and finiteness; throws nspg::Error with `what` in the message.
void validateConfiguration(const RobotModel& model, const Eigen::VectorXd& q,
                           const std::string& what);

}  // namespace nspg

#include "nspg/robot/detail/random_configuration.hxx"
