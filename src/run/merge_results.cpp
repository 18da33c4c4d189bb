#include "nspg/run/merge_results.hpp"

#include <algorithm>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/io/result_file.hpp"

namespace nspg {
namespace {

// Why piece `b` is not a piece of the same run as `a`, or empty.
std::string mismatch(const RunResult& a, const RunResult& b) {
  if (b.planner) return "it is a plan (plans are not merged)";
  if (a.scenario_name != b.scenario_name)
    return "scenario '" + b.scenario_name + "', not '" + a.scenario_name + "'";
  if (a.scenario_file != b.scenario_file)
    return "scenario file " + b.scenario_file + ", not " + a.scenario_file;
  if (a.method != b.method) return "method " + b.method + ", not " + a.method;
  if (robotJson(a.robot) != robotJson(b.robot)) return "another robot";
  if (environmentJson(a.obstacles) != environmentJson(b.obstacles)) return "other obstacles";
  if (a.start.size() != b.start.size() || a.start != b.start) return "another start posture";
  NSPGParameters pa = a.parameters, pb = b.parameters;
  pa.seed = pb.seed = 0;
  if (parametersJson(pa) != parametersJson(pb)) return "other parameters";
  return {};
}

}  // namespace

RunResult mergeResults(std::vector<RunResult> pieces) {
  if (pieces.empty()) throw Error("mergeResults: no result to merge");
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const RunResult& a, const RunResult& b) { return a.seed < b.seed; });
  RunResult out = pieces.front();
  out.postures.clear();
  out.transitions.clear();
  out.repetitions = 0;
  out.transition_repetitions = 0;
  bool transitions_open = true;  // every repetition so far has its transitions
  std::vector<PostureResult> all;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    RunResult& piece = pieces[k];
    const std::string at =
        "mergeResults: piece " + std::to_string(k) + " (seed " + std::to_string(piece.seed) + "): ";
    const std::string why = mismatch(pieces.front(), piece);
    if (!why.empty()) throw Error(at + why);
    const std::uint64_t expected = out.seed + static_cast<std::uint64_t>(out.repetitions);
    if (piece.seed != expected)
      throw Error(at + "seeds must follow each other: expected seed " + std::to_string(expected) +
                  (piece.seed < expected ? " (the seeds overlap)" : " (a gap in the seeds)"));
    const long offset = static_cast<long>(out.postures.size());
    if (transitions_open) {
      for (TransitionRecord t : piece.transitions) {
        t.repetition += out.repetitions;
        if (t.from >= 0) t.from += offset;
        t.to += offset;
        out.transitions.push_back(std::move(t));
      }
      out.transition_repetitions += piece.transition_repetitions;
      transitions_open = piece.transition_repetitions == piece.repetitions;
    }
    for (PostureRecord& rec : piece.postures) {
      rec.repetition += out.repetitions;
      all.push_back(rec.result);
      out.postures.push_back(std::move(rec));
    }
    out.repetitions += piece.repetitions;
    out.created = std::max(out.created, piece.created);
  }
  out.stats = computeStats(all);
  out.success = out.failed() == 0;
  return out;
}

}  // namespace nspg
