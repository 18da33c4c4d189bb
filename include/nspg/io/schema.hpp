#pragma once
/// \file io/schema.hpp
/// Each record of nspg's files described once: its keys, their types, the rule each value is
/// checked by (core/input_limits.hpp), its default (the record's own) and its documentation.
/// That one description is read by the YAML readers, the result's JSON writer and reader, the
/// overrides of the command line and of Python (ParameterOverrides), Python's properties, and
/// `nspg schema`, which docs/*.schema.json are generated from. A new parameter is one field
/// here (src/io/schema.cpp), in the spirit of OMPL's ParamSet.

#include <Eigen/Core>
#include <climits>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "nspg/collision/clearance.hpp"
#include "nspg/generator/generator.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/planning/planner_spec.hpp"
#include "nspg/stance/contact.hpp"

namespace nspg::schema {

/// A field's value: bool, integer, unsigned integer (seeds), number, text (also a choice),
/// or a list of numbers (a vector, a quaternion [x, y, z, w]).
using Value = std::variant<bool, long long, std::uint64_t, double, std::string, Eigen::VectorXd>;

enum class Type { Boolean, Integer, Unsigned, Number, Vector, Quaternion, String, Choice };

/// The rule of core/input_limits.hpp a number (or each number of a vector) is checked by.
enum class Rule {
  Finite,
  Positive,           ///< > 0
  NonNegative,        ///< ≥ 0
  Length,             ///< m, within ±1e4
  PositiveLength,     ///< m, in (0, 1e4]
  NonNegativeLength,  ///< m, in [0, 1e4]
  Friction,           ///< μ in (0, 10]
  Timeout,            ///< s, ≥ 0 (0: none)
  IterationBudget,    ///< ≥ −1 (−1: none)
  Percent,            ///< in [0, 100]
  Fraction,           ///< in [0, 1]
  Duration,           ///< s, in [0, 1e7] (0: none)
};

/// One key of a record, as every format and binding sees it.
struct FieldInfo {
  std::string key;
  Type type = Type::Number;
  std::string doc;
  Rule rule = Rule::Finite;                    ///< numbers and vectors
  long long min = LLONG_MIN, max = LLONG_MAX;  ///< integers
  std::uint64_t max_unsigned = UINT64_MAX;     ///< unsigned integers
  int size = -1;                               ///< vectors: their length (-1: any)
  std::vector<std::string> choices;            ///< choices: the spellings
  bool required = false;                       ///< in an input file
  bool nullable = false;                       ///< a number that may be null: +∞ ("unbounded")
  bool min_length = false;                     ///< a string that may not be empty
  /// Written in every result.json so far: false for a key added later, which a result
  /// without it reads as the record's default.
  bool in_old_results = true;
  /// Written into result.json only when true (a flag most records leave false).
  bool written_when_true_only = false;
  /// On the command line and in Python's keywords (Overrides).
  bool overridable = true;
  /// The override's name (a CLI option `--NAME`, a Python keyword), when not the key.
  std::string option;
  /// result.json: the object of the record the key sits in (`timing`), when not the record.
  std::string group;
  /// Computed from the record's other fields: written, checked when read, never set.
  bool derived = false;
};

/// A record's fields with their accessors.
template <class Record>
struct Field : FieldInfo {
  std::function<Value(const Record&)> get;
  std::function<void(Record&, const Value&)> set;  ///< a checked value; throws nspg::Error
  ///< (a derived field: does nothing)
};

template <class Record>
struct RecordSchema {
  std::string name;  ///< as `nspg schema NAME` and docs/*.schema.json's $defs call it
  std::string doc;
  std::string noun;  ///< what an override of it is called in messages ("parameter")
  std::vector<Field<Record>> fields;

