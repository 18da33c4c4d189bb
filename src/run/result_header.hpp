#pragma once
// What runScenario and planScenario write the same way at the head of a result.

#include <string>

#include "nspg/io/run_result.hpp"
#include "nspg/run/run_scenario.hpp"

namespace nspg {

/// Now, ISO 8601 in UTC.
std::string isoNow();

/// The inputs as resolved: version, scenario, method, robot, obstacles, start, parameters with
/// the options' overrides, seed and repetitions (checked: at least one, no seed overflow).
RunResult resultHeader(const LoadedScenario& scenario, const RunOptions& options);

}  // namespace nspg
