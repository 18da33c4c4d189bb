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
/// `reading` (tip-to-base: the torso joints between the base and an arm included).
inline void randomChainVelocity(const RobotModel& robot, ChainReading reading, std::size_t chain,
                                std::mt19937_64& rng, Eigen::VectorXd& nu) {
  const auto& vmax = robot.velocityLimits();
  for (int k : robot.chains()[chain].velocityIndices(reading))
    nu[k] = uniform(rng, -vmax[k], vmax[k]);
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
                            bool reshape_constrained = false) {
  nu.setZero();
  for (std::size_t c = 0; c < constrained.size(); ++c)
    if (s.chain_colliding[c] && (!constrained[c] || reshape_constrained))
      randomChainVelocity(robot, reading, c, rng, nu);
  if (baseNeeded(s, constrained)) randomBaseVelocity(bound, rng, nu);
}

/// §5.4 after a candidate: the free chains that start colliding (C_more) get random
/// components (Eq. 19a), those that stop (C_less) lose theirs (19b); constrained chains have
/// none of their own unless `reshape_constrained`; the base as Eq. 20 (adaptBaseVelocity).
inline void updateVelocity(const RobotModel& robot, ChainReading reading,
                           const std::vector<char>& constrained, const CandidateState& was,
                           const CandidateState& now, const Eigen::Vector3d& bound,
                           std::mt19937_64& rng, Eigen::VectorXd& nu,
                           bool reshape_constrained = false) {
  for (std::size_t c = 0; c < constrained.size(); ++c) {
    if (constrained[c] && !reshape_constrained) continue;
    if (now.chain_colliding[c] && !was.chain_colliding[c])
      randomChainVelocity(robot, reading, c, rng, nu);
    if (!now.chain_colliding[c] && was.chain_colliding[c])
      zeroChainVelocity(robot, reading, constrained, now, c, nu, reshape_constrained);
  }
  adaptBaseVelocity(was.stable, now.stable, baseNeeded(now, constrained), bound, rng, nu);
}

}  // namespace nspg::search
