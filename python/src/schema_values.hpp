#pragma once
// A record's fields (nspg/io/schema.hpp) as Python properties, and a call's keywords as the
// parameters it overrides: the same keys, types and rules as the files and the command line.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <deque>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/io/schema.hpp"

namespace nspg::python {

namespace nb = nanobind;

inline nb::object toPython(const schema::Value& value) {
  return std::visit([](const auto& v) { return nb::cast(v); }, value);
}

/// A Python value as a schema value (bool, int, float, str, or a sequence of numbers); the
/// field's rule checks it after.
inline schema::Value fromPython(nb::handle h, const std::string& where) {
  if (nb::isinstance<nb::bool_>(h)) return nb::cast<bool>(h);
  if (nb::isinstance<nb::int_>(h)) {
    long long i = 0;
    if (nb::try_cast<long long>(h, i)) return i;
    std::uint64_t u = 0;
    if (nb::try_cast<std::uint64_t>(h, u)) return u;
    throw Error(where + ": " + nb::cast<std::string>(nb::str(h)) + " is out of range");
  }
  if (nb::isinstance<nb::float_>(h)) return nb::cast<double>(h);
  if (nb::isinstance<nb::str>(h)) return nb::cast<std::string>(h);
  Eigen::VectorXd v;
  if (nb::try_cast<Eigen::VectorXd>(h, v)) return v;  // a numpy array
  if (nb::isinstance<nb::sequence>(h)) {              // a list or tuple of numbers
    const nb::sequence items = nb::borrow<nb::sequence>(h);
    v.resize(static_cast<Eigen::Index>(nb::len(items)));
    for (std::size_t i = 0; i < nb::len(items); ++i) {
      const nb::handle x = items[i];
      if (nb::isinstance<nb::bool_>(x) || !nb::try_cast<double>(x, v[static_cast<Eigen::Index>(i)]))
        throw Error(where + ": item " + std::to_string(i) + " is not a number");
    }
    return v;
  }
  throw Error(where + ": a " +
              nb::cast<std::string>(nb::str(nb::handle(h.type()).attr("__name__"))) +
              " is not a value nspg takes (true/false, a number, a string, a list of numbers)");
}

/// Each field of `s` as a property of `cls` (`writable`: set too, checked by the field's rule).
template <class Record, class... Extra>
void defSchemaProperties(nb::class_<Record, Extra...>& cls, const schema::RecordSchema<Record>& s,
                         const std::string& owner, bool writable = true) {
  static std::deque<std::string> docs;  // the docstrings, as long as the module
  for (const auto& f : s.fields) {
    const schema::Field<Record>* field = &f;  // the schema lives as long as the program
    docs.push_back(f.doc + " (" + schema::describe(f) + ")");
    const auto get = [field](const Record& r) { return toPython(field->get(r)); };
    if (!writable) {
      cls.def_prop_ro(f.key.c_str(), get, docs.back().c_str());
      continue;
    }
    cls.def_prop_rw(
        f.key.c_str(), get,
        [field, owner](Record& r, nb::handle v) {
          const std::string where = owner + "." + field->key;
          field->set(r, schema::checked(*field, fromPython(v, where), where));
        },
        docs.back().c_str());
  }
}

/// A call's keywords as what they override: the planner's (when `planner` is given and the
/// keyword is one of its overrides: `planner`, `time_limit`, `max_calls`, ...), else the NSPG
/// parameters (`fn`: the call, for messages); None overrides nothing.
inline schema::ParameterOverrides overridesFrom(const nb::kwargs& kwargs, const std::string& fn,
                                                schema::PlannerOverrides* planner = nullptr) {
  schema::ParameterOverrides o;
  for (auto [k, v] : kwargs) {
    if (v.is_none()) continue;
    const std::string key = nb::cast<std::string>(k);
    const std::string where = fn + "(" + key + "=...)";
    if (planner && schema::planner().findOverride(key))
      planner->set(key, fromPython(v, where), where);
    else
      o.set(key, fromPython(v, where), where);
  }
  return o;
}

}  // namespace nspg::python
