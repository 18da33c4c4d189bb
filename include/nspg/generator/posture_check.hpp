#pragma once
/// \file posture_check.hpp
/// Every check a posture must pass, computed afresh: contacts met (ε_IK), joint limits,
/// quasi-static stability on the stability stance (centroidal statics; the joint torques of
/// its wrenches against the URDF's effort limits, a constraint with
/// StaticsOptions::torque_limits), collision-free.
/// PostureGenerator runs it on a candidate before it reports a success, and `nspg check`
/// prints it.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/statics/centroidal_statics.hpp"

namespace nspg {

struct PostureCheck {
  bool feasible = false;  ///< all of the below
  bool contacts_met = false;
  std::vector<ContactResidual> contacts;
  double worst_position = 0, worst_orientation = 0;
  bool joint_limits_ok = false;
  double joint_limit_margin = 0;
  std::string worst_joint;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  StaticsResult statics;  ///< on the stability stance, with the joint torques
  /// The worst actuated joint's |τ_j|/τ_max,j under the statics' wrenches (computed whether
  /// or not StaticsOptions::torque_limits makes it a constraint; NaN when the statics QP was
  /// not solved, 0 when no joint has an effort limit) and its name (empty then).
  double torque_ratio = std::numeric_limits<double>::quiet_NaN();
  std::string torque_joint;
  bool collision_free = false;
  CollisionReport collisions;
  std::string reasons;  ///< why not feasible, one clause per failed check
};

struct PostureCheckOptions {
  double eps_position = 1e-5;     ///< ε_IK, m
  double eps_orientation = 1e-4;  ///< ε_IK, rad
  StaticsOptions statics;
  CollisionOptions collision;
};

/// The checks with their workspaces kept between calls (a CollisionChecker costs milliseconds
/// to build). PostureGenerator keeps one of its own, apart from the objects its search uses.
class PostureChecker {
 public:
  /// `environment` null: self-collisions only. Both must outlive the checker.
  PostureChecker(const Robot& robot, const Environment* environment,
                 const PostureCheckOptions& options = {});
  ~PostureChecker();

  /// Checks q against `stance` (contacts, collision exemption) and `stability_stance`
  /// (statics; pass `stance` when they are the same). `exemption_stance`, when given, exempts
  /// its contacts' links from collisions instead of `stance`'s (a transition's samples: the
  /// contacts of both stances, held or not).
  PostureCheck check(const Stance& stance, const Stance& stability_stance, const Eigen::VectorXd& q,
                     const Stance* exemption_stance = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One-shot PostureChecker(robot, environment, options).check(stance, stability_stance, q).
PostureCheck checkPosture(const Robot& robot, const Environment* environment, const Stance& stance,
                          const Stance& stability_stance, const Eigen::VectorXd& q,
                          const PostureCheckOptions& options = {});

}  // namespace nspg
