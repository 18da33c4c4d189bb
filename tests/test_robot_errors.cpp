// Every error path of loading a robot names the file and the element at fault.

#include "nspg/robot/kinematics.hpp"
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
  expectError([&] { Robot m(s); }, {"/nonexistent/robot.urdf", "not found"});
  s.urdf.clear();
  expectError([&] { Robot m(s); }, {"no URDF"});
}

TEST(RobotErrors, UrdfThatIsNotXml) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("bad.urdf", "<robot name='x'>\n<link name='a'>\n</robot>\n");
  expectError([&] { Robot m(s); }, {s.urdf, "not valid XML"});
}

TEST(RobotErrors, UrdfThatDoesNotParse) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("bad.urdf", replaced(walkerUrdf(), "<parent link=\"l_thigh\"/>",
                                          "<parent link=\"no_such_link\"/>"));
  expectError([&] { Robot m(s); }, {s.urdf, "not a valid URDF", "no_such_link"});
}

TEST(RobotErrors, MissingMeshNamesUriAndEveryDirectoryTried) {
  TempDir tmp;
  RobotSource s = walkerSource(false);
  s.urdf = tmp.write("robot.urdf", replaced(walkerUrdf(), "package://nspg_test/meshes/cube.stl",
                                            "package://nspg_test/meshes/missing.stl"));
  s.package_dirs = {test::dataDir(), tmp.path()};
  expectError([&] { Robot m(s); }, {s.urdf, "link 'body'", "package://nspg_test/meshes/missing.stl",
                                    test::dataDir() + "/nspg_test/meshes/missing.stl",
                                    tmp.path() + "/nspg_test/meshes/missing.stl"});
  // No package directory at all.
  s.package_dirs.clear();
  expectError([&] { Robot m(s); },
              {"package://nspg_test/meshes/missing.stl", "no package directory"});
}

TEST(RobotErrors, MissingPackageDirectory) {
  RobotSource s = walkerSource();
  s.package_dirs = {"/nonexistent/pkgs"};
  expectError([&] { Robot m(s); }, {"/nonexistent/pkgs", "does not exist"});
}

TEST(RobotErrors, MissingSrdf) {
  RobotSource s = walkerSource();
  s.srdf = "/nonexistent/robot.srdf";
  expectError([&] { Robot m(s); }, {"/nonexistent/robot.srdf", "not found"});
}

TEST(RobotErrors, SrdfNotXml) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", "<robot name='walker'>\n  <group name='a'>\n</robot>\n");
  expectError([&] { Robot m(s); }, {s.srdf, "not valid XML"});
}

TEST(RobotErrors, SrdfUnknownLinkInChain) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf =
      tmp.write("bad.srdf", replaced(walkerSrdf(), "tip_link=\"l_foot\"", "tip_link=\"l_toe\""));
  expectError([&] { Robot m(s); }, {s.srdf + ":3", "left_leg", "'l_toe'"});
}

TEST(RobotErrors, SrdfUnknownJointInGroupState) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "name=\"l_knee\"", "name=\"l_kne\""));
  expectError([&] { Robot m(s); }, {s.srdf + ":8", "group_state 'stand'", "'l_kne'", "l_knee"});
  // Lenient: skipped with a warning instead.
  s.lenient_srdf = true;
  const Robot m(s);
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings().back().find("l_kne"), std::string::npos);
}

TEST(RobotErrors, SrdfUnknownLinkInDisabledPair) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "link2=\"r_foot\"", "link2=\"r_fot\""));
  expectError([&] { Robot m(s); }, {s.srdf + ":14", "disable_collisions", "'r_fot'"});
}

TEST(RobotErrors, SrdfMalformedValue) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("bad.srdf", replaced(walkerSrdf(), "value=\"0.6\"", "value=\"abc\""));
  expectError([&] { Robot m(s); }, {s.srdf + ":8", "'abc'", "not a number"});
  s.srdf = tmp.write("bad2.srdf",
                     replaced(walkerSrdf(), "<chain base_link=\"body\" tip_link=\"wheel\"/>",
                              "<chain tip_link=\"wheel\"/>"));
  expectError([&] { Robot m(s); }, {s.srdf + ":5", "base_link"});
}

