// Every error path of loading a robot names the file and the element at fault.

#include "test_support.hpp"

namespace nspg {
namespace {

using test::expectError;
using test::readFile;
using test::TempDir;
using test::walkerSource;

std::string walkerUrdf() { return readFile(walkerSource().urdf); }
std::string walkerSrdf() { return readFile(walkerSource().srdf); }

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(RobotErrors, MissingUrdf) {
  RobotSource s = walkerSource();
  s.urdf = "/nonexistent/robot.urdf";
  expectError([&] { RobotModel m(s); }, {"/nonexistent/robot.urdf", "not found"});
  s.urdf.clear();
  expectError([&] { RobotModel m(s); }, {"no URDF"});
}

TEST(RobotErrors, UrdfThatIsNotXml) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("bad.urdf", "<robot name='x'>\n<link name='a'>\n</robot>\n");
  expectError([&] { RobotModel m(s); }, {s.urdf, "not valid XML"});
}

TEST(RobotErrors, UrdfThatDoesNotParse) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("bad.urdf", replaced(walkerUrdf(), "<parent link=\"l_thigh\"/>",
                                          "<parent link=\"no_such_link\"/>"));
  expectError([&] { RobotModel m(s); }, {s.urdf, "not a valid URDF", "no_such_link"});
}

TEST(RobotErrors, MissingMeshNamesUriAndEveryDirectoryTried) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("robot.urdf", replaced(walkerUrdf(), "package://nspg_test/meshes/cube.stl",
                                            "package://nspg_test/meshes/missing.stl"));
  s.package_dirs = {test::dataDir(), tmp.path()};
  expectError([&] { RobotModel m(s); },
              {s.urdf, "link 'body'", "package://nspg_test/meshes/missing.stl",
               test::dataDir() + "/nspg_test/meshes/missing.stl",
               tmp.path() + "/nspg_test/meshes/missing.stl"});
  // No package directory at all.
  s.package_dirs.clear();
  expectError([&] { RobotModel m(s); },
              {"package://nspg_test/meshes/missing.stl", "no package directory"});
}

TEST(RobotErrors, MissingPackageDirectory) {
  RobotSource s = walkerSource();
  s.package_dirs = {"/nonexistent/pkgs"};
  expectError([&] { RobotModel m(s); }, {"/nonexistent/pkgs", "does not exist"});
}

TEST(RobotErrors, MissingSrdf) {
  RobotSource s = walkerSource();
  s.srdf = "/nonexistent/robot.srdf";
  expectError([&] { RobotModel m(s); }, {"/nonexistent/robot.srdf", "not found"});
}

TEST(RobotErrors, SrdfNotXml) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", "<robot name='walker'>\n  <group name='a'>\n</robot>\n");
  expectError([&] { RobotModel m(s); }, {s.srdf, "not valid XML"});
}

TEST(RobotErrors, SrdfUnknownLinkInChain) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf =
      tmp.write("bad.srdf", replaced(walkerSrdf(), "tip_link=\"l_foot\"", "tip_link=\"l_toe\""));
  expectError([&] { RobotModel m(s); }, {s.srdf + ":3", "left_leg", "'l_toe'"});
}

TEST(RobotErrors, SrdfUnknownJointInGroupState) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "name=\"l_knee\"", "name=\"l_kne\""));
  expectError([&] { RobotModel m(s); },
              {s.srdf + ":8", "group_state 'stand'", "'l_kne'", "l_knee"});
  // Lenient: skipped with a warning instead.
  s.lenient_srdf = true;
  const RobotModel m(s);
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings().back().find("l_kne"), std::string::npos);
}

TEST(RobotErrors, SrdfUnknownLinkInDisabledPair) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "link2=\"r_foot\"", "link2=\"r_fot\""));
  expectError([&] { RobotModel m(s); }, {s.srdf + ":14", "disable_collisions", "'r_fot'"});
}

TEST(RobotErrors, SrdfMalformedValue) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "value=\"0.6\"", "value=\"abc\""));
  expectError([&] { RobotModel m(s); }, {s.srdf + ":8", "'abc'", "not a number"});
  s.srdf = tmp.write("bad2.srdf",
                     replaced(walkerSrdf(), "<chain base_link=\"body\" tip_link=\"wheel\"/>",
                              "<chain tip_link=\"wheel\"/>"));
  expectError([&] { RobotModel m(s); }, {s.srdf + ":5", "base_link"});
}

TEST(RobotErrors, UnknownRobotNameListsKnownOnes) {
  expectError([] { robotSource("centaur"); },
              {"unknown robot 'centaur'", "centauro", "talos", "go2"});
}

}  // namespace
}  // namespace nspg
