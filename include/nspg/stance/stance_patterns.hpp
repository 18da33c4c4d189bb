#pragma once
/// \file stance_patterns.hpp
/// Stance sequences for the common patterns of a contact planner's output: a biped walking
/// with single and double stances along a path, and a wheeled robot rolling its wheels along
/// a path with the same contact set (paper §6.2), and a legged robot crawling one foot at a
/// time. docs/scenarios.md gives the rules.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <limits>
#include <vector>

#include "nspg/core/input_limits.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// A polyline with its path frame at arc length s: origin on the polyline, x along the
/// segment's direction projected on the horizontal plane, z up.
class Path {
 public:
  /// Throws nspg::Error with fewer than two waypoints, waypoints closer than 1 mm, or a
  /// vertical segment.
  explicit Path(std::vector<Eigen::Vector3d> waypoints);

  double length() const { return cumulative_.back(); }
  Eigen::Isometry3d frame(double s) const;

 private:
  std::vector<Eigen::Vector3d> points_;
  std::vector<double> cumulative_;
};

struct WalkPattern {
  /// Foot contact templates: `position` is ignored, `orientation` is relative to the path frame.
  Contact left, right;
  std::vector<Eigen::Vector3d> path;  ///< waypoints of the point between the feet
  double step_length = 0.2;           ///< m between successive footholds along the path
  double step_width = 0.2;            ///< m between the feet's centres, across the path
  bool left_first = true;
  bool include_start = true;  ///< begin with the double stance at s = 0
};

/// D₀, S, D, S, D, …: footholds at s_k = min(k · step_length, L), ±step_width/2 across the
/// path; each step is the single stance on the support foot, then the double stance with the
/// swing foot one step_length ahead of it, until both feet stand at s = L. Double stances
/// list the left foot first. Throws nspg::Error for a bad path or step_length ≤ 0, and,
/// before making any, when the walk makes more than `max_stances` stances. Only the first
/// `keep_first` stances are made (the count above is still that of the whole walk).
std::vector<Stance> walkStances(const WalkPattern& pattern,
                                std::size_t max_stances = limits::kDefaultMaxStances,
                                std::size_t keep_first = std::numeric_limits<std::size_t>::max());

/// The number of stances of walkStances(pattern), computed without making them (in O(1) for
/// a walk beyond 10^7 steps, whose count is then exact to a step); saturates at SIZE_MAX.
/// Throws nspg::Error for a bad path or step_length.
std::size_t walkStanceCount(const WalkPattern& pattern);

struct RollPattern {
  std::vector<Contact> contacts;  ///< poses in the path frame
  std::vector<Eigen::Vector3d> path;
  double step_length = 0.1;
  bool include_start = true;  ///< begin with the stance at s = 0
};

/// One stance per s = k · step_length (k ≥ 1; and s = L), each contact at path(s) ⊕ its
/// template pose. Throws nspg::Error for a bad path or step_length ≤ 0, and, before making
/// any, when there are more than `max_stances`; only the first `keep_first` are made.
std::vector<Stance> rollStances(const RollPattern& pattern,
                                std::size_t max_stances = limits::kDefaultMaxStances,
                                std::size_t keep_first = std::numeric_limits<std::size_t>::max());

/// The number of stances of rollStances(pattern), computed in O(1); saturates at SIZE_MAX.
std::size_t rollStanceCount(const RollPattern& pattern);

struct CrawlPattern {
  std::vector<Contact> contacts;  ///< the feet, poses in the path frame, in the order they step
  std::vector<Eigen::Vector3d> path;
  double step_length = 0.1;   ///< m each foot moves along the path per stride
  bool include_start = true;  ///< begin with every foot at s = 0
};
/// A crawl, one foot at a time: every foot at s = 0, then per stride k (s_k = k · step_length,
/// and s = L), for each foot in the listed order the stance without it, then the stance with it
/// placed at s_k, the others where they stand; 2 × feet stances per stride. Throws as
/// rollStances does.
std::vector<Stance> crawlStances(const CrawlPattern& pattern,
                                 std::size_t max_stances = limits::kDefaultMaxStances,
                                 std::size_t keep_first = std::numeric_limits<std::size_t>::max());
/// The number of stances of crawlStances(pattern), computed in O(1); saturates at SIZE_MAX.
std::size_t crawlStanceCount(const CrawlPattern& pattern);

}  // namespace nspg
