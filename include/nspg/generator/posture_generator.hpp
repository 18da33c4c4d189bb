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

#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/posture_check.hpp"

namespace nspg {

/// How the search draws the null-space velocity ν: the paper's Algorithm 1 (random, adapted to
/// the colliding chains and to stability, §5.2–5.4), or directed by what the checks report
/// (each colliding link pushed out along its witness points, the CoM toward the support, a
/// share of the paper's random ν kept, a reset period that lengthens while the search makes
/// progress, a new ν after an IK failure). docs/design.md, "Search strategies".
enum class SearchStrategy { Paper, Directed };

const char* toString(SearchStrategy strategy);
/// "paper" or "directed"; throws nspg::Error naming both.
SearchStrategy searchStrategyFromString(const std::string& name);

struct NSPGParameters {
  double dt = 0.005;         ///< s, integration step of ν (line 25)
  int reset_every = 10;      ///< N: q_old reset to q_{i-1} every N iterations
  double timeout = 0.5;      ///< T, s (≤ 0: none)
  long max_iterations = -1;  ///< iteration budget (< 0: none); with it, runs repeat bit for bit
  /// Bounds of the random base linear velocity, world frame, m/s (the paper's ±50).
  Eigen::Vector3d base_velocity_bound = Eigen::Vector3d::Constant(50.0);
  std::uint64_t seed = 0;  ///< of the random generator
  SearchStrategy strategy = SearchStrategy::Paper;
  /// Which joints a colliding free chain's random velocity moves (Chain::velocityIndices):
  /// the paper's tip-to-base chains or the SRDF's (docs/design.md, "Chains: the two readings").
  /// A chain collides when one of its own links does, under either reading.
  ChainReading chains = ChainReading::TipToBase;
  /// IK of the candidates; `settle_postural` false by default: a candidate only needs the
  /// contacts met (res_IK ≤ ε_IK, line 27), and the next iteration continues from it.
  IKOptions ik = [] {
    IKOptions o;
    o.settle_postural = false;
    return o;
  }();
  PostureCheckOptions check;
};

struct FailureCounts {
  long collision = 0;          ///< candidates in collision
  long stability = 0;          ///< candidates not statically stable
  long ik = 0;                 ///< IK solves that did not meet the contacts
  long failed_candidates = 0;  ///< candidates that failed any check (the %CC/%CS denominator)
};

struct PostureResult {
  bool success = false;
  bool cancelled = false;  ///< stopped by the cancellation token (no posture)
  Eigen::VectorXd q;       ///< the posture (the last candidate on failure)
  double time_s = 0;
  long iterations = 0;  ///< NSPG iterations (the nominal projection is iteration 0)
  FailureCounts failures;
  PostureCheck check;   ///< the final check of q (wrenches, residuals, collisions)
  std::string message;  ///< on failure, why
  // Timing of the pieces, for the paper's statistics (t̄_HIK, t̄_CS, t̄_CC).
  long ik_calls = 0, cs_calls = 0, cc_calls = 0;
  double ik_time_s = 0, cs_time_s = 0, cc_time_s = 0;
};

class PostureGenerator {
 public:
  /// `environment` may be null (self-collisions only); both must outlive the generator.
  PostureGenerator(const Robot& robot, const Environment* environment,
                   const NSPGParameters& parameters = {});
  ~PostureGenerator();

  /// NSPG(s_{i-1}, σ_i): a posture for `stance` near `q_prev`, stable on `stability_stance`
  /// (null: `stance` itself). The search polls `cancel` before every iteration and IK step:
  /// once it is cancelled the call returns at once with `cancelled` set.
  PostureResult generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                         const Stance* stability_stance = nullptr,
                         const CancellationToken* cancel = nullptr);

  const Robot& robot() const;
  const NSPGParameters& parameters() const;
  /// Changes take effect at the next generate(), except `check.statics` and
  /// `check.collision`, which the checkers are built with at construction.
  NSPGParameters& parameters();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
