#pragma once
// The `planner:` and `goal:` keys of a scenario (docs/planning.md).

#include <vector>

#include "io/yaml_reader.hpp"
#include "nspg/planning/planner_spec.hpp"

namespace nspg::yaml {

/// `planner` and `goal` onto a spec; supports named `{obstacle: NAME}` come from `obstacles`
/// (none given: every half-space of the environment). Errors name the file, line and key.
PlannerSpec readPlanner(const Field& planner, const Field& goal,
                        const std::vector<Obstacle>& obstacles);

}  // namespace nspg::yaml
