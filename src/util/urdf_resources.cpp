#include "util/urdf_resources.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>

#include <urdf_parser/urdf_parser.h>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "nspg/core/error.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

/// Collects urdfdom's console_bridge messages instead of printing them.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

std::mutex& urdfParserMutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::shared_ptr<urdf::ModelInterface> readUrdf(const std::string& path) {
  if (!fs::is_regular_file(path)) throw Error(path + ": URDF file not found");
  // XML syntax first: tinyxml2 names the line.
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path + ":" + std::to_string(doc.ErrorLineNum()) +
                ": URDF is not valid XML: " + doc.ErrorStr());

  std::lock_guard<std::mutex> lock(urdfParserMutex());
  CapturingHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  std::shared_ptr<urdf::ModelInterface> model;
  try {
    model = urdf::parseURDFFile(path);
  } catch (...) {
    console_bridge::useOutputHandler(previous);
    throw;
  }
  console_bridge::useOutputHandler(previous);
  if (!model) {
    std::ostringstream msg;
    msg << path << ": not a valid URDF";
    for (const auto& m : handler.messages) msg << "\n  urdfdom: " << m;
    throw Error(msg.str());
  }
  return model;
}

std::string resolveMeshUri(const std::string& uri, const std::string& urdf_dir,
                           const std::vector<std::string>& package_dirs,
                           std::vector<std::string>* tried) {
  auto attempt = [&](const fs::path& p) -> bool {
    if (tried) tried->push_back(p.string());
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  const std::string pkg = "package://";
  const std::string file = "file://";
  if (uri.compare(0, pkg.size(), pkg) == 0) {
    const std::string rest = uri.substr(pkg.size());
    for (const auto& dir : package_dirs) {
      const fs::path p = fs::path(dir) / rest;
      if (attempt(p)) return fs::absolute(p).lexically_normal().string();
    }
    return {};
  }
  fs::path p =
      uri.compare(0, file.size(), file) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  if (p.is_relative()) p = fs::path(urdf_dir) / p;
  if (attempt(p)) return fs::absolute(p).lexically_normal().string();
  return {};
}

std::vector<CollisionMesh> resolveCollisionMeshes(const urdf::ModelInterface& urdf,
                                                  const std::string& urdf_path,
                                                  const std::vector<std::string>& package_dirs) {
  std::vector<CollisionMesh> meshes;
  const std::string urdf_dir = fs::path(urdf_path).parent_path().string();
  for (const auto& [name, link] : urdf.links_) {
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry || col->geometry->type != urdf::Geometry::MESH) continue;
      const auto& mesh = static_cast<const urdf::Mesh&>(*col->geometry);
      std::vector<std::string> tried;
      const std::string path = resolveMeshUri(mesh.filename, urdf_dir, package_dirs, &tried);
      if (path.empty()) {
        std::ostringstream msg;
        msg << urdf_path << ": link '" << name << "': collision mesh '" << mesh.filename
            << "' not found; tried:";
        if (tried.empty()) msg << " (no package directory given)";
        for (const auto& t : tried) msg << "\n  " << t;
        throw Error(msg.str());
      }
      meshes.push_back({name, mesh.filename, path});
    }
  }
  return meshes;
}

}  // namespace nspg
