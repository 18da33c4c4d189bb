#pragma once
// The options that override what a file gives a record: one option per overridable field of
// its schema (`--max-iterations`, `--timeout`, `--strategy`, ... for the NSPG parameters;
// `--planner`, `--time-limit`, `--max-calls`, ... for the planner), each taken as text and
// parsed with the input files' rules (core/input_limits.hpp), so that a value the files refuse
// is refused here too, with the option named; and `--seed`.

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
inline std::string optionName(const std::string& name) {
  std::string s = "--" + name;
  for (char& c : s)
    if (c == '_') c = '-';
  return s;
}

template <class Record>
struct OverrideOptions {
  std::map<std::string, std::string> values;  ///< override → its option's text (empty: unset)

  void add(CLI::App* cmd, const schema::RecordSchema<Record>& s, const std::string& file_key) {
    for (const auto& f : s.fields) {
      if (!f.overridable) continue;
      const std::string& name = schema::overrideName(f);
      auto* opt = cmd->add_option(
          optionName(name), values[name],
          f.doc + " [" + schema::describe(f) + "; overrides " + file_key + "." + f.key + "]");
      if (f.type == schema::Type::Choice) opt->check(CLI::IsMember(f.choices));
    }
  }
  /// The options given, checked (nspg::Error naming the option).
  schema::Overrides<Record> overrides() const {
    schema::Overrides<Record> o;
    for (const auto& [name, text] : values)
      if (!text.empty()) o.setText(name, text, optionName(name));
    return o;
  }
};

/// `--seed` and the NSPG parameters' options.
struct SearchOptions {
  std::string seed;
  OverrideOptions<NSPGParameters> parameters;

  void add(CLI::App* cmd, const std::string& seed_help) {
    cmd->add_option("--seed", seed, seed_help + " (an integer in [0, 2^64 - 1])");
    parameters.add(cmd, schema::parameters(), "parameters");
  }
  std::optional<std::uint64_t> seedValue() const {
    if (seed.empty()) return std::nullopt;
    return limits::parseUnsigned(seed, std::numeric_limits<std::uint64_t>::max(), "--seed");
  }
  schema::ParameterOverrides overrides() const { return parameters.overrides(); }
};

/// A positive int option's text, e.g. --repetitions.
inline std::optional<int> positiveInt(const std::string& text, const std::string& what) {
  if (text.empty()) return std::nullopt;
  return static_cast<int>(limits::parseInteger(text, 1, std::numeric_limits<int>::max(), what));
}

}  // namespace nspg::cli
