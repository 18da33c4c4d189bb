// `nspg view RESULT.json [--out DIR] [--serve] [--port P]`: writes the browser viewer of a
// result (docs/viewer.md) next to it, or into DIR, and prints its URL; with --serve, serves
// that folder on 127.0.0.1 until Ctrl-C.

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "nspg/core/error.hpp"
#include "nspg/io/atomic_file.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/viewer/static_server.hpp"
#include "nspg/viewer/viewer_page.hpp"

namespace fs = std::filesystem;

namespace nspg::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void onStopSignal(int) { g_stop = true; }

struct ViewOptions {
  std::string result, out;
  bool serve = false;
  int port = 8000;
};

int view(const ViewOptions& o) {
  const RunResult result = readResultFile(o.result);
  const Robot robot(robotSource(result.robot));
  const Environment env = loadEnvironment(result.obstacles, o.result);
  const fs::path dir = o.out.empty() ? fs::absolute(o.result).parent_path() : fs::path(o.out);
  checkWritableFolder(dir.string());
  const viewer::ViewerFiles files = viewer::writeViewer(result, robot, env, dir);
  for (const auto& m : files.missing_meshes)
    std::cerr << "nspg: warning: mesh not found: " << m << "\n";
  for (const auto& w : files.warnings) std::cerr << "nspg: warning: " << w << "\n";
  std::cout << "viewer " << viewer::fileUrl(files.index) << " (" << files.bytes / 1024 << " KiB)\n";
  if (!o.serve) return 0;
  std::signal(SIGINT, onStopSignal);
  std::signal(SIGTERM, onStopSignal);
  viewer::serveDirectory(dir.string(), o.port, g_stop, [](int port) {
    std::cout << "serving http://127.0.0.1:" << port << "/ (Ctrl-C stops)" << std::endl;
  });
  std::cout << "stopped\n";
  return 0;
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("view", "Write (and optionally serve) the browser viewer of a result");
  auto o = std::make_shared<ViewOptions>();
  cmd->add_option("result", o->result, "result.json of `nspg run`")->required();
  cmd->add_option("--out", o->out, "folder of index.html (default: the result's folder)");
  cmd->add_flag("--serve", o->serve, "serve the folder on 127.0.0.1 until Ctrl-C");
  cmd->add_option("--port", o->port, "port for --serve (0: any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->callback([o]() { view(*o); });
}

}  // namespace nspg::cli
