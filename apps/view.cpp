// `nspg view RESULT.json [--out DIR] [--serve] [--port P]`: writes the browser viewer of a
// result (docs/viewer.md) next to it, or into DIR, and prints its URL; with --serve, serves
// that folder on 127.0.0.1 until Ctrl-C.

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "json_output.hpp"
#include "nspg/error.hpp"
#include "nspg/viewer/static_server.hpp"
#include "viewer_output.hpp"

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

Eigen::Vector3d vec3(const Json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

Eigen::Isometry3d poseOf(const Json& pose) {
  const Json& q = pose.at("quaternion");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(),
                                  q[2].get<double>())
                   .normalized()
                   .toRotationMatrix();
  T.translation() = vec3(pose.at("position"));
  return T;
}

/// The environment result.json describes (docs/result-format.md, `environment`).
Environment environmentOf(const Json& env) {
  Environment out;
  for (const auto& o : env.at("obstacles")) {
    Obstacle ob;
    ob.name = o.at("name").get<std::string>();
    const std::string type = o.at("type").get<std::string>();
    ob.type = type == "box"    ? ObstacleType::Box
              : type == "mesh" ? ObstacleType::Mesh
                               : ObstacleType::HalfSpace;
    ob.pose = poseOf(o.at("pose"));
    if (ob.type == ObstacleType::Box) ob.size = vec3(o.at("size"));
    if (ob.type == ObstacleType::Mesh) {
      ob.file = o.at("file").get<std::string>();
      ob.scale = vec3(o.at("scale"));
    }
    out.add(ob);
  }
  for (const auto& c : env.at("point_clouds")) {
    Obstacle ob;
    ob.name = c.at("name").get<std::string>();
    ob.type = ObstacleType::PointCloud;
    ob.file = c.at("file").get<std::string>();
    ob.resolution = c.at("resolution").get<double>();
    ob.pose = poseOf(c.at("pose"));
    out.add(ob);
  }
  return out;
}

int view(const ViewOptions& o) {
  std::ifstream in(o.result);
  if (!in) throw Error(o.result + ": cannot read the result file");
  Json result;
  try {
    result = Json::parse(in);
  } catch (const std::exception& e) {
    throw Error(o.result + ": not JSON: " + e.what());
  }
  RobotSource source;
  try {
    const Json& r = result.at("robot");
    source.name = r.at("name").get<std::string>();
    source.urdf = r.at("urdf").get<std::string>();
    source.srdf = r.at("srdf").get<std::string>();
    source.package_dirs = r.at("package_dirs").get<std::vector<std::string>>();
    source.lenient_srdf = true;  // only drawn: an SRDF name the URDF lacks does not matter
    const RobotModel robot(source);
    const Environment env = environmentOf(result.at("environment"));
    const fs::path dir = o.out.empty() ? fs::absolute(o.result).parent_path() : fs::path(o.out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir)) throw Error(dir.string() + ": cannot create the output folder");
    const ViewerFiles files = writeViewer(result, robot, env, dir);
    for (const auto& m : files.missing_meshes)
      std::cerr << "nspg: warning: mesh not found: " << m << "\n";
    std::cout << "viewer " << fileUrl(files.index) << " (" << files.bytes / 1024 << " KiB)\n";
    if (!o.serve) return 0;
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    viewer::serveDirectory(dir.string(), o.port, g_stop, [](int port) {
      std::cout << "serving http://127.0.0.1:" << port << "/ (Ctrl-C stops)" << std::endl;
    });
    std::cout << "stopped\n";
    return 0;
  } catch (const Json::exception& e) {
    throw Error(o.result + ": not an nspg result (docs/result-format.md): " + e.what());
  }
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
