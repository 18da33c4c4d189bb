#include "nspg/stance/stance_patterns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "nspg/core/error.hpp"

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
  // the segment [i - 1, i] holding s: the first i ≥ 1 with cumulative_[i] > s (the last
  // segment past the end); a binary search, for a path of many waypoints
  const std::size_t i = static_cast<std::size_t>(
      std::upper_bound(cumulative_.begin() + 1, cumulative_.end() - 1, s) - cumulative_.begin());
  const Eigen::Vector3d d = points_[i] - points_[i - 1];
  const double t = (s - cumulative_[i - 1]) / (cumulative_[i] - cumulative_[i - 1]);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = points_[i - 1] + t * d;
  T.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).matrix();
  return T;
}

namespace {

constexpr double kEps = 1e-9;  // m: a foothold this close to the path's end is at the end
constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();

void checkStep(double step_length) {
  if (!(step_length > 0) || !std::isfinite(step_length))
    throw Error("step_length must be > 0, got " + std::to_string(step_length));
}

/// a + b, saturated at SIZE_MAX.
std::size_t add(std::size_t a, std::size_t b) { return a > kMax - b ? kMax : a + b; }

/// A count held in a double, saturated at SIZE_MAX.
std::size_t saturated(double n) { return n >= 1.8e19 ? kMax : static_cast<std::size_t>(n); }

/// The number of steps of a walk of length L: the generator's loop below, without stances.
/// Foothold k lands at p_k = min(p_{k-1} + step, L), p_0 = 0; after step k the feet stand on
/// p_k and p_{k-1}, so the walk ends after step m + 1, m the first with p_m ≥ L − ε.
std::size_t walkSteps(double L, double step) {
  const double estimate = std::ceil((L - kEps) / step);
  if (!(estimate <= 1e7)) return add(saturated(estimate), 1);  // beyond any sane maximum
  double p = 0;
  std::size_t m = 0;
  do {
    p = std::min(p + step, L);
    ++m;
  } while (p < L - kEps);
  return m + 1;
}

/// The number of k ≥ 1 with k · step < L − ε (rounding is monotonic in k).
std::size_t rollSteps(double L, double step) {
  const double estimate = std::ceil((L - kEps) / step) - 1;
  if (!(estimate <= 1e15)) return saturated(estimate);
  double k = std::max(estimate, 0.0);
  while (k >= 1 && k * step >= L - kEps) k -= 1;
  while ((k + 1) * step < L - kEps) k += 1;
  return static_cast<std::size_t>(k);
}

std::string describe(const char* what, double step, double L) {
  std::ostringstream s;
  s << what << " (step_length " << step << " m along a path of " << L << " m)";
  return s.str();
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

std::size_t walkStanceCount(const WalkPattern& w) {
  checkStep(w.step_length);
  const Path path(w.path);
  const std::size_t steps = walkSteps(path.length(), w.step_length);
  return add(steps > kMax / 2 ? kMax : 2 * steps, w.include_start ? 1 : 0);
}

std::vector<Stance> walkStances(const WalkPattern& w, std::size_t max_stances,
                                std::size_t keep_first) {
  checkStep(w.step_length);
  if (!(w.step_width >= 0)) throw Error("step_width must be >= 0");
  const Path path(w.path);
  const double L = path.length();
  const std::size_t count = walkStanceCount(w);
  limits::checkStanceCount(count, max_stances, describe("the walk", w.step_length, L));
  const std::size_t n = std::min(count, keep_first);
  const Eigen::Vector3d left_offset(0, w.step_width / 2, 0), right_offset(0, -w.step_width / 2, 0);
  double s_left = 0, s_right = 0;
  auto foot = [&](bool left) {
    return left ? placed(w.left, path, s_left, left_offset)
                : placed(w.right, path, s_right, right_offset);
  };
  std::vector<Stance> out;
  out.reserve(n);
  if (w.include_start && out.size() < n) out.push_back(Stance{{foot(true), foot(false)}});
  bool swing_left = w.left_first;
  while ((s_left < L - kEps || s_right < L - kEps) && out.size() < n) {
    const double s_support = swing_left ? s_right : s_left;
    out.push_back(Stance{{foot(!swing_left)}});
    (swing_left ? s_left : s_right) = std::min(s_support + w.step_length, L);
    if (out.size() < n) out.push_back(Stance{{foot(true), foot(false)}});
    swing_left = !swing_left;
    // the count is exact to a step for the longest walks: never more than the maximum
    limits::checkStanceCount(out.size(), max_stances, describe("the walk", w.step_length, L));
  }
  return out;
}

std::size_t rollStanceCount(const RollPattern& r) {
  checkStep(r.step_length);
  const Path path(r.path);
  return add(add(rollSteps(path.length(), r.step_length), 1), r.include_start ? 1 : 0);
}

std::vector<Stance> rollStances(const RollPattern& r, std::size_t max_stances,
                                std::size_t keep_first) {
  checkStep(r.step_length);
  const Path path(r.path);
  const double L = path.length();
  const std::size_t count = rollStanceCount(r);
  limits::checkStanceCount(count, max_stances, describe("the roll", r.step_length, L));
  const std::size_t n = std::min(count, keep_first);
  std::vector<double> s;
  s.reserve(n);
  if (r.include_start) s.push_back(0.0);
  for (std::size_t k = 1; s.size() < n && static_cast<double>(k) * r.step_length < L - kEps; ++k)
    s.push_back(static_cast<double>(k) * r.step_length);
  if (s.size() < n) s.push_back(L);
  std::vector<Stance> out;
  out.reserve(n);
  for (const double sk : s) {
    Stance st;
    for (const auto& c : r.contacts) st.contacts.push_back(placed(c, path, sk, c.position));
    out.push_back(st);
  }
  return out;
}

std::size_t crawlStanceCount(const CrawlPattern& c) {
  checkStep(c.step_length);
  const Path path(c.path);
  const std::size_t strides = add(rollSteps(path.length(), c.step_length), 1);
  const std::size_t per = 2 * c.contacts.size();
  const std::size_t moves = per != 0 && strides > std::numeric_limits<std::size_t>::max() / per
                                ? std::numeric_limits<std::size_t>::max()
                                : strides * per;
  return add(moves, c.include_start ? 1 : 0);
}

std::vector<Stance> crawlStances(const CrawlPattern& c, std::size_t max_stances,
                                 std::size_t keep_first) {
  checkStep(c.step_length);
  const Path path(c.path);
  const double L = path.length();
  const std::size_t count = crawlStanceCount(c);
  limits::checkStanceCount(count, max_stances, describe("the crawl", c.step_length, L));
  const std::size_t n = std::min(count, keep_first);
  std::vector<Contact> feet;  // where each foot stands now
  for (const auto& f : c.contacts) feet.push_back(placed(f, path, 0.0, f.position));
  std::vector<Stance> out;
  out.reserve(n);
  auto stance = [&](std::size_t without) {
    Stance st;
    for (std::size_t i = 0; i < feet.size(); ++i)
      if (i != without) st.contacts.push_back(feet[i]);
    out.push_back(std::move(st));
  };
  if (c.include_start && out.size() < n) stance(feet.size());
  for (std::size_t k = 1; out.size() < n; ++k) {
    const double sk = std::min(static_cast<double>(k) * c.step_length, L);
    for (std::size_t i = 0; i < feet.size() && out.size() < n; ++i) {
      stance(i);  // foot i lifted
      feet[i] = placed(c.contacts[i], path, sk, c.contacts[i].position);
      if (out.size() < n) stance(feet.size());  // and placed at s_k
    }
    if (sk >= L - kEps) break;
  }
  return out;
}

}  // namespace nspg
