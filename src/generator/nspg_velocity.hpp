#pragma once
// Private: how the NSPG draws and adapts its random velocity ν (§5.2, §5.4), as free
// functions of the candidates' verdicts, so that each rule is tested on its own.

#include <algorithm>
#include <random>
#include <vector>

#include "generator/search.hpp"

namespace nspg::search {

/// The base moves when the candidate is unstable, a link on no chain collides, or a chain
/// constrained by a contact collides (§5.2.1: such a chain moves only through the base).
inline bool baseNeeded(const CandidateState& s, const std::vector<char>& constrained) {
  if (!s.stable || s.base_colliding) return true;
  for (std::size_t c = 0; c < constrained.size(); ++c)
    if (s.chain_colliding[c] && constrained[c]) return true;
  return false;
}

/// ν_c uniform in ±the chain's velocity limits (line 16, Eq. 19a), on the chain's joints under
/// `reading` (tip-to-base: the torso joints between the base and an arm included, in ±`torso_gain`
/// times their limits: the authors' code moved the waist faster than an arm's own joints).
inline void randomChainVelocity(const RobotModel& robot, ChainReading reading, std::size_t chain,
                                std::mt19937_64& rng, Eigen::VectorXd& nu,
                                double torso_gain = 1.0) {
  const auto& vmax = robot.velocityLimits();
  const Chain& c = robot.chains()[chain];
  for (int k : c.velocityIndices(reading)) {
    const bool own = std::find(c.v_indices.begin(), c.v_indices.end(), k) != c.v_indices.end();
    const double bound = own ? vmax[k] : torso_gain * vmax[k];
    nu[k] = uniform(rng, -bound, bound);
  }
}

/// Eq. 19b: the chain's components removed, except on joints it shares with a free chain that
/// still collides in `now` (tip-to-base chains share the torso; SRDF chains share nothing, and
/// then this is the chain's joints zeroed).
inline void zeroChainVelocity(const RobotModel& robot, ChainReading reading,
                              const std::vector<char>& constrained, const CandidateState& now,
                              std::size_t chain, Eigen::VectorXd& nu,
                              bool reshape_constrained = false) {
  const auto& chains = robot.chains();
  for (int k : chains[chain].velocityIndices(reading)) {
    bool kept = false;
    for (std::size_t c = 0; c < constrained.size() && !kept; ++c) {
      if (c == chain || (constrained[c] && !reshape_constrained) || !now.chain_colliding[c])
        continue;
      const auto& v = chains[c].velocityIndices(reading);
      kept = std::find(v.begin(), v.end(), k) != v.end();
    }
    if (!kept) nu[k] = 0.0;
  }
}

/// Lines 11–23: ν = 0, then random joint velocities for each colliding free chain and a
/// random base linear velocity when the base is needed. With `reshape_constrained` a colliding
/// chain in contact gets random joint velocities too (the authors' code; the contacts' task,
/// above the postural one, keeps only their component in its null space).
inline void initialVelocity(const RobotModel& robot, ChainReading reading,
                            const std::vector<char>& constrained, const CandidateState& s,
                            const Eigen::Vector3d& bound, std::mt19937_64& rng, Eigen::VectorXd& nu,
                            bool reshape_constrained = false, double torso_gain = 1.0) {
  nu.setZero();
  for (std::size_t c = 0; c < constrained.size(); ++c)
    if (s.chain_colliding[c] && (!constrained[c] || reshape_constrained))
      randomChainVelocity(robot, reading, c, rng, nu, torso_gain);
  if (baseNeeded(s, constrained)) randomBaseVelocity(bound, rng, nu);
}

/// §5.4 after a candidate: the free chains that start colliding (C_more) get random
/// components (Eq. 19a), those that stop (C_less) lose theirs (19b); constrained chains have
/// none of their own unless `reshape_constrained`; the base as Eq. 20 (adaptBaseVelocity).
inline void updateVelocity(const RobotModel& robot, ChainReading reading,
                           const std::vector<char>& constrained, const CandidateState& was,
                           const CandidateState& now, const Eigen::Vector3d& bound,
                           std::mt19937_64& rng, Eigen::VectorXd& nu,
                           bool reshape_constrained = false, double torso_gain = 1.0) {
  for (std::size_t c = 0; c < constrained.size(); ++c) {
    if (constrained[c] && !reshape_constrained) continue;
    if (now.chain_colliding[c] && !was.chain_colliding[c])
      randomChainVelocity(robot, reading, c, rng, nu, torso_gain);
    if (!now.chain_colliding[c] && was.chain_colliding[c])
      zeroChainVelocity(robot, reading, constrained, now, c, nu, reshape_constrained);
  }
  adaptBaseVelocity(was.stable, now.stable, baseNeeded(now, constrained), bound, rng, nu);
}

}  // namespace nspg::search
