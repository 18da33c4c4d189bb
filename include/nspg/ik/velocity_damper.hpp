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
/// Self-collision rows (`self_collision`, on by default): one per checked self-collision
/// link pair (RobotModel::collisionPairs()) closer than d_i, both links moving:
///   −nᵀ (J_a − J_b) Δ ≤ ξ (d − d_s) / (d_i − d_s)
/// d the pair's signed distance (the smallest over their geometries), n the unit normal from
/// the witness point on link b (the pair's second) toward the one on link a, J_a and J_b the
/// world-aligned linear Jacobians of the two witness points. Rows: the link–obstacle rows
/// first (pairs()), then the self rows (selfPairs()).
///
/// The gain and the authors' bound scaling: OpenSoT's collision constraints (the paper's
/// baseline) bound the approach per step by k (d − d_s), k the "bound scaling" (0.1 in the
/// paper's set-up); ours allows ξ/(d_i − d_s) of d − d_s per step, so k = ξ/(d_i − d_s):
/// the default ξ = 0.05 m is k = 0.556, k = 0.1 is ξ = 0.009 m (setBoundScaling).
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
  /// Rows for the checked self-collision pairs too (false: link–obstacle rows only).
  bool self_collision = true;

  /// k = ξ / (d_i − d_s): the fraction of d − d_s a pair may close per step (OpenSoT's
  /// bound scaling).
  double boundScaling() const { return gain / (influence_distance - safety_distance); }
  /// ξ = k (d_i − d_s): the authors' OpenSoT set-up is k = 0.1.
  void setBoundScaling(double k) { gain = k * (influence_distance - safety_distance); }
};

/// The velocity-damper rows above as an IKConstraintProvider, distances from a
/// CollisionChecker (which must outlive it). Row i belongs to pairs()[i].
class VelocityDamperConstraint final : public IKConstraintProvider {
 public:
  VelocityDamperConstraint(const Robot& robot, CollisionChecker& checker,
                           const VelocityDamperOptions& options = {});

  /// Collision links × obstacles, plus the checked self-collision pairs (whether or not
  /// `self_collision` is on, so that it can be switched between updates).
  int maxRows() const override;

  int update(const Stance& stance, const Eigen::VectorXd& q, RobotData& data, Eigen::MatrixXd& A,
             Eigen::VectorXd& b) override;

  /// The pairs of the last update(), in row order.
  const std::vector<LinkObstacleDistance>& pairs() const { return pairs_; }
  /// The self-collision pairs of the last update(): row pairs().size() + i is selfPairs()[i].
  const std::vector<LinkLinkDistance>& selfPairs() const { return self_pairs_; }

  /// Forgets the previous normals (used for pairs in contact, d ≈ 0).
  void resetNormals();

  const VelocityDamperOptions& options() const { return options_; }
  /// Checked at the next update().
  VelocityDamperOptions& options() { return options_; }

 private:
  Eigen::Vector3d normal(const LinkObstacleDistance& p, const Eigen::Vector3d& frame_origin);
  Eigen::Vector3d selfNormal(const LinkLinkDistance& p, const Eigen::Vector3d& origin_first,
                             const Eigen::Vector3d& origin_second);
  int selfRows(RobotData& data, int row, Eigen::MatrixXd& A, Eigen::VectorXd& b);

  const Robot& robot_;
  CollisionChecker& checker_;
  VelocityDamperOptions options_;
  int nlinks_ = 0, nobstacles_ = 0, nself_ = 0;
  std::vector<int> link_frames_;
  std::vector<LinkObstacleDistance> pairs_;
  std::vector<Eigen::Vector3d> previous_normal_;  ///< per (link, obstacle)
  std::vector<char> has_previous_;
  std::vector<LinkLinkDistance> self_pairs_;
  std::vector<Eigen::Vector3d> previous_self_normal_;  ///< per (link, link), nlinks × nlinks
  std::vector<char> has_previous_self_;
  Matrix6Xd J_, J2_;
};

/// Throws nspg::Error unless d_i > d_s (finite) and ξ > 0.
void validateVelocityDamper(const VelocityDamperOptions& options);

}  // namespace nspg
