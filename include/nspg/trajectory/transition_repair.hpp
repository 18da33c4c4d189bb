#pragma once
/// \file transition_repair.hpp
/// A transition that fails its check (TransitionChecker) is repaired by inserting postures the
/// NSPG finds (§4's postures between two stances):
/// - a lift (σ_to ⊂ σ_from): first a lift-off posture, on σ_from and stable on σ_to (the CoM
///   over the contacts that stay, the lifting one still down), from q_from or, when the NSPG
///   finds none from it, from q_to (its CoM already there, the lifted frame put down); if the way
///   on to q_to still fails, the swing below after it;
/// - a placement (σ_from ⊂ σ_to), or a lift's way on: the swing, two postures on the contacts
///   both stances keep with the moving frame (placed or lifted) raised `swing_height` above the
///   higher of where it is and where it goes (along the vertical for a support facing up,
///   along the normal otherwise), first above where it is, then above where it goes;
/// - a roll (wheels' contacts moved, wheel.hpp): always Appendix A's steer, roll, steer — the
///   steer posture (q_from with each moving wheel steered along its displacement), the roll's
///   end (q_to with those steering angles and the wheels turned by α = d / r), then q_to with
///   the wheels where the roll left them (its rolling joints differ from the NSPG's q_to);
/// - a roll's segment that fails: a posture on the stance halfway along the wheels' lines, from
///   the segment's midpoint, its wheels steered and turned as the roll has them there, each
///   half then checked and repaired in turn, up to `max_depth` levels;
/// - otherwise (and for a lift whose halves still fail): a posture on the contacts both
///   stances keep, from the failing segment's midpoint (projected), each half then checked
///   and repaired in turn, up to `max_depth` levels.
/// What can't be repaired is reported with the first failing sample's time and cause.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/core/cancellation.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/trajectory/trajectory.hpp"
#include "nspg/trajectory/transition_check.hpp"

namespace nspg {

struct TransitionRepairOptions {
  int max_depth = 3;  ///< midpoint insertions nested at most this deep
  /// The segments' timing, the trajectory's (segmentDuration): a segment's samples follow its
  /// path, and one that moves only the base still has a duration, so it is sampled.
  TrajectoryOptions timing;
  double swing_height = 0.05;  ///< m, see above
};

struct RepairedTransition {
  bool feasible = false;
  /// The postures after q_from, in order, q_to last, and the stance each stands on (not
  /// feasible: q_to alone).
  std::vector<Eigen::VectorXd> q;
  std::vector<Stance> stances;
  /// What each posture of `q` is: `lift-off`, `swing`, `midpoint`, `steer`, `roll`, and
  /// `posture` for q_to.
  std::vector<std::string> kinds;
  std::vector<TransitionCheck> checks;  ///< one per segment into q[k], in order
  int inserted = 0;                     ///< postures inserted by the repair
  std::string reason;                   ///< why not feasible: the failing segment's check
};

class TransitionRepair {
 public:
  /// `checker` and `generator` (its robot and environment the checker's) must outlive it.
  TransitionRepair(TransitionChecker& checker, Generator& generator,
                   const TransitionRepairOptions& options = {});

  /// The NSPG calls poll `cancel`: once cancelled, repair throws nspg::Cancelled.
  RepairedTransition repair(const Eigen::VectorXd& q_from, const Stance& from,
                            const Eigen::VectorXd& q_to, const Stance& to,
                            const CancellationToken* cancel = nullptr);

 private:
  PostureResult generate(const Stance& stance, const Eigen::VectorXd& q, const Stance& stability);
  bool segment(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b,
               const Stance& sb, const char* kind_b, int depth, RepairedTransition& out);
  bool chain(const Eigen::VectorXd& a, const Stance& sa, const std::vector<Eigen::VectorXd>& qs,
             const std::vector<Stance>& stances, const std::vector<const char*>& kinds, int depth,
             RepairedTransition& out);
  bool swing(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b, const Stance& sb,
             const char* kind_b, int depth, RepairedTransition& out);
  bool roll(const Eigen::VectorXd& a, const Stance& sa, const Eigen::VectorXd& b, const Stance& sb,
            const std::vector<RollingContact>& rolling, RepairedTransition& out);

  TransitionChecker& checker_;
  Generator& generator_;
  TransitionRepairOptions options_;
  const CancellationToken* cancel_ = nullptr;
};

}  // namespace nspg
