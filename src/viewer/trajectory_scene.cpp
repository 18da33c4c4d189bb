#include "nspg/viewer/trajectory_scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "nspg/core/error.hpp"

namespace nspg::viewer {
namespace {

/// The index of the sample of `times` nearest to time t, within 1e-9 s (a segment that barely
/// moves has its samples closer than that).
std::size_t sampleAt(const std::vector<double>& times, double t, int piece) {
  auto it = std::lower_bound(times.begin(), times.end(), t - 1e-9);
  if (it == times.end() || *it > t + 1e-9)
    throw Error("viewer: the keyframe at t = " + std::to_string(t) + " s of piece " +
                std::to_string(piece) + " is not one of its samples");
  for (auto next = it + 1; next != times.end() && std::abs(*next - t) < std::abs(*it - t); ++next)
    it = next;
  return static_cast<std::size_t>(it - times.begin());
}

/// Per piece, the samples always kept (its ends and keyframes), increasing.
std::vector<std::vector<std::size_t>> anchors(const RunTrajectory& trajectory) {
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t p = 0; p < trajectory.pieces.size(); ++p) {
    const TrajectoryPiece& piece = trajectory.pieces[p];
    const std::vector<double>& times = piece.trajectory.times;
    std::vector<std::size_t> a;
    if (!times.empty()) a = {0, times.size() - 1};
    for (const auto& k : piece.keyframes) a.push_back(sampleAt(times, k.time, static_cast<int>(p)));
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace

std::vector<TrajectoryStep> decimateTrajectory(const RunTrajectory& trajectory, double max_rate,
                                               std::size_t max_steps) {
  if (!(max_rate > 0) || !std::isfinite(max_rate))
    throw Error("viewer: the trajectory's rate must be > 0 Hz (got " + std::to_string(max_rate) +
                ")");
  const auto kept = anchors(trajectory);
  std::size_t fixed = 0;
  double duration = 0;
  for (std::size_t p = 0; p < kept.size(); ++p) {
    fixed += kept[p].size();
    const auto& times = trajectory.pieces[p].trajectory.times;
    if (!times.empty()) duration += times.back() - times.front();
  }
  double rate = max_rate;
  if (duration > 0)
    rate =
        std::min(rate, max_steps > fixed ? static_cast<double>(max_steps - fixed) / duration : 0.0);

  std::vector<TrajectoryStep> out;
  for (std::size_t p = 0; p < kept.size(); ++p) {
    const auto& times = trajectory.pieces[p].trajectory.times;
    const auto& a = kept[p];
    auto keep = [&](std::size_t s) { out.push_back({static_cast<int>(p), s, times[s]}); };
    for (std::size_t k = 0; k < a.size(); ++k) {
      keep(a[k]);
      if (k + 1 == a.size()) break;
      // n − 1 samples between a[k] and a[k + 1], n intervals of at least 1 / rate: fewer than
      // span · rate, so that the total stays within the budget.
      const double t0 = times[a[k]], span = times[a[k + 1]] - t0;
      const long n = static_cast<long>(std::ceil(span * rate - 1e-9));
      std::size_t last = a[k];
      for (long j = 1; j < n; ++j) {
        const double target = t0 + span * static_cast<double>(j) / static_cast<double>(n);
        auto s = static_cast<std::size_t>(
            std::lower_bound(times.begin() + static_cast<long>(last),
                             times.begin() + static_cast<long>(a[k + 1]), target) -
            times.begin());
        if (s > last + 1 && target - times[s - 1] < times[s] - target) --s;
        if (s <= last || s >= a[k + 1]) continue;
        keep(s);
        last = s;
      }
    }
  }
  return out;
}

TrajectoryScene exportTrajectoryScene(const Robot& robot, const RunTrajectory& trajectory,
                                      const TrajectorySceneOptions& options) {
  TrajectoryScene out;
  out.steps = decimateTrajectory(trajectory, options.max_rate, options.max_steps);
  std::vector<SceneKeyframe> qs;
  qs.reserve(out.steps.size());
  for (const auto& s : out.steps)
    qs.push_back(
        {trajectory.pieces[static_cast<std::size_t>(s.piece)].trajectory.q[s.sample], false});
  out.robot = exportRobotScene(robot, qs, options.scene);
  for (std::size_t p = 0; p < trajectory.pieces.size(); ++p) {
    const TrajectoryPiece& piece = trajectory.pieces[p];
    std::vector<int> steps;
    for (const auto& k : piece.keyframes) {
      const std::size_t sample = sampleAt(piece.trajectory.times, k.time, static_cast<int>(p));
      const auto it = std::find_if(out.steps.begin(), out.steps.end(), [&](const auto& s) {
        return s.piece == static_cast<int>(p) && s.sample == sample;
      });
      steps.push_back(static_cast<int>(it - out.steps.begin()));
    }
    out.keyframe_steps.push_back(std::move(steps));
  }
  return out;
}

}  // namespace nspg::viewer
