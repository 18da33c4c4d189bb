#pragma once
// Private to io/: a record (nspg/io/schema.hpp) read from YAML and from JSON, and written to
// JSON, field by field as its schema describes it.

#include <algorithm>
#include <climits>
#include <initializer_list>
#include <limits>
#include <string>
#include <vector>

#include "io/json_reader.hpp"
#include "io/result_json.hpp"
#include "io/yaml_reader.hpp"
#include "nspg/io/schema.hpp"

namespace nspg::schema {

/// The keys of `s` but `skip`, then `extra`: what a mapping of the record may hold.
template <class Record>
std::vector<const char*> allowedKeys(const RecordSchema<Record>& s,
                                     const std::vector<std::string>& skip = {},
                                     std::initializer_list<const char*> extra = {}) {
  std::vector<const char*> keys;
  for (const auto& f : s.fields)
    if (std::find(skip.begin(), skip.end(), f.key) == skip.end()) keys.push_back(f.key.c_str());
  keys.insert(keys.end(), extra.begin(), extra.end());
  return keys;
}

/// The value of a YAML node as `field` takes it, checked; errors "FILE:LINE: key 'K': ...".
inline Value yamlValue(const FieldInfo& field, const yaml::Field& f) {
  Value v;
  switch (field.type) {
    case Type::Boolean:
      v = f.boolean();
      break;
    case Type::Integer:
      // a budget's own message for -5 (checked() below), not the range's
      v = field.rule == Rule::IterationBudget ? f.integer(LLONG_MIN, LLONG_MAX)
                                              : f.integer(field.min, field.max);
      break;
    case Type::Unsigned:
      v = f.unsignedInteger(field.max_unsigned);
      break;
    case Type::Number:
      v = field.nullable && f.node.IsDefined() && f.node.IsNull()
              ? std::numeric_limits<double>::infinity()
              : f.number();
      break;
    case Type::Vector: {
      const Eigen::VectorXd x = f.vector(field.size);
      for (std::size_t i = 0; i < f.size(); ++i)
        f.at(i).checked([&](const std::string& w) {
          return checkRule(field.rule, x[static_cast<Eigen::Index>(i)], w);
        });
      return x;
    }
    case Type::Quaternion:
      v = Eigen::VectorXd(f.quaternion().coeffs());
      break;
    case Type::String:
    case Type::Choice:
      v = f.string();
      break;
  }
  return f.checked([&](const std::string& w) { return checked(field, v, w); });
}

/// The record's keys in a mapping onto `r` (absent keys keep their values; a required key,
/// absent, is an error); `skip`: keys this mapping may not hold. The caller checks the keys.
template <class Record>
void readYaml(const yaml::Field& f, const RecordSchema<Record>& s, Record& r,
              const std::vector<std::string>& skip = {}) {
  for (const auto& field : s.fields) {
    if (std::find(skip.begin(), skip.end(), field.key) != skip.end()) continue;
    if (!field.required && !f.has(field.key)) continue;
    const yaml::Field c = f.child(field.key);
    Value v = yamlValue(field, c);
    try {
      field.set(r, v);
    } catch (const Error& e) {
      c.fail(e.what());
    }
  }
}

inline json::Json jsonOf(const Value& value) {
  return std::visit(
      [](const auto& v) -> json::Json {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>)
          return json::number(v);
        else if constexpr (std::is_same_v<T, Eigen::VectorXd>)
          return json::vector(v);
        else
          return v;
      },
      value);
}

/// The record as a JSON object, in its fields' order.
template <class Record>
json::Json writeJson(const RecordSchema<Record>& s, const Record& r) {
  json::Json j = json::Json::object();
  for (const auto& field : s.fields) {
    const Value v = field.get(r);
    if (field.written_when_true_only && !std::get<bool>(v)) continue;
    (field.group.empty() ? j : j[field.group])[field.key] = jsonOf(v);
  }
  return j;
}

/// The record's keys of a JSON object onto `r` (result_writer.cpp's output); a key written
/// since the format began is required, a later one read when present.
template <class Record>
void readJson(const io::JsonReader& in, const json::Json& j, const std::string& path,
              const RecordSchema<Record>& s, Record& r) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (const auto& field : s.fields) {
    // A key of a group reads from the group's object.
    const std::string group_path =
        field.group.empty() ? path : io::JsonReader::join(path, field.group);
    const json::Json& o = field.group.empty() ? j : in.at(j, field.group, path);
    const bool optional = !field.in_old_results || field.written_when_true_only;
    if (optional && (!o.is_object() || !o.contains(field.key))) continue;
    const std::string k = io::JsonReader::join(group_path, field.key);
    Value v;
    switch (field.type) {
      case Type::Boolean:
        v = in.boolean(o, field.key, group_path);
        break;
      case Type::Integer:
        v = in.integer<long long>(o, field.key, group_path);
        break;
      case Type::Unsigned:
        v = in.integer<std::uint64_t>(o, field.key, group_path);
        break;
      case Type::Number:
        v = in.num(o, field.key, group_path,
                   field.nullable ? inf : std::numeric_limits<double>::quiet_NaN());
        break;
      case Type::Vector:
      case Type::Quaternion:
        v = in.vec(o, field.key, group_path, field.type == Type::Quaternion ? 4 : field.size);
        break;
      case Type::String:
      case Type::Choice:
        v = in.str(o, field.key, group_path);
        break;
    }
    try {
      field.set(r, checked(field, v, ""));
    } catch (const Error& e) {
      in.fail(k, e.what());
    }
  }
}

}  // namespace nspg::schema
