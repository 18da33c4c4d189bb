#pragma once
/// \file posture_generator.hpp
/// The null-space posture generator (paper §5, Algorithm 1). From the previous posture
/// q_{i-1} and a stance σ_i it returns a posture that meets σ_i's contacts (hierarchical IK),
/// respects the joint limits, is quasi-statically stable on the stability stance and is free
/// of (self-)collisions, close to q_{i-1}:
///
/// 1. nominal configuration (§5.1): q_pose = solveIK(σ_i, seed q_{i-1}, ref q_{i-1}); if it is
///    feasible it is the answer;
/// 2. random velocity ν (§5.2): uniform in ±the velocity limits on the joints of the colliding
///    free chains; a random base linear velocity (world frame, ±base_velocity_bound) for
///    colliding chains constrained by a contact, colliding links on no chain, and instability;
/// 3. candidate update (§5.3): q_new = I(q_old, ν, dt), q_pose = solveIK(σ_i, seed q_pose,
///    ref q_new); q_old ← q_new when the IK meets the contacts;
/// 4. velocity adaptation (§5.4, Eqs. 18–20) after every candidate: random components for the
///    chains that start colliding (C_more), zero for those that stop (C_less), a base
///    velocity when stability is lost, none when it is regained;
/// 5. every N iterations q_old is reset to q_{i-1} and ν drawn afresh;
/// until a candidate passes every check (re-checked afresh by checkPosture before it is
/// returned), the timeout T, or the iteration budget. docs/design.md lists the readings of the
/// listing's loose ends.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "nspg/generator/generator.hpp"

namespace nspg {

class PostureGenerator final : public Generator {
 public:
  /// `environment` may be null (self-collisions only); both must outlive the generator.
  PostureGenerator(const Robot& robot, const Environment* environment,
                   const NSPGParameters& parameters = {});
  ~PostureGenerator() override;

  /// NSPG(s_{i-1}, σ_i): a posture for `stance` near `q_prev`, stable on `stability_stance`
  /// (null: `stance` itself). The search polls `cancel` before every iteration and IK step:
  /// once it is cancelled the call returns at once with `cancelled` set.
  PostureResult generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                         const Stance* stability_stance = nullptr,
                         const CancellationToken* cancel = nullptr) override;

  const Robot& robot() const override;
  const NSPGParameters& parameters() const override;
  NSPGParameters& parameters() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
