#pragma once
// Private: scene.js's trajectory timeline (docs/viewer.md): the kept samples' times, pieces and
// placements, the keyframes (the start, postures, waypoints), the transitions with their
// times, the infeasible intervals and the splits.

#include "nspg/io/run_result.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/viewer/trajectory_scene.hpp"
#include "util/json.hpp"

namespace nspg::viewer {

struct TrajectorySceneJson {
  json::Json trajectory;  ///< `trajectory`: duration, rates, transitions, intervals, splits
  json::Json keyframes;   ///< `keyframes`: label, time, step, posture, waypoint, kind
  json::Json steps;       ///< `steps`: count, time, piece and the placements
};

TrajectorySceneJson trajectorySceneJson(const RunResult& result, const RunTrajectory& trajectory,
                                        const TrajectoryScene& scene);

/// A posture's name on the page: "posture i" (i from 1, the stance's place in the sequence),
/// with " (repetition r/R)" when the run has several.
std::string postureLabel(const RunResult& result, const PostureRecord& posture);

}  // namespace nspg::viewer
