#pragma once
// Shared fixtures for the tests: robots loaded once per test program, temporary files,
// and an assertion that an nspg::Error names what it should.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <random>
#include <string>

#include "nspg/error.hpp"
#include "nspg/robot_catalog.hpp"
#include "nspg/robot_model.hpp"

namespace nspg::test {

inline const RobotModel& centauro() {
  static const RobotModel m(robotSource("centauro"));
  return m;
}

inline const RobotModel& talos() {
  static const RobotModel m(robotSource("talos"));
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

/// The COMAN+ files in ../shared, or empty when that folder is absent.
inline std::string cogimonDir() {
  const std::string d = std::string(NSPG_SHARED_DIR) + "/robots/cogimon";
  return std::filesystem::is_directory(d) ? d : std::string();
}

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

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Expects `f` to throw nspg::Error whose message contains every one of `parts`.
inline void expectError(const std::function<void()>& f, std::initializer_list<std::string> parts) {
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
