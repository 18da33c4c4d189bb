#pragma once
/// \file run/merge_results.hpp
/// Results of one scenario run in pieces (repetitions split over processes or machines, each
/// piece a run with its own first seed) merged into the result of one run over all their
/// seeds: the same postures, records and statistics as runScenario with the first seed and
/// every repetition (timing fields aside).

#include <vector>

#include "nspg/io/run_result.hpp"

namespace nspg {

/// The pieces, in the order of their seeds, as one result: postures, transitions and
/// repetition numbers renumbered, the statistics recomputed over every call (computeStats).
/// The pieces must be runs (not plans) of the same scenario, method, robot and parameters
/// (seed aside), whose seeds follow each other (piece k+1 starts at piece k's seed plus its
/// repetitions) with no gap or overlap; throws nspg::Error naming the piece at fault.
RunResult mergeResults(std::vector<RunResult> pieces);

}  // namespace nspg
