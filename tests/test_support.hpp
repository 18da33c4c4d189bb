#pragma once
// Shared fixtures for the tests: robots loaded once per test program, temporary files,
// and an assertion that an nspg::Error names what it should.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

#include "nspg/collision/robot.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace nspg::test {

/// Built with AddressSanitizer (slower: time bounds are wider there).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

inline const Robot& centauro() {
  static const Robot m(robotSource("centauro"));
  return m;
}

inline const Robot& talos() {
  static const Robot m(robotSource("talos"));
  return m;
}

inline std::string dataDir() { return NSPG_TEST_DATA_DIR; }

inline RobotSource walkerSource(bool with_srdf = true) {
  RobotSource s;
  s.urdf = dataDir() + "/nspg_test/urdf/walker.urdf";
  if (with_srdf) s.srdf = dataDir() + "/nspg_test/srdf/walker.srdf";
  s.package_dirs = {dataDir()};
  return s;
}

/// The COMAN+ files nspg ships (robots/cogimon).
inline std::string cogimonDir() { return std::string(NSPG_SOURCE_DIR) + "/robots/cogimon"; }

/// A fresh temporary directory, removed at destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("nspg-test-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string path() const { return path_.string(); }
  std::string write(const std::string& name, const std::string& content) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << content;
    return p.string();
  }

 private:
  std::filesystem::path path_;
};

/// The `nspg` command's exit status and its merged stdout and stderr.
struct CliRun {
  int status;
  std::string out;
};

/// Runs a shell command (stderr joined to stdout): its output and exit status.
inline CliRun runShell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WEXITSTATUS(st), out};
}

inline CliRun runCli(const std::string& args) {
  return runShell(std::string(NSPG_CLI) + " " + args);
}

/// The project's source folder (scenarios/, docs/, scripts/).
inline std::string sourceDir() { return NSPG_SOURCE_DIR; }

/// scripts/validate_json.py SCHEMA FILE (SCHEMA in docs/): "ok" or the errors, with its status.
inline CliRun validate(const std::string& schema, const std::string& file) {
  return runShell(std::string(NSPG_PYTHON) + " " + sourceDir() + "/scripts/validate_json.py " +
                  sourceDir() + "/docs/" + schema + " " + file);
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Expects `f` to throw nspg::Error whose message contains every one of `parts`.
inline void expectError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "expected nspg::Error, nothing was thrown";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "message lacks '" << p << "':\n" << msg;
  }
}

}  // namespace nspg::test
