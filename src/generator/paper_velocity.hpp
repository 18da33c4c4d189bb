#pragma once
// Private: the NSPG's null-space velocity as the paper draws it (§5.2–5.4, Algorithm 1): random
// on the colliding free chains and the base, adapted after every candidate (Eqs. 18–20), drawn
// afresh every N iterations. The policy search::run calls; the directed strategy builds on it.

#include "generator/nspg_velocity.hpp"
#include "generator/search.hpp"

namespace nspg::search {

class PaperVelocity {
 public:
  /// `core` is the generator's; `report` receives the colliding chains of each candidate.
  PaperVelocity(SearchCore& core, CollisionReport& report) : s_(core), report_(report) {}

  void evaluate(bool met, CandidateState& st, PostureResult& out) {
    s_.evaluate(met, &report_, st, out);
  }
  void initialVelocity(const CandidateState& st) { draw(st, s_.nu); }
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    adapt(was, now, s_.nu);
  }
  bool resetDue(long iteration) { return s_.resetDue(iteration); }
  void ikFailed() {}
  void solved(const IKResult&) {}
  void describe(std::ostream&) const {}

 protected:
  const std::vector<char>& constrained() const { return s_.stance->constrainedChains(); }
  /// ν drawn for a candidate (§5.2) into `nu`.
  void draw(const CandidateState& st, Eigen::VectorXd& nu) {
    search::initialVelocity(s_.robot, s_.params.chains, constrained(), st,
                            s_.params.base_velocity_bound, s_.rng, nu, reshape(),
                            s_.params.torso_gain);
  }
  /// `nu` adapted from one candidate to the next (§5.4).
  void adapt(const CandidateState& was, const CandidateState& now, Eigen::VectorXd& nu) {
    search::updateVelocity(s_.robot, s_.params.chains, constrained(), was, now,
                           s_.params.base_velocity_bound, s_.rng, nu, reshape(),
                           s_.params.torso_gain);
  }

  /// parameters.reshape_constrained, unless the strategy moves constrained chains its own way.
  bool reshape() const { return reshape_allowed_ && s_.params.reshape_constrained; }

  SearchCore& s_;
  CollisionReport& report_;
  bool reshape_allowed_ = true;
};

}  // namespace nspg::search
