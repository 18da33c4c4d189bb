#pragma once
/// \file planning/plan_result.hpp
/// What a plan gives: the path of NSPG calls, the planner's statistics, every call.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "nspg/generator/posture_generator.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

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

/// One state of the planner's tree, for the viewer and for asking where a plan stopped.
struct PlanTreeState {
  int parent = -1;                                     ///< its parent's index (−1: the start)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< its contacts' centroid, world (x, y)
  double heading = 0;                                  ///< ψ of its stance frame, rad
  long calls = 0;            ///< the NSPG calls of the transition that made it (each succeeded)
  long failed_calls = 0;     ///< the calls of motions from it that found no posture
  double goal_distance = 0;  ///< m to the goal region (0: in it)
};

struct PlanResult {
  /// The path from the start, one step per NSPG call: the start stance's posture first, then
  /// each transition's calls in order (a step transition: the stance without the contact, then
  /// with it placed). Without the goal: the path to the state nearest to it.
  std::vector<PlanStep> path;
  PlannerStats stats;
  std::vector<PostureResult> calls;  ///< every NSPG call of the plan, in order (Table 3)
  std::vector<PlanTreeState> tree;   ///< every state of the tree, the start first
  bool cancelled = false;
};

/// Called after every NSPG call of a plan.
using PlanProgress = std::function<void(const PlannerStats&, const PostureResult&)>;

}  // namespace nspg
