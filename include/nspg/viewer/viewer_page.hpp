#pragma once
/// \file viewer/viewer_page.hpp
/// The browser viewer of a run (docs/viewer.md): DIR/index.html, DIR/scene.js (the robot's
/// meshes, the environment and every posture, as `window.NSPG_SCENE`) and DIR/nspg-viewer.js
/// (the bundled viewer, compiled into nspg), each written atomically.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/io/run_result.hpp"

namespace nspg::viewer {

/// What writeViewer wrote.
struct ViewerFiles {
  std::filesystem::path index;  ///< DIR/index.html, absolute
  std::size_t bytes = 0;        ///< the three files together
  std::size_t visual_triangles = 0, visual_triangles_loaded = 0;
  std::vector<std::string> missing_meshes;  ///< "URI (tried ...)"
  /// What the page shows otherwise than asked: a trajectory that can't be drawn (the postures
  /// are, instead), and why.
  std::vector<std::string> warnings;
};

/// Writes the viewer of `result` into `dir`. A result with transitions: repetition 0's
/// trajectory (runTrajectory), its samples thinned out (exportTrajectoryScene) for the page to
/// play in real time (when that fails, a warning in ViewerFiles::warnings and on the page, and
/// the postures); otherwise the start posture and each posture, with interpolated steps
/// between consecutive ones. Throws nspg::Error naming the posture and the field when a q
/// can't be drawn (not finite, or beyond ±1e6).
ViewerFiles writeViewer(const RunResult& result, const Robot& robot, const Environment& env,
                        const std::filesystem::path& dir);

/// "file:///abs/path" of a local file, with the characters URLs reserve escaped.
std::string fileUrl(const std::filesystem::path& path);

}  // namespace nspg::viewer
