#include "nspg/robot/robot_catalog.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "nspg/core/error.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

struct Entry {
  std::string urdf, srdf;  // relative to the robots folder
};

/// Robots whose files don't follow the `<name>_description/{urdf,srdf}/<name>.*` pattern.
const std::map<std::string, Entry>& explicitEntries() {
  static const std::map<std::string, Entry> entries{
      {"centauro",
       {"centauro_description/urdf/centauro.urdf", "centauro_description/srdf/centauro.srdf"}},
      {"talos", {"talos_data/robots/talos_reduced.urdf", "talos_data/srdf/talos.srdf"}},
      {"talos_full", {"talos_data/robots/talos_full_v2.urdf", "talos_data/srdf/talos.srdf"}},
  };
  return entries;
}

fs::path robotsDir() { return fs::path(robotDataDir()) / "example-robot-data" / "robots"; }

/// Robots nspg ships itself (robots/ of the repository, share/nspg/robots when installed): the
/// URDF and SRDF relative to the robot's folder, which is its package directory
/// (`package://NAME_urdf/...`).
const std::map<std::string, Entry>& ownEntries() {
  static const std::map<std::string, Entry> entries{
      {"cogimon", {"cogimon_urdf/urdf/cogimon.urdf", "cogimon_srdf/srdf/cogimon.srdf"}},
  };
  return entries;
}

std::vector<fs::path> filesIn(const fs::path& dir, const std::string& ext) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

/// `<stem>_description` or `<stem>_data`: its URDF is `urdf/<stem>.urdf` or `robots/<stem>.urdf`,
/// else the folder's only URDF; its SRDF likewise, and optional.
bool scanned(const fs::path& folder, const std::string& stem, Entry& e) {
  auto pick = [&](const std::string& ext, const std::vector<std::string>& subdirs) {
    for (const auto& sub : subdirs) {
      const fs::path p = folder / sub / (stem + ext);
      if (fs::is_regular_file(p)) return p.string();
    }
    for (const auto& sub : subdirs) {
      const auto files = filesIn(folder / sub, ext);
      if (files.size() == 1) return files[0].string();
    }
    return std::string();
  };
  e.urdf = pick(".urdf", {"urdf", "robots"});
  e.srdf = pick(".srdf", {"srdf"});
  return !e.urdf.empty();
}

/// The folder's other URDFs, each a robot named by its file's stem (`solo12`, `anymal`,
/// `anymal-kinova`) unless a robot has that name: its SRDF is `srdf/<stem>.srdf`, else the
/// folder's.
void addVariants(const fs::path& folder, const Entry& main, std::map<std::string, Entry>& out) {
  for (const std::string sub : {"urdf", "robots"})
    for (const auto& urdf : filesIn(folder / sub, ".urdf")) {
      const std::string stem = urdf.stem().string();
      if (urdf.string() == main.urdf || out.count(stem) != 0) continue;
      const fs::path srdf = folder / "srdf" / (stem + ".srdf");
      out[stem] = {urdf.string(), fs::is_regular_file(srdf) ? srdf.string() : main.srdf};
    }
}

std::map<std::string, Entry> catalog() {
  std::map<std::string, Entry> out;
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(robotsDir(), ec)) {
    if (!d.is_directory()) continue;
    const std::string folder = d.path().filename().string();
    for (const std::string suffix : {"_description", "_data"}) {
      if (folder.size() > suffix.size() &&
          folder.compare(folder.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const std::string stem = folder.substr(0, folder.size() - suffix.size());
        Entry e;
        if (!scanned(d.path(), stem, e)) {
          // several URDFs, none named after the folder (anymal_b_simple: anymal, anymal-kinova)
          addVariants(d.path(), Entry{}, out);
          continue;
        }
        out[stem] = e;
        addVariants(d.path(), e, out);
      }
    }
  }
  for (const auto& [name, e] : explicitEntries())
    out[name] = {(robotsDir() / e.urdf).string(), (robotsDir() / e.srdf).string()};
  for (const auto& [name, e] : ownEntries()) {
    const fs::path dir = fs::path(ownRobotsDir()) / name;
    out[name] = {(dir / e.urdf).string(), (dir / e.srdf).string()};
  }
  return out;
}

}  // namespace

std::string robotDataDir() {
  if (const char* d = std::getenv("NSPG_ROBOT_DATA_DIR"); d && *d) return d;
  return NSPG_ROBOT_DATA_DIR;
}

std::string ownRobotsDir() {
  if (const char* d = std::getenv("NSPG_ROBOTS_DIR"); d && *d) return d;
  // Installed: share/nspg/robots beside the library's lib/ (or lib/<arch>/) folder.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ownRobotsDir), &info) != 0 && info.dli_fname != nullptr) {
    fs::path prefix = fs::path(info.dli_fname).parent_path();
    for (int up = 0; up < 2; ++up) {
      prefix = prefix.parent_path();
      const fs::path installed = prefix / "share" / "nspg" / "robots";
      std::error_code ec;
      if (fs::is_directory(installed, ec)) return installed.string();
    }
  }
  return NSPG_OWN_ROBOTS_DIR;
}

std::vector<std::string> knownRobots() {
  std::vector<std::string> names;
  for (const auto& [name, e] : catalog()) names.push_back(name);
  return names;
}

RobotSource robotSource(const std::string& name) {
  const auto all = catalog();
  const auto it = all.find(name);
  if (it == all.end()) {
    std::ostringstream msg;
    msg << "unknown robot '" << name << "'; known robots (from " << robotsDir().string() << " and "
        << ownRobotsDir() << "):";
    for (const auto& [n, e] : all) msg << " " << n;
    msg << "; or give --urdf/--srdf/--package-dir";
    throw Error(msg.str());
  }
  RobotSource s;
  s.name = name;
  s.urdf = it->second.urdf;
  s.srdf = it->second.srdf;
  s.package_dirs = {robotDataDir()};
  if (ownEntries().count(name) != 0) s.package_dirs = {(fs::path(ownRobotsDir()) / name).string()};
  s.lenient_srdf = true;
  return s;
}

}  // namespace nspg
