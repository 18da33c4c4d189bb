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
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nspg/cancellation.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/planning/support_surface.hpp"
#include "nspg/posture_generator.hpp"
#include "nspg/robot_model.hpp"
#include "nspg/stance.hpp"

namespace nspg {

enum class ContactMotion { Roll, Step };
const char* toString(ContactMotion motion);  ///< `roll`, `step`
/// Throws nspg::Error naming both spellings.
ContactMotion contactMotionFromString(const std::string& name);

/// A contact the planner places: its template (frame, type, friction, half-sizes, force
/// bounds, upright; the pose comes from the planner) and how far it may move in the stance
/// frame from its start placement.
struct PlannerContact {
  Contact contact;
  /// The offset's box in the stance frame, m: reach_min ≤ (dx, dy) ≤ reach_max (0 inside).
  Eigen::Vector2d reach_min = Eigen::Vector2d::Zero(), reach_max = Eigen::Vector2d::Zero();
};

/// The goal region: a box of world (x, y) for the contacts' centroid or the base.
struct PlanGoal {
  enum class Of { Contacts, Base };
  Of of = Of::Contacts;
  Eigen::Vector2d min = Eigen::Vector2d::Zero(), max = Eigen::Vector2d::Zero();

  /// The distance from (x, y) to the box (0 inside).
  double distance(const Eigen::Vector2d& xy) const;
};
const char* toString(PlanGoal::Of of);  ///< `contacts`, `base`

struct PlannerSpec {
  std::string planner = "rrt";  ///< contactPlannerNames()
  ContactMotion motion = ContactMotion::Roll;
  std::vector<PlannerContact> contacts;  ///< every contact of every stance
  std::vector<SupportSurface> supports;
  /// Sampling bounds of the stance frame's origin (world x, y) and heading ψ (rad; NaN: the
  /// start's heading, fixed).
  Eigen::Vector2d bounds_min = Eigen::Vector2d::Zero(), bounds_max = Eigen::Vector2d::Zero();
  double heading_min = std::numeric_limits<double>::quiet_NaN();
  double heading_max = std::numeric_limits<double>::quiet_NaN();
  double range = 0.2;               ///< the longest motion, in the planner's metric (m)
  double heading_weight = 0.5;      ///< w, m per rad of heading in the metric
  double goal_bias = 0.05;          ///< the share of samples drawn in the goal region
  double min_contact_distance = 0;  ///< m between any two contacts (x, y)
  long max_calls = 2000;            ///< the planner's budget in NSPG calls
  double time_limit = 60;           ///< s of planning (≤ 0: none)
  PlanGoal goal;
};

/// The planners that fit a state holding the posture found from its parent: single-tree
/// planners that never re-parent a state (`rrt`, `est`, `kpiece1`). docs/design.md says why
/// RRT*, the bidirectional planners and those that split motions are left out.
std::vector<std::string> contactPlannerNames();

/// Checks the spec (planner name, contacts, bounds, supports, budgets); throws nspg::Error
/// naming the field.
void validatePlannerSpec(const PlannerSpec& spec, const RobotModel& robot);

/// One NSPG call of a plan: σ, the stance it was made stable on, and its result.
struct PlanStep {
  Stance stance;
  Stance stability_stance;
  PostureResult result;
};

struct PlannerStats {
  bool goal_reached = false;
  std::string message;       ///< why the goal was not reached (empty when it was)
  long states_sampled = 0;   ///< states the planner sampled (uniform, near and goal)
  long motions_checked = 0;  ///< motions tried (each one or more NSPG calls)
  long nspg_calls = 0;
  long nspg_successes = 0;
  long tree_size = 0;  ///< states in the tree, the start included
  double planning_time_s = 0;
  double goal_distance = std::numeric_limits<double>::infinity();  ///< of the path's last state
};

struct PlanResult {
  /// The path from the start, one step per NSPG call: the start stance's posture first, then
  /// each transition's calls in order (a step transition: the stance without the contact, then
  /// with it placed). Without the goal: the path to the state nearest to it.
  std::vector<PlanStep> path;
  PlannerStats stats;
  std::vector<PostureResult> calls;  ///< every NSPG call of the plan, in order (Table 3)
  bool cancelled = false;
};

/// Called after every NSPG call of a plan.
using PlanProgress = std::function<void(const PlannerStats&, const PostureResult&)>;

class ContactPlanner {
 public:
  /// `environment` may be null; robot and environment must outlive the planner. Throws
  /// nspg::Error for a bad spec (validatePlannerSpec).
  ContactPlanner(const RobotModel& robot, const Environment* environment, PlannerSpec spec,
                 const NSPGParameters& parameters);
  ~ContactPlanner();

  /// The stance of the planner's contacts at a posture: each frame's x, y (and heading for a
  /// surface contact) on the support below it. Throws nspg::Error naming a contact over no
  /// support.
  Stance startStance(const Eigen::VectorXd& q_start) const;

  /// Plans from q_start (its start stance's posture is the first NSPG call) with the planner's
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
