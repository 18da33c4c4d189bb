#pragma once
/// \file constrained_ik_generator.hpp
/// The baseline of the paper's Table 4 (§6.3): collision avoidance as a constraint of the
/// hierarchical IK instead of the NSPG's random search, the random search kept for stability
/// only. Same inputs, outputs and meaning as PostureGenerator::generate.
///
/// The constraint is the velocity damper of ik/velocity_damper.hpp.
///
/// Readings (docs/design.md, "Constrained-IK baseline"):
/// - Δ is one IK step, so ξ is in metres per step (d_i = 0.10 m, d_s = 0.01 m, ξ = 0.05 m by
///   default: a pair at d closes at most 56% of d − d_s per step).
/// - n = sign(d) (p_link − p_obstacle)/‖·‖ (Coal's witness points swap sides when
///   penetrating); when |d| or the witness gap is below 1e-6 m, the pair's previous normal,
///   else the direction from the obstacle's point to the link frame's origin.
/// - Contact-exempt pairs (a wheel on the floor under its contact) get no row. The checked
///   self-collision pairs get rows too (both links' Jacobians; `damper.self_collision`,
///   on by default; off: link–obstacle rows only, self-collisions only checked).
/// - The gain against the authors': ξ/(d_i − d_s) is OpenSoT's bound scaling (0.1 in the
///   paper's set-up, ξ = 0.009 m with our d_i, d_s; ours 0.556): velocity_damper.hpp.
/// - When the rows and the joint bounds admit no step, the IK relaxes b to max(b, 0) (no pair
///   may get closer) for that step (HierarchicalIK).
/// - Search: nominal = constrained IK from q_{i−1}; while the candidate fails a check, ν has
///   only a random base linear velocity, drawn when unstable, re-drawn when stability is lost
///   (Eq. 20a–b) and removed once stable (20c): no chain velocities. q_new = I(q_old, ν, dt),
///   q_pose = constrained IK (seed q_pose, reference q_new), q_old reset to q_{i−1} every N
///   iterations, until a candidate passes every check (re-checked by PostureChecker), T or the
///   iteration budget. The IK options are the NSPG's (`settle_postural` false), so the
///   damper's push accumulates over iterations as the NSPG's search does.
/// - Timings as PostureGenerator's; ik_time_s includes the distance queries and damper rows.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nspg/generator/posture_generator.hpp"
#include "nspg/ik/velocity_damper.hpp"

namespace nspg {

struct ConstrainedIKOptions {
  VelocityDamperOptions damper;
  /// The IK's QP backend (replaces `NSPGParameters::ik.backend`, the NSPG's, eiquadprog by
  /// default): the damper adds a row per close pair, and eiquadprog 1.3.2 was seen to cycle
  /// without end on such QPs (COMAN+ in the Lidar corridor); qpOASES bounds its working-set
  /// changes.
  QpBackend backend = QpBackend::QpOases;
};

class ConstrainedIKGenerator final : public Generator {
 public:
  /// `environment` may be null (no rows then: self-collisions only are checked); both must
  /// outlive the generator. Throws nspg::Error when d_i ≤ d_s, ξ ≤ 0, or d_s is not above
  /// the collision security margin.
  ConstrainedIKGenerator(const Robot& robot, const Environment* environment,
                         const NSPGParameters& parameters = {},
                         const ConstrainedIKOptions& options = {});
  ~ConstrainedIKGenerator() override;

  /// A posture for `stance` near `q_prev`, stable on `stability_stance` (null: `stance`),
  /// as PostureGenerator::generate.
  PostureResult generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                         const Stance* stability_stance = nullptr,
                         const CancellationToken* cancel = nullptr) override;

  const Robot& robot() const override;
  const NSPGParameters& parameters() const override;
  /// As PostureGenerator::parameters(): `check.statics` and `check.collision` are fixed at
  /// construction.
  NSPGParameters& parameters() override;
  const ConstrainedIKOptions& options() const;
  ConstrainedIKOptions& options();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
