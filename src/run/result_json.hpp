#pragma once
// Private: result.json's pieces as JSON values (nlohmann), for the result file and for the
// viewer page, which embeds the posture records. One function per object of
// docs/result-format.md.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>

#include "nspg/run/run_result.hpp"

namespace nspg::result_json {

using Json = nlohmann::ordered_json;

/// ±∞ and NaN as null (JSON has no such numbers).
inline Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

inline Json vector(const Eigen::VectorXd& v) {
  auto a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

Json pose(const Eigen::Isometry3d& T);
Json stance(const Stance& s);
Json robot(const RobotDescription& r);
Json environment(const std::vector<Obstacle>& obstacles);
Json parameters(const NSPGParameters& p);
Json clearance(const Clearance& c);
Json posture(const PostureRecord& r);  ///< `clearance` null when the run measured none
Json transition(const TransitionRecord& t);
Json stats(const SequenceStats& s);
Json result(const RunResult& r);

}  // namespace nspg::result_json
