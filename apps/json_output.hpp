#pragma once
// JSON helpers shared by the subcommands: ±∞ as null, Eigen vectors as arrays.

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>

namespace nspg::cli {

using Json = nlohmann::ordered_json;

inline Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

inline Json vectorJson(const Eigen::VectorXd& v) {
  auto a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

}  // namespace nspg::cli
