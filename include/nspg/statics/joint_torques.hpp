#pragma once
/// \file statics/joint_torques.hpp
/// The joint torques a static posture asks of the actuators (beyond the paper):
///
///   τ = g(q) − Σ_c J_cᵀ w_c,
///
/// g(q) the generalized gravity (Pinocchio's computeGeneralizedGravity), J_c the world-aligned
/// Jacobian of contact c at its contact point (the stance's position: linear rows at the point,
/// then the angular rows for a surface) and w_c its wrench in the world frame at that point, as
/// CentroidalStatics expresses it. The floating base's six rows of τ are the balance itself
/// (Eq. 15, in the base frame: zero when the wrenches balance gravity); the actuated rows are
/// what the motors must give. The URDF's effort limits bound them, |τ_j| ≤ τ_max,j; a joint
/// whose effort is 0, absent or infinite is unlimited. With `StaticsOptions::torque_limits`
/// the statics QP takes these bounds as rows (docs/design.md, Centroidal statics).

#include <Eigen/Core>
#include <vector>

#include "nspg/robot/kinematics.hpp"
#include "nspg/stance/bound_stance.hpp"
#include "nspg/stance/contact.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

class JointTorques {
 public:
  /// The robot must outlive the object. The effort limits are read from the URDF.
  explicit JointTorques(const RobotModel& robot);

  const RobotModel& robot() const { return *robot_; }

  /// τ_max per tangent index (size nv), N·m (N for a prismatic joint): the URDF's effort
  /// limit of each actuated joint; +∞ for the floating base's six entries and for the
  /// unlimited joints (effort 0, absent or infinite).
  const Eigen::VectorXd& effortLimits() const { return limits_; }
  /// Replaces the limits (size nv; an entry ≤ 0 or not finite means unlimited; the floating
  /// base stays unlimited). Throws nspg::Error on a wrong size. For tests and what-ifs.
  void setEffortLimits(const Eigen::VectorXd& limits);
  /// Tangent indices of the limited joints, ascending: the rows the statics adds.
  const std::vector<int>& limitedIndices() const { return limited_; }
  /// Index in RobotModel::jointNames() of the joint of a tangent index.
  int jointOfTangent(int v) const { return joint_of_v_[static_cast<std::size_t>(v)]; }

  /// g(q) and the stance's contact Jacobians at q. `data` must hold the placements and joint
  /// Jacobians at q (computeFrameJacobians or computeKinematics at q; HierarchicalIK::data()
  /// after a solve or evaluate); g(q) is computed on it by Pinocchio's RNEA, which leaves
  /// the placements, frames and Jacobians as they were. Throws nspg::Error when q's size is
  /// wrong. Allocates nothing after the first call with as many contacts.
  void update(RobotData& data, const Eigen::VectorXd& q, const BoundStance& stance);
  /// The same, each contact's frame looked up by name (throws nspg::Error if unknown).
  void update(RobotData& data, const Eigen::VectorXd& q, const Stance& stance);

  /// What the last update() was for: its number of contacts and their wrench sizes.
  int numContacts() const { return contacts_; }
  int wrenchSize(int contact) const { return sizes_[static_cast<std::size_t>(contact)]; }
  /// g(q), size nv: N·m for the joints, the base's entries in its (local) frame.
  const Eigen::VectorXd& gravityTorques() const { return g_; }
  /// J_c (6 × nv), world-aligned at contact c's point: rows 0–2 linear, 3–5 angular; a point
  /// contact uses the first three.
  const Matrix6Xd& contactJacobian(int contact) const {
    return jacobians_[static_cast<std::size_t>(contact)];
  }

  /// τ = g(q) − Σ_c J_cᵀ w_c, the wrenches in the stance's order (world frame, at the contact
  /// point, size 3 or 6 each). `tau` is resized to nv (no allocation once sized).
  void torques(const std::vector<Eigen::VectorXd>& wrenches, Eigen::VectorXd& tau) const;
  /// max_j |τ_j| / τ_max,j over the limited joints, and in *v_index its tangent index (0 and
  /// −1 when no joint is limited).
  double worstRatio(const Eigen::VectorXd& tau, int* v_index = nullptr) const;

 private:
  template <class FrameIdOf>
  void updateWith(RobotData& data, const Eigen::VectorXd& q, const Stance& stance,
                  FrameIdOf&& frame_id_of);

  const RobotModel* robot_;
  Eigen::VectorXd limits_;
  std::vector<int> limited_;
  std::vector<int> joint_of_v_;
  Eigen::VectorXd g_;
  std::vector<Matrix6Xd> jacobians_;  // grows to the largest stance seen
  std::vector<int> sizes_;
  int contacts_ = 0;
};

}  // namespace nspg
