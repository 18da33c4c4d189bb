#pragma once
// The viewer page beside a result.json (`nspg run`, `nspg plan`): a failure to write it is a
// warning, the result staying the output.

#include <filesystem>
#include <iostream>

#include "nspg/run/run_scenario.hpp"
#include "nspg/viewer/viewer_page.hpp"

namespace nspg::cli {

inline void writeViewerBeside(const RunResult& result, const LoadedScenario& sc,
                              const std::filesystem::path& out_dir) {
  try {
    const viewer::ViewerFiles files =
        viewer::writeViewer(result, sc.robot, sc.environment, out_dir);
    for (const auto& m : files.missing_meshes)
      std::cerr << "nspg: warning: viewer: mesh not found: " << m << "\n";
    for (const auto& w : files.warnings) std::cerr << "nspg: warning: viewer: " << w << "\n";
    std::cout << "wrote " << files.index.string() << " (viewer, " << files.bytes / 1024
              << " KiB)\n";
  } catch (const std::exception& e) {
    std::cerr << "nspg: warning: the viewer was not written: " << e.what() << "\n";
  }
}

}  // namespace nspg::cli
