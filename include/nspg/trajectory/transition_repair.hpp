#pragma once
/// \file transition_repair.hpp
/// A transition that fails its check (TransitionChecker) is repaired by inserting postures the
/// NSPG finds (§4's postures between two stances):
/// - a lift (σ_to ⊂ σ_from): first a lift-off posture, on σ_from and stable on σ_to (the CoM
///   over the contacts that stay, the lifting one still down), from q_from;
/// - otherwise (and for a lift whose halves still fail): a posture on the contacts both
///   stances keep, from the failing segment's midpoint (projected), each half then checked
///   and repaired in turn, up to `max_depth` levels.
/// What can't be repaired is reported with the first failing sample's time and cause.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/posture_generator.hpp"
#include "nspg/trajectory/transition_check.hpp"

namespace nspg {

struct TransitionRepairOptions {
  int max_depth = 3;  ///< midpoint insertions nested at most this deep
  double duration_factor = 1.0;
};

struct RepairedTransition {
  bool feasible = false;
  /// The postures after q_from, in order, q_to last, and the stance each stands on.
  std::vector<Eigen::VectorXd> q;
  std::vector<Stance> stances;
  std::vector<TransitionCheck> checks;  ///< one per segment, in order
  int inserted = 0;                     ///< postures inserted by the repair
  std::string reason;                   ///< why not feasible: the failing segment's check
};

class TransitionRepair {
 public:
  /// `checker` and `generator` (its robot and environment the checker's) must outlive it.
  TransitionRepair(TransitionChecker& checker, PostureGenerator& generator,
                   const TransitionRepairOptions& options = {});

  RepairedTransition repair(const Eigen::VectorXd& q_from, const Stance& from,
                            const Eigen::VectorXd& q_to, const Stance& to);

 private:
  bool segment(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
               const Stance& sb, int depth, RepairedTransition& out);

  TransitionChecker& checker_;
  PostureGenerator& generator_;
  TransitionRepairOptions options_;
};

}  // namespace nspg
