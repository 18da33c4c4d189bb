#pragma once
/// \file io/scenario.hpp
/// Scenario files (YAML), the input of `nspg run`: a robot, a start posture, an environment,
/// a sequence of stances (explicit, or made by the walk / roll generators of
/// stance_patterns.hpp), NSPG parameters, a seed and a number of repetitions. The format is
/// in docs/scenarios.md. Every error names the file, the line and the key at fault.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/planning/planner_spec.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

struct Scenario {
  std::string path;  ///< absolute
  std::string name;  ///< `name`, else the file's stem
  std::string description;
  RobotSource robot;
  /// `start`: a reference posture's name and/or nq numbers, and an optional base placement.
  std::string start_posture;
  Eigen::VectorXd start_values;
  std::optional<Eigen::Vector3d> start_base_position;
  std::optional<Eigen::Quaterniond> start_base_orientation;
  int start_line = 0;
  std::vector<Obstacle> obstacles;  ///< files absolute
  /// σ_1 … σ_n, the generators expanded; for each, the key it came from (`stances[2]`,
  /// `stances[3].walk`) and the lines of its contacts, for messages.
  std::vector<Stance> stances;
  std::vector<std::string> stance_keys;
  std::vector<std::vector<int>> stance_contact_lines;
  /// True when ScenarioReadOptions::stance_limit cut the sequence short.
  bool stances_truncated = false;
  /// `planner` and `goal` (docs/planning.md), the input of `nspg plan`; `stances` may then be
  /// left out. Checked against the robot by loadScenario.
  std::optional<PlannerSpec> planner;
  int planner_line = 0;
  NSPGParameters parameters;  ///< `parameters.seed` is `seed`
  std::uint64_t seed = 0;
  int repetitions = 1;
  /// "FILE:LINE: key '...': ..." for what is valid but likely a mistake (no timeout and no
  /// iteration budget); the library prints nothing, the caller shows them.
  std::vector<std::string> warnings;
};

struct ScenarioReadOptions {
  /// The most stances the sequence may have, generators expanded: more is an error naming
  /// the key and the count, found before the stances are made.
  std::size_t max_stances = limits::kDefaultMaxStances;
  /// K > 0: keep only σ_1 … σ_K (`nspg run --limit K`): a generator makes only the stances
  /// kept and the entries of `stances` after the K-th stance are not read; 0: every stance.
  std::size_t stance_limit = 0;
};

/// Reads the file and checks its syntax, types and ranges (core/input_limits.hpp) and a key
/// given twice, generators expanded; throws nspg::Error "FILE:LINE: key '...': ...". Files
/// it names must exist.
Scenario readScenarioFile(const std::string& path, const ScenarioReadOptions& options);
/// readScenarioFile with the default options (at most 100,000 stances, all kept).
Scenario readScenarioFile(const std::string& path);

/// The obstacles with their geometry built (point clouds and meshes read now).
Environment scenarioEnvironment(const Scenario& scenario);

/// q_start for a loaded robot; throws nspg::Error naming the file, the line and `start`.
Eigen::VectorXd scenarioStart(const Scenario& scenario, const RobotModel& robot);

/// Every stance checked against the robot (frames, values, no frame twice), errors naming
/// the file, the contact's line and the stance's key.
void validateScenarioStances(const Scenario& scenario, const RobotModel& robot);

}  // namespace nspg
