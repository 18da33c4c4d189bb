#pragma once
// Private: the pieces of scene.js (window.NSPG_SCENE) that both of the viewer's timelines use:
// arrays as base64 and the robot's placements at the steps.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "nspg/viewer/scene_export.hpp"
#include "util/json.hpp"

namespace nspg::viewer {

/// Standard base64 of a byte buffer.
std::string base64(const void* data, std::size_t n);

template <class T>
std::string base64(const std::vector<T>& v) {
  return base64(v.data(), v.size() * sizeof(T));
}

/// The steps' placements and CoM: `visual`, `collision`, `frames` as float32 [x y z qx qy qz qw]
/// per (step, item), `com` as float32 x y z per step, each base64; and `count`.
json::Json placementsJson(const RobotScene& scene);

}  // namespace nspg::viewer
