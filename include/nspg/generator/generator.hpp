#pragma once
/// \file generator.hpp
/// What a posture generator is, whichever search it runs: (σ_i, q_{i−1}, stability stance) → a
/// posture re-checked before it is returned (PostureResult), under NSPGParameters. The NSPG
/// (posture_generator.hpp) and the constrained-IK baseline (constrained_ik_generator.hpp)
/// implement it; the run layer, batches, the planner and the transition repair take it
/// (make_generator.hpp builds either by Method).

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/posture_check.hpp"

namespace nspg {

/// How the search draws the null-space velocity ν: the paper's Algorithm 1 (random, adapted to
/// the colliding chains and to stability, §5.2–5.4); directed by what the checks report (each
/// colliding link pushed out along its witness points, the CoM toward the support, a share of
/// the paper's random ν kept, a reset period that lengthens while the search makes progress, a
/// new ν after an IK failure); or hybrid, the default: the paper's until its IK has taken
/// `stuck_after` steps, then directed while stuck deep. docs/design.md, "Search strategies".
enum class SearchStrategy { Paper, Directed, Hybrid };

const char* toString(SearchStrategy strategy);
/// "paper", "directed" or "hybrid"; throws nspg::Error naming them.
SearchStrategy searchStrategyFromString(const std::string& name);

struct NSPGParameters {
  double dt = 0.005;         ///< s, integration step of ν (line 25)
  int reset_every = 10;      ///< N: q_old reset to q_{i-1} every N iterations
  double timeout = 0.5;      ///< T, s (≤ 0: none)
  long max_iterations = -1;  ///< iteration budget (< 0: none); with it, runs repeat bit for bit
  /// Bounds of the random base linear velocity, world frame, m/s (the paper's ±50).
  Eigen::Vector3d base_velocity_bound = Eigen::Vector3d::Constant(50.0);
  std::uint64_t seed = 0;  ///< of the random generator
  SearchStrategy strategy = SearchStrategy::Hybrid;
  /// Hybrid strategy: the IK steps of the paper's search after which a call counts as stuck
  /// and the directed pushes may join (an iteration takes 2–4, one whose IK fails up to
  /// ik.max_iterations: the work of ~300 ordinary iterations; docs/design.md).
  long stuck_after = 1000;
  /// Which joints a colliding free chain's random velocity moves (Chain::velocityIndices):
  /// the paper's tip-to-base chains or the SRDF's (docs/design.md, "Chains: the two readings").
  /// A chain collides when one of its own links does, under either reading.
  ChainReading chains = ChainReading::TipToBase;
  /// A colliding chain in contact also gets random joint velocities, kept by the IK in the
  /// contacts' null space (the authors' code); false: only the base moves (§5.2.1 as written,
  /// nspg's behaviour before 2026-12-25). docs/design.md, "NSPG".
  bool reshape_constrained = true;
  /// Under tip-to-base chains, a colliding arm's torso joints move in ±this multiple of their
  /// velocity limits (1: the paper's, as every other joint).
  double torso_gain = 1.0;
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

/// The posture generator a run uses: the NSPG (Algorithm 1) or the paper's constrained-IK
/// baseline (§6.3, Table 4).
enum class Method { NSPG, ConstrainedIK };

const char* toString(Method method);  ///< `nspg`, `constrained-ik`
/// Throws nspg::Error naming the accepted spellings.
Method methodFromString(const std::string& name);

class Generator {
 public:
  virtual ~Generator() = default;
  /// A posture for `stance` near `q_prev`, stable on `stability_stance` (null: `stance`
  /// itself); the search polls `cancel` and returns at once, `cancelled` set, once it is.
  virtual PostureResult generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                 const Stance* stability_stance = nullptr,
                                 const CancellationToken* cancel = nullptr) = 0;
  virtual const Robot& robot() const = 0;
  virtual const NSPGParameters& parameters() const = 0;
  /// Changes take effect at the next generate(), except `check.statics` and
  /// `check.collision`, which the checkers are built with at construction.
  virtual NSPGParameters& parameters() = 0;
};

}  // namespace nspg
