#include "nspg/stance_patterns.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "nspg/error.hpp"

namespace nspg {

Path::Path(std::vector<Eigen::Vector3d> waypoints) : points_(std::move(waypoints)) {
  if (points_.size() < 2) throw Error("a path needs at least two waypoints");
  cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const Eigen::Vector3d d = points_[i] - points_[i - 1];
    if (d.norm() < 1e-3)
      throw Error("path waypoints " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " are less than 1 mm apart");
    if (d.head<2>().norm() < 1e-3)
      throw Error("path segment " + std::to_string(i - 1) + " is vertical (no heading)");
    cumulative_.push_back(cumulative_.back() + d.norm());
  }
}

Eigen::Isometry3d Path::frame(double s) const {
  s = std::clamp(s, 0.0, length());
  std::size_t i = 1;
  while (i + 1 < points_.size() && cumulative_[i] <= s) ++i;
  const Eigen::Vector3d d = points_[i] - points_[i - 1];
  const double t = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = points_[i - 1] + t * d;
  T.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).matrix();
  return T;
}

namespace {

void checkStep(double step_length) {
  if (!(step_length > 0) || !std::isfinite(step_length))
    throw Error("step_length must be > 0, got " + std::to_string(step_length));
}

/// The template contact placed in the path frame at s, shifted by `offset` (path frame).
Contact placed(const Contact& c, const Path& path, double s, const Eigen::Vector3d& offset) {
  const Eigen::Isometry3d T = path.frame(s);
  Contact out = c;
  out.position = T * offset;
  out.orientation = Eigen::Quaterniond(T.linear()) * c.orientation;
  out.orientation.normalize();
  return out;
}

}  // namespace

std::vector<Stance> walkStances(const WalkPattern& w) {
  checkStep(w.step_length);
  if (!(w.step_width >= 0)) throw Error("step_width must be >= 0");
  const Path path(w.path);
  const double L = path.length();
  const Eigen::Vector3d left_offset(0, w.step_width / 2, 0), right_offset(0, -w.step_width / 2, 0);
  double s_left = 0, s_right = 0;
  auto foot = [&](bool left) {
    return left ? placed(w.left, path, s_left, left_offset)
                : placed(w.right, path, s_right, right_offset);
  };
  std::vector<Stance> out;
  if (w.include_start) out.push_back(Stance{{foot(true), foot(false)}});
  bool swing_left = w.left_first;
  const double eps = 1e-9;
  while (s_left < L - eps || s_right < L - eps) {
    const double s_support = swing_left ? s_right : s_left;
    out.push_back(Stance{{foot(!swing_left)}});
    (swing_left ? s_left : s_right) = std::min(s_support + w.step_length, L);
    out.push_back(Stance{{foot(true), foot(false)}});
    swing_left = !swing_left;
  }
  return out;
}

std::vector<Stance> rollStances(const RollPattern& r) {
  checkStep(r.step_length);
  const Path path(r.path);
  const double L = path.length();
  std::vector<double> s;
  if (r.include_start) s.push_back(0.0);
  for (int k = 1; k * r.step_length < L - 1e-9; ++k) s.push_back(k * r.step_length);
  s.push_back(L);
  std::vector<Stance> out;
  for (const double sk : s) {
    Stance st;
    for (const auto& c : r.contacts) st.contacts.push_back(placed(c, path, sk, c.position));
    out.push_back(st);
  }
  return out;
}

}  // namespace nspg
