#pragma once
// The library's JSON values (nlohmann, insertion-ordered), for the file formats of io/ and the
// viewer's scene: JSON has no ±∞ or NaN, written as null.

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

namespace nspg::json {

using Json = nlohmann::ordered_json;

/// ±∞ and NaN as null.
inline Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

inline Json vector(const Eigen::VectorXd& v) {
  auto a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

}  // namespace nspg::json
