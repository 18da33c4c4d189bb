#pragma once
// The options that override a search's parameters: `--seed`, and one option per parameter of
// schema::parameters() (`--max-iterations`, `--timeout`, `--strategy`, ...), each taken as text
// and parsed with the input files' rules (core/input_limits.hpp), so that a value the files
// refuse is refused here too, with the option named.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "nspg/core/input_limits.hpp"
#include "nspg/io/schema.hpp"

namespace nspg::cli {

/// `--max-iterations` for `max_iterations`.
inline std::string optionName(const std::string& key) {
  std::string s = "--" + key;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

struct SearchOptions {
  std::string seed;
  std::map<std::string, std::string> values;  ///< parameter → its option's text (empty: unset)

  void add(CLI::App* cmd, const std::string& seed_help) {
    cmd->add_option("--seed", seed, seed_help + " (an integer in [0, 2^64 - 1])");
    for (const auto& f : schema::parameters().fields) {
      if (!f.overridable) continue;
      auto* opt = cmd->add_option(
          optionName(f.key), values[f.key],
          f.doc + " [" + schema::describe(f) + "; overrides parameters." + f.key + "]");
      if (f.type == schema::Type::Choice) opt->check(CLI::IsMember(f.choices));
    }
  }

  std::optional<std::uint64_t> seedValue() const {
    if (seed.empty()) return std::nullopt;
    return limits::parseUnsigned(seed, std::numeric_limits<std::uint64_t>::max(), "--seed");
  }
  /// The options given, checked (nspg::Error naming the option).
  schema::ParameterOverrides overrides() const {
    schema::ParameterOverrides o;
    for (const auto& [key, text] : values)
      if (!text.empty()) o.setText(key, text, optionName(key));
    return o;
  }
};

/// A positive int option's text, e.g. --repetitions.
inline std::optional<int> positiveInt(const std::string& text, const std::string& what) {
  if (text.empty()) return std::nullopt;
  return static_cast<int>(limits::parseInteger(text, 1, std::numeric_limits<int>::max(), what));
}

}  // namespace nspg::cli
