#pragma once
// The browser viewer of a result (docs/viewer.md): DIR/index.html, DIR/scene.js (the robot's
// meshes, the environment and every posture, as `window.NSPG_SCENE`) and DIR/nspg-viewer.js
// (the bundled viewer, compiled into nspg), each written atomically.

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "json_output.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/robot_model.hpp"

namespace nspg::cli {

/// What writeViewer wrote.
struct ViewerFiles {
  std::filesystem::path index;  ///< DIR/index.html, absolute
  std::size_t bytes = 0;        ///< the three files together
  std::size_t visual_triangles = 0, visual_triangles_loaded = 0;
  std::vector<std::string> missing_meshes;  ///< "URI (tried ...)"
};

/// Writes the viewer of `result` (result.json's content) into `dir`: the robot drawn in the
/// start posture and each posture, with interpolated steps between consecutive ones.
ViewerFiles writeViewer(const Json& result, const RobotModel& robot, const Environment& env,
                        const std::filesystem::path& dir);

/// "file:///abs/path" of a local file, with the characters URLs reserve escaped.
std::string fileUrl(const std::filesystem::path& path);

}  // namespace nspg::cli

namespace nspg::cli {

/// `nspg run`'s viewer: writeViewer into `dir`, one line "wrote …/index.html (viewer, N KiB)"
/// on `log`, a warning per mesh not found on stderr. A failure is reported, not thrown:
/// result.json, written before, stays the run's output.
void writeRunViewer(const Json& result, const RobotModel& robot, const Environment& env,
                    const std::filesystem::path& dir, std::ostream& log);

}  // namespace nspg::cli
