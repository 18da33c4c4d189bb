#pragma once
/// \file ik/velocity_damper.hpp
/// Collision avoidance as linear inequality constraints of the hierarchical IK, for the
/// constrained-IK baseline (constrained_ik_generator.hpp).
///
/// The velocity damper, Faverjon–Tournassoud / Kanoun et al. 2011), one row per
/// (collision link, obstacle) pair closer than the influence distance d_i, on the IK step Δ:
///   −nᵀ J_p Δ ≤ ξ (d − d_s) / (d_i − d_s)
/// d the link–obstacle distance (the smallest over the link's geometries, signed), n the unit
/// normal from the obstacle's witness point toward the link's, J_p = J_v − [p − p_f]× J_ω the
/// world-aligned linear Jacobian of the link's witness point p (frame f: the link's). At d_i a
/// pair may approach by ξ per step, at d_s not at all, below d_s it must recede.
///

#include <Eigen/Core>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/ik/hierarchical_ik.hpp"

namespace nspg {

struct VelocityDamperOptions {
  double influence_distance = 0.10;  ///< d_i, m: pairs closer than this get a row
  double safety_distance = 0.01;     ///< d_s, m: no pair is let closer than this
  double gain = 0.05;                ///< ξ, m per step: approach allowed at d = d_i
};

/// The velocity-damper rows above as an IKConstraintProvider, distances from a
/// CollisionChecker (which must outlive it). Row i belongs to pairs()[i].
class VelocityDamperConstraint final : public IKConstraintProvider {
 public:
  VelocityDamperConstraint(const RobotModel& robot, CollisionChecker& checker,
                           const VelocityDamperOptions& options = {});

  /// Collision links × obstacles.
  int maxRows() const override;

  int update(const Stance& stance, const Eigen::VectorXd& q, RobotData& data, Eigen::MatrixXd& A,
             Eigen::VectorXd& b) override;

  /// The pairs of the last update(), in row order.
  const std::vector<LinkObstacleDistance>& pairs() const { return pairs_; }

  /// Forgets the previous normals (used for pairs in contact, d ≈ 0).
  void resetNormals();

  const VelocityDamperOptions& options() const { return options_; }
  /// Checked at the next update().
  VelocityDamperOptions& options() { return options_; }

 private:
  Eigen::Vector3d normal(const LinkObstacleDistance& p, const Eigen::Vector3d& frame_origin);

  const RobotModel& robot_;
  CollisionChecker& checker_;
  VelocityDamperOptions options_;
  int nlinks_ = 0, nobstacles_ = 0;
  std::vector<int> link_frames_;
  std::vector<LinkObstacleDistance> pairs_;
  std::vector<Eigen::Vector3d> previous_normal_;  ///< per (link, obstacle)
  std::vector<char> has_previous_;
  Matrix6Xd J_;
};

/// Throws nspg::Error unless d_i > d_s (finite) and ξ > 0.
void validateVelocityDamper(const VelocityDamperOptions& options);

}  // namespace nspg