  /// The field of `key`, or null.
  const Field<Record>* find(const std::string& key) const {
    for (const auto& f : fields)
      if (f.key == key) return &f;
    return nullptr;
  }
  /// The overridable field whose override is called `name`, or null.
  const Field<Record>* findOverride(const std::string& name) const {
    for (const auto& f : fields)
      if (f.overridable && (f.option.empty() ? f.key : f.option) == name) return &f;
    return nullptr;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const auto& f : fields) out.push_back(f.key);
    return out;
  }
};

/// NSPGParameters: a problem's and a scenario's `parameters`, result.json's `parameters`.
const RecordSchema<NSPGParameters>& parameters();
/// One contact of a stance (problem, scenario, result.json).
const RecordSchema<Contact>& contact();
/// result.json's records: the paper's statistics (`stats`, `planner.calls`), a posture's
/// clearance, one plan's record (`planner.runs[i]`).
const RecordSchema<SequenceStats>& stats();
const RecordSchema<Clearance>& clearance();
const RecordSchema<PlannerRun>& plannerRun();
/// One state of a plan's tree (`planner.runs[i].tree`).
const RecordSchema<PlanTreeState>& planTreeState();
/// One generator call of result.json's `postures` (`stance`, `stability_stance`, `wrenches`,
/// `clearance` and `collisions` are written by hand: result_writer.cpp) and one transition of
/// `transitions.segments` (`waypoints` by hand).
const RecordSchema<PostureRecord>& posture();
const RecordSchema<TransitionRecord>& transition();
/// A scenario's `planner:` section, its keys of one value each (`contacts`, `reach`,
/// `supports`, `bounds` and `heading` are read by hand: planner_reader.cpp).
const RecordSchema<PlannerSpec>& planner();

/// The name a field is overridden by: its `option`, else its key.
inline const std::string& overrideName(const FieldInfo& f) {
  return f.option.empty() ? f.key : f.option;
}

/// `value` as `field` holds it (an integer taken for a number, a list for a vector), checked by
/// the field's rule; throws nspg::Error "WHERE: ..." otherwise.
Value checked(const FieldInfo& field, const Value& value, const std::string& where);
/// `x` checked by `rule` (core/input_limits.hpp); throws nspg::Error "WHERE: ...".
double checkRule(Rule rule, double x, const std::string& where);
/// A value's text (a command-line option) as `field` holds it: numbers in decimal or
/// scientific notation, true/false, a vector's numbers separated by commas or spaces.
Value parse(const FieldInfo& field, const std::string& text, const std::string& where);
/// The value as text (a default in a help line).
std::string toText(const Value& value);
/// "number", "integer", "true or false", "paper | directed", ... for messages and help.
std::string describe(const FieldInfo& field);

/// A record's JSON Schema (draft 2020-12) as text: docs/*.schema.json's $defs are these.
std::string jsonSchema(const std::string& record);
/// The records `nspg schema` knows.
std::vector<std::string> records();

/// The one way a run, a plan, a generate call or a pipeline overrides what its file gives a
/// record (the NSPG parameters, the planner): each value checked by its field's rule when it is
/// set (the error names `where`, or "parameter 'KEY'"), applied in the order set. Keys are the
/// overrides' names (overrideName: `planner` for the planner's `name`).
template <class Record>
class Overrides {
 public:
  void set(const std::string& name, const Value& value, const std::string& where = "");
  /// `text` parsed as the field's type (a command-line option's value).
  void setText(const std::string& name, const std::string& text, const std::string& where = "");
  /// The value overriding `name`, or null.
  const Value* find(const std::string& name) const;
  bool empty() const { return values_.empty(); }
  const std::vector<std::pair<std::string, Value>>& values() const { return values_; }
  void apply(Record& r) const;

 private:
  std::vector<std::pair<std::string, Value>> values_;
};

using ParameterOverrides = Overrides<NSPGParameters>;
using PlannerOverrides = Overrides<PlannerSpec>;

extern template class Overrides<NSPGParameters>;
extern template class Overrides<PlannerSpec>;

}  // namespace nspg::schema
