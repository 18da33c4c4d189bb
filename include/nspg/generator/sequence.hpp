#pragma once
/// \file sequence.hpp
/// A sequence of stances → a sequence of postures (§4, §6): each NSPG call is seeded by the
/// previous posture, and each posture must be stable on the smaller of its stance and the
/// previous one when they differ by one contact, so that consecutive postures connect.

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "nspg/generator/generator.hpp"

namespace nspg {

/// The paper's statistics (Eqs. 22–23, Tables 2–3) over a set of NSPG calls.
struct SequenceStats {
  int calls = 0;
  double t_mean_s = 0;          ///< t̄ (Eq. 22): mean time per call
  double t_success_mean_s = 0;  ///< t̄ over the successful calls only
  double t_hik_ms = 0;          ///< t̄_HIK: mean time per IK solve
  double t_cs_ms = 0;           ///< t̄_CS: mean time per statics check
  double t_cc_ms = 0;           ///< t̄_CC: mean time per collision check
  double iterations_mean = 0;   ///< ī counted directly (the nominal projection counts 0)
  double iterations_eq23 = 0;   ///< ī of Eq. 23: t̄ / (t̄_HIK + t̄_CS + t̄_CC)
  double iterations_per_s = 0;  ///< NSPG iterations per second of NSPG time
  double success_rate = 0;      ///< %
  double fail_cc_pct = 0;       ///< %CC: collision failures / failed candidates
  double fail_cs_pct = 0;       ///< %CS: stability failures / failed candidates
};

SequenceStats computeStats(const std::vector<PostureResult>& results);

/// σ_{i−1} or σ_i, whichever has fewer contacts when one holds all the other's contacts
/// (same frames) plus one; σ_i otherwise.
Stance stabilityStance(const Stance& previous, const Stance& current);

struct SequenceResult {
  std::vector<PostureResult> postures;
  std::vector<Stance> stability_stances;
  std::vector<double> displacement;  ///< ‖q_i ⊖ q_{i−1}‖ (§4), q_0 = q_start
  SequenceStats stats;
};

/// Called after each posture with its index and result.
using SequenceProgress = std::function<void(std::size_t, const PostureResult&)>;

/// One posture per stance, each seeded by the previous successful one (q_start first), each
/// stable on its stability stance; `cancel` is passed to every call.
SequenceResult generateSequence(Generator& generator, const std::vector<Stance>& stances,
                                const Eigen::VectorXd& q_start,
                                const SequenceProgress& progress = {},
                                const CancellationToken* cancel = nullptr);

}  // namespace nspg