/// An SRDF for the walker with these groups (one a line, from line 3).
std::string srdfWithGroups(const std::string& groups) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"walker\">\n" + groups + "</robot>\n";
}

/// The warnings that contain every one of `parts`.
int warningsWith(const Robot& m, std::initializer_list<std::string> parts) {
  int n = 0;
  for (const auto& w : m.warnings()) {
    bool all = true;
    for (const auto& p : parts) all = all && w.find(p) != std::string::npos;
    n += all;
  }
  return n;
}

std::string allWarnings(const Robot& m) {
  std::string out;
  for (const auto& w : m.warnings()) out += w + "\n";
  return out;
}

const Chain* chainNamed(const Robot& m, const std::string& name) {
  for (const auto& c : m.chains())
    if (c.name == name) return &c;
  return nullptr;
}

TEST(RobotErrors, SrdfGroupWhoseJointsAndChainDisagreeUsesTheJoints) {
  // As hyq.srdf's rh_leg: the right leg's joints, the left foot as the chain's tip.
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write(
      "g.srdf",
      srdfWithGroups("  <group name=\"left_leg\"><chain base_link=\"body\" tip_link=\"l_foot\"/>"
                     "<joint name=\"l_hip\"/><joint name=\"l_knee\"/></group>\n"
                     "  <group name=\"right_leg\">\n"
                     "    <chain base_link=\"body\" tip_link=\"l_foot\"/>\n"
                     "    <joint name=\"r_hip\"/><joint name=\"r_knee\"/>\n"
                     "  </group>\n"));
  const Robot m(s);
  EXPECT_EQ(warningsWith(m, {s.srdf + ":4", "group 'right_leg'", "body -> l_foot", "l_hip, l_knee",
                             "r_hip, r_knee", "connected path", "chain body -> r_foot"}),
            1)
      << allWarnings(m);
  const Chain* right = chainNamed(m, "right_leg");
  ASSERT_NE(right, nullptr);
  EXPECT_EQ(right->tip, "r_foot");  // the fixed foot beyond r_knee's shin
  EXPECT_EQ(right->joints, (std::vector<std::string>{"r_hip", "r_knee"}));
  EXPECT_EQ(chainNamed(m, "left_leg")->joints, (std::vector<std::string>{"l_hip", "l_knee"}));
  // Resolved, the two chains no longer share a tip: no warning about it.
  EXPECT_EQ(warningsWith(m, {"share a tip"}), 0) << allWarnings(m);
}

TEST(RobotErrors, SrdfChainsSharingATipAreWarned) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write(
      "g.srdf",
      srdfWithGroups(
          "  <group name=\"a\"><chain base_link=\"body\" tip_link=\"l_foot\"/></group>\n"
          "  <group name=\"b\"><chain base_link=\"body\" tip_link=\"l_foot\"/></group>\n"));
  const Robot m(s);
  EXPECT_EQ(warningsWith(
                m, {s.srdf + ":4", "group 'b'", "'l_foot'", "group 'a' (line 3)", "share a tip"}),
            1)
      << allWarnings(m);
}

