#pragma once
/// \file io/run_result.hpp
/// What a run of a scenario produced, as one value: the inputs as they were resolved (robot
/// files, obstacles, start posture, parameters), one record per NSPG call and the paper's
/// statistics. result_file.hpp writes it to result.json and reads it back; the CLI, the
/// benches and the viewer work on this value, never on the JSON text.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "nspg/collision/clearance.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/planning/plan_result.hpp"
#include "nspg/planning/planner_spec.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// The robot as a result names it: enough to load it again (RobotSource) and to read q.
struct RobotDescription {
  std::string name, urdf, srdf;
  std::vector<std::string> package_dirs;
  std::string root_joint;  ///< `freeflyer` or `urdf`
  std::vector<std::string> joint_names;
  int nq = 0, nv = 0;
  double mass = 0;
};

RobotDescription describeRobot(const RobotModel& robot);

/// The robot's files, to load it again (its SRDF read leniently: a result is drawn or
/// re-checked, and the names it uses were checked when it was made).
RobotSource robotSource(const RobotDescription& robot);

/// One NSPG call of a run: σ_i, the stance it was made stable on, its result, and its
/// displacement ‖q_i ⊖ q_seed‖ from the posture that seeded it.
struct PostureRecord {
  std::size_t index = 0;  ///< i, the stance's index in the sequence
  int repetition = 0;
  std::uint64_t seed = 0;  ///< the repetition's seed
  Stance stance;
  Stance stability_stance;
  PostureResult result;
  double displacement = 0;
  /// Its clearance, when the run checked its transitions (found postures only).
  std::optional<Clearance> clearance;
};

/// A posture the repair of a transition inserted (transition_repair.hpp).
struct Waypoint {
  Eigen::VectorXd q;
  std::string kind;  ///< `lift-off`, `swing`, `touch-down`, `midpoint`
  Stance stance;     ///< the contacts it stands on
};

/// The start posture placed on the first stance (run/start_placement.hpp): q_start projected
/// onto its contacts and checked like any posture.
struct StartPlacement {
  Eigen::VectorXd q;
  bool feasible = false;      ///< its check on the first stance
  std::string reasons;        ///< the check's reasons ("" when feasible)
  double worst_position = 0;  ///< m, its contacts' worst residual
  double moved = 0;           ///< max |q ⊖ q_start| over the coordinates (rad or m)
};

/// The transition (Eq. 17) of one repetition from a posture (or q_start) to the next stance's:
/// its cubic segments checked at the stated resolution and, where they fail, repaired.
struct TransitionRecord {
  int repetition = 0;
  long from = -1;  ///< index in RunResult::postures; −1: the start posture
  long to = 0;     ///< index in RunResult::postures
  /// False where `from` or `to` has no posture: the trajectory splits there, nothing is checked.
  bool interpolated = true;
  bool feasible = false;
  double duration = 0;     ///< s, the segments' smallest durations (× the factor) together
  int samples = 0;         ///< checked, over its segments
  double worst_drift = 0;  ///< m: held contacts after projection
  double min_clearance = std::numeric_limits<double>::infinity();  ///< m, over the samples
  std::vector<Waypoint> waypoints;  ///< inserted, in order (q_to not included)
  std::string reason;               ///< why not feasible: the first failing sample's cause
};

/// One plan of `nspg plan` (a repetition): what the planner did.
struct PlannerRun {
  int repetition = 0;
  std::uint64_t seed = 0;
  PlannerStats stats;
  std::size_t path_postures = 0;    ///< the path's NSPG calls (postures) in `postures`
  std::vector<PlanTreeState> tree;  ///< the planner's tree (PlanResult::tree)
};

/// `nspg plan`'s section of a result: the planner, its goal and budgets, one record per plan,
/// and the paper's statistics over every NSPG call the planner made (Table 3 as §6.2 counts).
struct PlannerSummary {
  std::string planner;  ///< contactPlannerNames()
  std::string motion;   ///< roll, step
  PlanGoal goal;
  long max_calls = 0;
  double time_limit = 0;
  long call_iterations = -1;  ///< each call's iteration budget (< 0: the parameters' alone)
  std::vector<PlannerRun> runs;
  SequenceStats calls;
  /// Every plan reached the goal.
  bool goalReached() const;
};

struct RunResult {
  std::string nspg_version;
  std::string scenario_name, scenario_file, scenario_description;
  std::string method;  ///< toString(Method): `nspg` or `constrained-ik`
  RobotDescription robot;
  std::vector<Obstacle> obstacles;
  Eigen::VectorXd start;  ///< q_start, as given
  /// q_start placed on the first stance, the run's or plan's actual start (absent from results
  /// written before 2026-12-25: they began from `start`).
  std::optional<StartPlacement> start_placed;
  /// The posture the run began from: the placed start, or `start` for an older result.
  const Eigen::VectorXd& startPosture() const { return start_placed ? start_placed->q : start; }
  NSPGParameters parameters;
  std::uint64_t seed = 0;  ///< the first repetition's; repetition r uses seed + r
  int repetitions = 1;
  std::vector<PostureRecord> postures;  ///< in the order generated
  SequenceStats stats;
  /// Consecutive postures' transitions, in order (run with transitions checked; empty
  /// otherwise). `transition_repetitions`: how many repetitions have theirs (the first ones).
  std::vector<TransitionRecord> transitions;
  int transition_repetitions = 0;
  double transition_resolution = 0;  ///< m, the checks' resolution
  double transition_max_drift = 0;   ///< m, the held contacts' limit
  /// `nspg plan` only: `postures` are then each plan's path, in order.
  std::optional<PlannerSummary> planner;
  bool success = false;  ///< every posture found (a plan: and every goal reached)
  std::string created;   ///< ISO 8601, UTC

  /// Postures not found.
  int failed() const;
};

}  // namespace nspg
