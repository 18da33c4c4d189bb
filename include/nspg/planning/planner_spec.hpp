#pragma once
/// \file planning/planner_spec.hpp
/// What the contact planner is asked (docs/planning.md): the planner, the motion, the contacts
/// it places and how far each may reach, the support surfaces, the bounds, the budgets and
/// the goal. Data only, so that readers and results need not know the planner.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "nspg/planning/support_surface.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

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
  std::string planner = "rrt_prefix";  ///< contactPlannerNames()
  ContactMotion motion = ContactMotion::Roll;
  std::vector<PlannerContact> contacts;  ///< every contact of every stance
  std::vector<SupportSurface> supports;
  /// Sampling bounds of the stance frame's origin (world x, y) and heading ψ (rad; NaN: the
  /// start's heading, fixed).
  Eigen::Vector2d bounds_min = Eigen::Vector2d::Zero(), bounds_max = Eigen::Vector2d::Zero();
  double heading_min = std::numeric_limits<double>::quiet_NaN();
  double heading_max = std::numeric_limits<double>::quiet_NaN();
  double range = 0.2;           ///< the longest motion, in the planner's metric (m)
  double heading_weight = 0.5;  ///< w, m per rad of heading in the metric
  double goal_bias = 0.05;      ///< the share of samples drawn in the goal region
  /// The longest sub-step of a motion, in the planner's metric (m): each sub-step is validated
  /// by generator calls from the previous one's posture, and a motion keeps the sub-steps it
  /// reached (0: one sub-step, the whole motion, all or nothing).
  double substep = 0.03;
  double min_contact_distance = 0;  ///< m between any two contacts (x, y)
  /// `step`: how far a contact's yaw may turn from the stance frame's heading, rad (each
  /// contact's placement is its own SE(2) pose; the frame's heading is their mean).
  double yaw_reach = 0.2;
  /// Pairs of contacts (frames) whose offsets are mirror images about the stance frame's x
  /// axis, d_b = (d_a.x, −d_a.y): an axle's wheels or a pair of feet narrow and widen their
  /// track together. Their reach boxes must mirror each other.
  std::vector<std::pair<std::string, std::string>> mirror;
  /// The offsets of a goal sample: those of the start placements, or those of the tree
  /// state nearest to the goal (the track that got furthest).
  enum class GoalOffsets { Start, Nearest };
  GoalOffsets goal_offsets = GoalOffsets::Nearest;
  /// The iteration budget of each planner call (< 0: the parameters' own alone). 200 covers
  /// 95 % of the successful calls measured on the corridors (docs/planning.md).
  long call_iterations = 200;
  long max_calls = 2000;   ///< the planner's budget in NSPG calls
  double time_limit = 60;  ///< s of planning (≤ 0: none)
  PlanGoal goal;
};

/// The planners that fit a state holding the posture found from its parent: single-tree
/// planners that never re-parent a state (`rrt`, `est`, `kpiece1`). docs/design.md says why
/// RRT*, the bidirectional planners and those that split motions are left out.
std::vector<std::string> contactPlannerNames();

const char* toString(PlannerSpec::GoalOffsets offsets);  ///< `start`, `nearest`
/// Throws nspg::Error naming both spellings.
PlannerSpec::GoalOffsets goalOffsetsFromString(const std::string& name);

/// For each contact the index of its mirror partner (−1: none); throws nspg::Error naming
/// the pair when a frame is not a planner contact, is in two pairs, or the boxes don't mirror.
std::vector<int> mirrorPartners(const PlannerSpec& spec);

/// Checks the spec (planner name, contacts, bounds, supports, mirror pairs, budgets); throws
/// nspg::Error naming the field.
void validatePlannerSpec(const PlannerSpec& spec, const RobotModel& robot);

}  // namespace nspg
