#pragma once
// Private: the directed strategy's null-space velocity (docs/design.md, "Search strategies").
// From what the checks report on a candidate it makes ν_dir:
//  - each colliding pair (link × obstacle, link × link) with its witness points p_l, p_o and
//    depth δ pushes the link's witness point along n (out of the other body) at δ / (k dt):
//    through the chain's own joints, ν_c = s Jᵀn / |Jᵀn|² with J the point's Jacobian on the
//    chain (so that nᵀ J ν_c = s), when the chain is free; through the base's linear velocity
//    (world frame) when the chain holds a contact or the link is on no chain (§5.2.1), the
//    base's pushes averaged (weighted by speed) into one;
//  - the joints' part completed so that the stance's contacts stay (J_c ν = 0: the joints'
//    columns J_j of J_c, v_j ← v_j − J_jᵀ (J_j J_jᵀ + λI)⁻¹ J_c v), so that the reference it
//    makes keeps the contacts and the IK can follow it whole;
//  - an unstable candidate moves the base horizontally toward the centroid of the stability
//    stance's contact points at |Δc| / (k dt);
// each capped at the velocity limits. progress() is the deepest δ plus the CoM's distance when
// unstable.

#include <Eigen/Core>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/bound_stance.hpp"

namespace nspg::search {

class DirectedVelocity {
 public:
  DirectedVelocity(const Robot& robot, double dt);

  /// ν_dir at candidate q (its collisions as the last reported check of `checker` against
  /// `stance` found them, on its placements; stability `stable` on `stability`), chains
  /// constrained by a contact flagged in `constrained`. A free chain's push goes through its
  /// joints under `reading` (tip-to-base: the torso's too). `kinematics`: the placements and
  /// joint Jacobians at q when the caller holds them (the IK's at its candidate), else null
  /// and they are computed here.
  void compute(const Eigen::VectorXd& q, RobotData* kinematics, bool free, bool stable,
               CollisionChecker& checker, const BoundStance& stance, const BoundStance& stability,
               const std::vector<char>& constrained, ChainReading reading);

  void setStep(double dt) { dt_ = dt; }
  const Eigen::VectorXd& velocity() const { return nu_; }
  /// The deepest penetration, plus the CoM's horizontal distance to the centroid when unstable.
  double progress() const { return progress_; }

 private:
  /// Adds a push of link `link`'s world point p along unit n at speed `speed`.
  void push(int link, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double speed,
            const std::vector<char>& constrained);
  void basePush(const Eigen::Vector3d& n, double speed);
  void projectOnContacts(const Eigen::VectorXd& q, const BoundStance& stance);

  const Robot& robot_;
  double dt_;
  RobotData data_;            ///< kinematics computed here when none are given
  RobotData* kin_ = nullptr;  ///< the kinematics of the current compute()
  Eigen::VectorXd nu_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> joint_jacobian_;
  Eigen::Matrix3Xd point_jacobian_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian_;
  Eigen::MatrixXd contact_jacobian_, gram_;
  Eigen::VectorXd v_;
  std::vector<int> link_joint_;                     ///< per collision link: its Pinocchio joint
  std::vector<int> link_chain_;                     ///< per collision link: its chain, -1 for none
  ChainReading reading_ = ChainReading::TipToBase;  ///< of the current compute()
  double progress_ = 0;
  Eigen::Vector3d base_sum_ = Eigen::Vector3d::Zero();
  double base_weight_ = 0;
};

}  // namespace nspg::search
