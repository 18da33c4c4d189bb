#pragma once
/// \file run/result_file.hpp
/// result.json (docs/result-format.md, docs/result.schema.json): a RunResult written and read
/// by one module. The file carries `format_version`; a file of another version is refused with
/// a message that says which versions this nspg reads.

#include <string>
#include <vector>

#include "nspg/io/run_result.hpp"

namespace nspg {

/// The format this nspg writes, and the only one it reads.
constexpr int kResultFormatVersion = 2;

/// result.json's text.
std::string resultToJson(const RunResult& result);

/// A result from result.json's text; `source` names it in errors ("FILE: key 'postures[3].q':
/// ..."). Throws nspg::Error for text that is not JSON, a missing or mistyped key, a number
/// that is not finite, or another format_version.
RunResult resultFromJson(const std::string& text, const std::string& source);

/// Writes result.json whole or not at all: into a temporary file of a unique name in the
/// same folder, then renamed over `path` (two runs racing leave one run's file, whole).
void writeResultFile(const RunResult& result, const std::string& path);

RunResult readResultFile(const std::string& path);

/// One record of result.json as its JSON text (docs/result-format.md), for those that embed
/// or compare records: the viewer's page, merging results.
std::string robotJson(const RobotDescription& robot);
std::string environmentJson(const std::vector<Obstacle>& obstacles);
std::string parametersJson(const NSPGParameters& parameters);
std::string postureJson(const PostureRecord& record);
std::string transitionJson(const TransitionRecord& record);
std::string statsJson(const SequenceStats& stats);

}  // namespace nspg
