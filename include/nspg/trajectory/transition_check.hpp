#pragma once
/// \file transition_check.hpp
/// Eq. 17 (§4) on one segment between consecutive postures q_from (on σ_from) and q_to (on
/// σ_to): the segment sampled so finely that no point of the robot moves more than
/// `resolution` between samples; the samples between the ends projected onto the contacts the
/// two stances share unchanged (ContactProjection) and checked like a posture (PostureChecker)
/// on that common stance: held within `max_contact_drift`, joint limits, static stability on
/// it, and self- and environment collisions with the contact exemptions of both stances (a
/// lifting foot touches the floor at its contact until it is off, a placed one from when it is
/// down). A wheel's contact that moves (a roll) is held on the straight line between its
/// positions at the segment's time scaling, and stability checked on that interpolated stance.
/// The ends are the postures themselves, checked on their stances (q_to stable on the smaller
/// stance, as the NSPG made it). A lift (σ_to ⊂ σ_from) interpolated straight fails by this reading
/// as soon as the lifting foot leaves its contact before the CoM is over the others: it needs a
/// lift-off posture inserted (the repair).

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/posture_check.hpp"
#include "nspg/stance/stance.hpp"
#include "nspg/trajectory/contact_projection.hpp"
#include "nspg/trajectory/cubic_segment.hpp"
#include "nspg/trajectory/wheel.hpp"

namespace nspg {

/// The contacts of `from` that `to` keeps where they are (same frame, position, orientation).
Stance commonStance(const Stance& from, const Stance& to);

/// A wheel's contact that moves from one stance to the next (Appendix A's roll): checked on
/// the straight line between its two positions.
struct RollingContact {
  Contact from, to;
  WheelJoints wheel;  ///< its steering and rolling joints
};

/// The contacts of `from` whose frame is a wheel at q (findWheels) and that `to` has at
/// another position with the same normal.
std::vector<RollingContact> rollingContacts(const RobotModel& robot, const Stance& from,
                                            const Stance& to, const Eigen::VectorXd& q);

struct TransitionCheckOptions {
  double resolution = 0.01;  ///< m: the most any robot point moves between samples
  /// m: a held contact's worst residual after projection: what a trajectory written at the
  /// checked samples may drift (docs/result-format.md)
  double max_contact_drift = 0.001;
  int max_samples = 4096;  ///< per segment; a finer one throws nspg::Error
  /// m: the samples' distance to the nearest obstacle is measured up to this (0: not measured),
  /// at every `clearance_stride`-th sample and the last: the near misses. A distance query
  /// costs several checks, the more the farther it looks (on a scanned floor, 0.1 m costs 10×
  /// an NSPG iteration per sample, 0.02 m 2×: benchmarks.md).
  double clearance_range = 0.02;
  int clearance_stride = 5;
  ContactProjectionOptions projection;
  /// Statics and collision options of the samples' checks (its eps_position is replaced by
  /// max_contact_drift).
  PostureCheckOptions check;
};

struct TransitionCheck {
  bool feasible = false;
  int samples = 0;                ///< checked, both ends included
  double worst_drift = 0;         ///< m: held contacts after projection, over the samples
  double worst_drift_before = 0;  ///< m: the same of the interpolated q, before projection
  /// m: the nearest obstacle over the feasible samples (exempt contacts aside); infinite when
  /// nothing was within clearance_range.
  double min_clearance = std::numeric_limits<double>::infinity();
  int first_failure = -1;  ///< the first failing sample's index, −1 when feasible
  double first_failure_time = std::numeric_limits<double>::quiet_NaN();  ///< s
  std::string reason;                                                    ///< its checks' reasons
  /// The projected samples (q in Pinocchio's order) and their times.
  std::vector<double> times;
  std::vector<Eigen::VectorXd> q;
};

/// The samples of a segment as TransitionChecker::check takes them, unchecked.
struct TransitionSamples {
  std::vector<double> times;       ///< s, on the segment's clock
  std::vector<Eigen::VectorXd> q;  ///< the ends as they are, the samples between projected
};

class TransitionChecker {
 public:
  /// `environment` null: self-collisions only. Both must outlive the checker.
  TransitionChecker(const Robot& robot, const Environment* environment,
                    const TransitionCheckOptions& options = {});
  ~TransitionChecker();

  /// Sample times 0 = t_0 < … < t_n = T with every collision link's points moving at most
  /// `resolution` between consecutive ones (bound: the link frame's displacement plus its
  /// rotation angle times the farthest point of its geometry), n doubled from 8 until it holds.
  std::vector<double> sampleTimes(const CubicSegment& segment);

  /// The check of `segment` from a posture on `from` to one on `to`, as above. Stops at the
  /// first failing sample. `cancel` is polled before every sample: once cancelled, it throws
  /// nspg::Cancelled.
  TransitionCheck check(const CubicSegment& segment, const Stance& from, const Stance& to,
                        const CancellationToken* cancel = nullptr);

  /// The samples check() takes of `segment` (the same times, the same projections), without
  /// checking them: what a trajectory writes, so that the file is the curve that was checked.
  /// The samples depend on the segment's path only (their times scale with its duration).
  TransitionSamples samples(const CubicSegment& segment, const Stance& from, const Stance& to);

 private:
  struct Impl;
  struct Walk;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
