#pragma once
// Private to io/: reads a JSON value, naming the key at fault ("FILE: key 'postures[3].q': ...").

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "io/result_json.hpp"
#include "nspg/core/error.hpp"

namespace nspg::io {

using result_json::Json;

class JsonReader {
 public:
  explicit JsonReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": key '" + key + "': " + what);
  }

  const Json& at(const Json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
    const auto it = j.find(key);
    if (it == j.end()) fail(join(path, key), "missing");
    return *it;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  std::string str(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_string()) fail(join(path, key), "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_boolean()) fail(join(path, key), "expected true or false");
    return v.get<bool>();
  }
  /// A finite number; null reads as `null_value` when it is given (±∞, "not solved").
  double num(const Json& v, const std::string& key,
             double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    if (v.is_null() && !std::isnan(null_value)) return null_value;
    if (!v.is_number()) fail(key, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "not a finite number");
    return x;
  }
  double num(const Json& j, const std::string& key, const std::string& path,
             double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    return num(at(j, key, path), join(path, key), null_value);
  }
  template <class Int>
  Int integer(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    const std::string k = join(path, key);
    if (!v.is_number_integer()) fail(k, "expected an integer");
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(std::numeric_limits<Int>::max())) fail(k, "out of range");
      return static_cast<Int>(u);
    }
    const auto s = v.get<std::int64_t>();
    if (s < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
        (s > 0 && static_cast<std::uint64_t>(s) >
                      static_cast<std::uint64_t>(std::numeric_limits<Int>::max())))
      fail(k, "out of range");
    return static_cast<Int>(s);
  }
  /// An array of finite numbers (`size` of them when it is >= 0), `key` naming it.
  Eigen::VectorXd numbers(const Json& v, const std::string& key, long size = -1,
                          double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    if (!v.is_array()) fail(key, "expected an array of numbers");
    if (size >= 0 && static_cast<long>(v.size()) != size)
      fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i)
      out[static_cast<Eigen::Index>(i)] = num(v[i], index(key, i), null_value);
    return out;
  }
  Eigen::VectorXd vec(const Json& j, const std::string& key, const std::string& path,
                      long size = -1,
                      double null_value = std::numeric_limits<double>::quiet_NaN()) const {
    return numbers(at(j, key, path), join(path, key), size, null_value);
  }
  const Json& array(const Json& j, const std::string& key, const std::string& path) const {
    const Json& v = at(j, key, path);
    if (!v.is_array()) fail(join(path, key), "expected an array");
    return v;
  }

  Eigen::Isometry3d pose(const Json& j, const std::string& key, const std::string& path) const {
    const Json& p = at(j, key, path);
    const std::string k = join(path, key);
    const Eigen::VectorXd x = vec(p, "position", k, 3), q = vec(p, "quaternion", k, 4);
    if (std::abs(q.norm() - 1) > 1e-6) fail(join(k, "quaternion"), "not of unit norm");
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
    T.translation() = x;
    return T;
  }

 private:
  std::string source_;
};

}  // namespace nspg::io
