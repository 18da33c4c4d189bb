#pragma once
/// \file planning/contact_planner.hpp
/// A contact planner (paper §6.2): a single-tree OMPL planner grows a tree of stances from the
/// start; every motion it tries is one or more NSPG calls from the parent state's posture, and
/// a stance the NSPG can't solve within its budget is discarded. A state is a stance (contact
/// poses on the support surfaces) plus the posture the NSPG found for it, stable on the smaller
/// of the two stances of each transition.
///
/// The planner's space: the stance frame (x, y on the ground, heading ψ) and, per contact, an
/// offset (dx, dy) in that frame from the contact's start placement, within ±its reach:
///   p_k = (x, y) + R(ψ) (o_k + d_k),  z and orientation from the support at p_k.
/// The metric is Euclidean on (x, y, w ψ, d_1 … d_K) with w = `heading_weight` (m/rad).
/// Moves: `roll` moves every contact in one NSPG call (wheels roll, the support polygon may
/// narrow and widen); `step` moves one contact per transition: the stance without it, then
/// the stance with it placed, for each contact that moved. docs/planning.md has the format.
/// OMPL is an implementation detail: no OMPL or Boost type is in this header.

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/core/cancellation.hpp"
#include "nspg/generator/make_generator.hpp"
#include "nspg/planning/plan_result.hpp"
#include "nspg/planning/planner_spec.hpp"

namespace nspg {

class ContactPlanner {
 public:
  /// `environment` may be null; robot and environment must outlive the planner. Each plan
  /// validates its stances with a generator of `method` (the NSPG, or the constrained-IK
  /// baseline with `constrained_ik`). Throws nspg::Error for a bad spec (validatePlannerSpec).
  ContactPlanner(const Robot& robot, const Environment* environment, PlannerSpec spec,
                 const NSPGParameters& parameters, Method method = Method::NSPG,
                 const ConstrainedIKOptions& constrained_ik = {});
  ~ContactPlanner();

  /// The stance of the planner's contacts at a posture: each frame's x, y (and heading for a
  /// surface contact) on the support below it. Throws nspg::Error naming a contact over no
  /// support.
  Stance startStance(const Eigen::VectorXd& q_start) const;

  /// Plans from q_start (its start stance's posture is the first generator call) with the planner's
  /// random generators seeded by `seed`: with an NSPG iteration budget (T = 0) and no time
  /// limit the same seed gives the same plan. Stops at the goal, the call budget, the time
  /// limit or `cancel` (then `cancelled` is set).
  PlanResult plan(const Eigen::VectorXd& q_start, std::uint64_t seed,
                  const CancellationToken* cancel = nullptr, const PlanProgress& progress = {});

  const PlannerSpec& spec() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nspg