TEST(RobotErrors, SrdfGroupJointsShortOfTheChainOrDisconnected) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write(
      "g.srdf", srdfWithGroups(
                    // Only part of the chain's joints (as iCub's legs, whose chain starts at the
                    // chest above the torso joints; and a fixed joint, which moves nothing): a
                    // connected path, used, the chain's tip kept as the last joint moves it.
                    "  <group name=\"short\"><chain base_link=\"body\" tip_link=\"l_foot\"/>"
                    "<joint name=\"l_knee\"/><joint name=\"l_ankle\"/></group>\n"
                    // Joints of two legs: no single path, the chain is used.
                    "  <group name=\"mixed\"><chain base_link=\"body\" tip_link=\"r_foot\"/>"
                    "<joint name=\"l_hip\"/><joint name=\"r_knee\"/></group>\n"
                    // Agreeing: silent.
                    "  <group name=\"arm\"><chain base_link=\"body\" tip_link=\"wheel\"/>"
                    "<joint name=\"shoulder\"/><joint name=\"wheel_joint\"/></group>\n"));
  const Robot m(s);
  EXPECT_EQ(warningsWith(m, {s.srdf + ":3", "group 'short'", "moves l_hip, l_knee",
                             "<joint>s are l_knee:", "so they are used: chain l_thigh -> l_foot"}),
            1)
      << allWarnings(m);
  EXPECT_EQ(warningsWith(m, {s.srdf + ":4", "group 'mixed'", "not form one connected path",
                             "the chain is used"}),
            1)
      << allWarnings(m);
  EXPECT_EQ(warningsWith(m, {"group 'arm'"}), 0) << allWarnings(m);
  EXPECT_EQ(chainNamed(m, "short")->joints, (std::vector<std::string>{"l_knee"}));
  EXPECT_EQ(chainNamed(m, "short")->tip, "l_foot");
  EXPECT_EQ(chainNamed(m, "mixed")->joints, (std::vector<std::string>{"r_hip", "r_knee"}));
}

TEST(RobotErrors, SrdfGroupNamesTheUrdfLacksAreWarned) {
  TempDir tmp;
  RobotSource s = walkerSource();
  s.srdf = tmp.write("g.srdf", srdfWithGroups("  <group name=\"legs\">\n"
                                              "    <link name=\"l_thigh\"/>\n"
                                              "    <link name=\"l_tigh\"/>\n"
                                              "    <joint name=\"r_kne\"/>\n"
                                              "    <joint name=\"l_hip\"/><joint name=\"l_hip\"/>\n"
                                              "  </group>\n"));
  const Robot m(s);
  EXPECT_EQ(warningsWith(m, {s.srdf + ":5", "group 'legs'", "link 'l_tigh'",
                             "not a link of the URDF", "ignored"}),
            1)
      << allWarnings(m);
  EXPECT_EQ(
      warningsWith(m, {s.srdf + ":6", "group 'legs'", "joint 'r_kne'", "not a joint of the URDF"}),
      1)
      << allWarnings(m);
  EXPECT_EQ(warningsWith(m, {s.srdf + ":7", "joint 'l_hip'", "listed twice"}), 1) << allWarnings(m);
  EXPECT_EQ(warningsWith(m, {"l_thigh"}), 0) << allWarnings(m);
}

TEST(RobotErrors, UnknownRobotNameListsKnownOnes) {
  expectError([] { robotSource("centaur"); },
              {"unknown robot 'centaur'", "centauro", "talos", "go2"});
}

TEST(RobotErrors, AddedFramesAreCheckedAndPlaced) {
  RobotSource s = robotSource("go1");
  FrameSpec f;
  f.name = "FL_ground";
  f.parent = "FL_foot";
  f.placement.translation() = Eigen::Vector3d(0, 0, -0.02);
  s.frames = {f};
  const Robot m(s);
  ASSERT_TRUE(m.hasFrame("FL_ground"));
  RobotData d(m);
  forwardKinematics(m, d, m.defaultPosture());
  const Eigen::Isometry3d foot = framePlacement(m, d, m.frameId("FL_foot"));
  const Eigen::Isometry3d ground = framePlacement(m, d, m.frameId("FL_ground"));
  EXPECT_LT((ground.translation() - foot * Eigen::Vector3d(0, 0, -0.02)).norm(), 1e-12);
  EXPECT_EQ(m.frameLink(m.frameId("FL_ground")), "FL_foot");

  RobotSource unknown = s;
  unknown.frames[0].parent = "FL_fot";
  expectError([&] { Robot bad(unknown); },
              {"added frame 'FL_ground'", "parent 'FL_fot'", "not a link or frame"});
  RobotSource twice = s;
  twice.frames[0].name = "FL_foot";
  expectError([&] { Robot bad(twice); }, {"added frame 'FL_foot'", "already has a frame"});
}

}  // namespace
}  // namespace nspg
