// Problem files: the shipped examples load; every malformed file gives an error naming the
// file, the line and the key.

#include <cmath>

#include "nspg/io/problem.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::expectError;
using test::TempDir;

const std::string kWheels = R"(robot: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
)";

std::string examples() { return std::string(NSPG_TEST_DATA_DIR) + "/../../examples"; }

TEST(ProblemFile, ShippedExamplesLoad) {
  for (const char* f : {"centauro_wheels.yaml", "talos_feet.yaml"}) {
    const ProblemFile p = readProblemFile(examples() + "/" + f);
    const Robot robot(p.robot);
    EXPECT_EQ(problemConfiguration(p, robot).size(), robot.nq());
    EXPECT_NO_THROW(validateProblemStance(p, robot));
    EXPECT_GE(p.stance.size(), 2);
  }
}

TEST(ProblemFile, ReadsEveryField) {
  TempDir tmp;
  const std::string path = tmp.write("p.yaml", R"(robot:
  urdf: walker.urdf
  package_dirs: [pkgs]
q: [0, 0, 1, 0, 0, 0, 1]
stance:
  - frame: l_foot
    type: surface
    position: [0.1, 0.2, 0.3]
    quaternion: [0, 0, 0.7071067811865476, 0.7071067811865476]
    friction: 0.6
    half_size: [0.06, 0.03]
    min_normal_force: 5
    max_normal_force: 500
)");
  const ProblemFile p = readProblemFile(path);
  EXPECT_EQ(p.robot.urdf, tmp.path() + "/walker.urdf");  // relative to the file
  EXPECT_EQ(p.robot.package_dirs, std::vector<std::string>{tmp.path() + "/pkgs"});
  ASSERT_EQ(p.q_values.size(), 7);
  EXPECT_EQ(p.q_values[2], 1.0);
  ASSERT_EQ(p.stance.size(), 1);
  const Contact& c = p.stance.contacts[0];
  EXPECT_EQ(c.type, ContactType::Surface);
  EXPECT_EQ(c.position, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_NEAR(c.orientation.z(), 0.7071067811865476, 1e-15);
  EXPECT_EQ(c.friction, 0.6);
  EXPECT_EQ(c.half_size, Eigen::Vector2d(0.06, 0.03));
  EXPECT_EQ(c.min_normal_force, 5);
  EXPECT_EQ(c.max_normal_force, 500);
  EXPECT_EQ(p.contact_lines, std::vector<int>{6});
}

TEST(ProblemFile, TorqueLimitsOptionIsOffByDefaultAndParsed) {
  TempDir tmp;
  EXPECT_FALSE(
      readProblemFile(tmp.write("a.yaml", kWheels)).parameters.check.statics.torque_limits);
  const ProblemFile p =
      readProblemFile(tmp.write("b.yaml", kWheels + "parameters:\n  torque_limits: true\n"));
  EXPECT_TRUE(p.parameters.check.statics.torque_limits);
  const ProblemFile off =
      readProblemFile(tmp.write("c.yaml", kWheels + "parameters:\n  torque_limits: false\n"));
  EXPECT_FALSE(off.parameters.check.statics.torque_limits);
}

struct BadCase {
  const char* name;
  std::string replace, with;  // applied to kWheels (replace empty: `with` is the whole file)
  std::vector<std::string> expect;
};

TEST(ProblemFile, MalformedFilesNameFileLineAndKey) {
  const std::vector<BadCase> cases = {
      {"unknown top key",
       "q: homing_balanced",
       "q: homing_balanced\nseed: 3",
       {":3", "'seed'", "unknown key"}},
      {"missing robot", "robot: centauro\n", "", {"'robot'", "missing"}},
      {"unknown robot",
       "robot: centauro",
       "robot: centaur",
       {":1", "'robot'", "unknown robot 'centaur'"}},
      {"wrong type",
       "friction: 0.7}",
       "friction: high}",
       {":4", "stance[0].friction", "'high' is not a number"}},
      {"bad friction", "friction: 0.7}", "friction: -0.1}", {":4", "stance[0].friction", "> 0"}},
      {"bad contact type",
       "type: point, position: [0.488",
       "type: line, position: [0.488",
       {":4", "stance[0].type", "'line'"}},
      {"short position",
       "[0.467, -0.354, 0.0]",
       "[0.467, -0.354]",
       {":5", "stance[1].position", "expected 3 numbers"}},
      {"bad quaternion",
       "friction: 0.7}\n  - {frame: contact_2",
       "friction: 0.7, quaternion: [0, 0, 0, 2]}\n  - {frame: contact_2",
       {":4", "stance[0].quaternion", "norm 1"}},
      {"unknown contact key",
       "friction: 0.7}\n  - {frame: contact_2",
       "friction: 0.7, mu: 1}\n  - {frame: contact_2",
       {":4", "stance[0].mu", "unknown key"}},
      {"half size on a point",
       "friction: 0.7}\n  - {frame: contact_2",
       "friction: 0.7, half_size: [1, 1]}\n  - {frame: contact_2",
       {"stance[0].half_size", "only a surface"}},
      {"stance not a list",
       "",
       "robot: centauro\nq: homing_balanced\nstance: 3\n",
       {":3", "'stance'", "expected a list"}},
      {"yaml syntax", "q: homing_balanced", "q: [homing", {"YAML syntax error"}},
      {"torque_limits not a boolean",
       "",
       kWheels + "parameters:\n  dt: 0.01\n  torque_limits: maybe\n",
       {":8", "parameters.torque_limits", "'maybe' is not true or false"}},
      {"torque_limits a list",
       "",
       kWheels + "parameters:\n  torque_limits: [true]\n",
       {":7", "parameters.torque_limits", "expected true or false"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir tmp;
    std::string text = kWheels;
    if (c.replace.empty()) {
      text = c.with;
    } else {
      const auto at = text.find(c.replace);
      ASSERT_NE(at, std::string::npos) << c.replace;
      text.replace(at, c.replace.size(), c.with);
    }
    const std::string path = tmp.write("bad.yaml", text);
    std::vector<std::string> parts{path};
    parts.insert(parts.end(), c.expect.begin(), c.expect.end());
    try {
      readProblemFile(path);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      for (const auto& p : parts)
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << p << "\n" << e.what();
    }
  }
}

TEST(ProblemFile, ErrorsFoundOnceTheRobotIsLoaded) {
  TempDir tmp;
  auto load = [&](const std::string& text) {
    const ProblemFile p = readProblemFile(tmp.write("p.yaml", text));
    const Robot robot(p.robot);
    problemConfiguration(p, robot);
    validateProblemStance(p, robot);
  };
  std::string t = kWheels;
  t.replace(t.find("q: homing_balanced"), 18, "q: homing_x");
  expectError([&] { load(t); }, {"p.yaml:2", "'q'", "homing_x", "homing_balanced"});
  t = kWheels;
  t.replace(t.find("q: homing_balanced"), 18, "q: [1, 2, 3]");
  expectError([&] { load(t); }, {"p.yaml:2", "'q'", "expected 46 numbers"});
  t = kWheels;
  t.replace(t.find("frame: contact_2"), 16, "frame: contact_7");
  expectError([&] { load(t); }, {"p.yaml:5", "contact 1", "contact_7", "unknown frame"});
  t = kWheels;
  t.replace(t.find("frame: contact_2"), 16, "frame: contact_1");
  expectError([&] { load(t); }, {"p.yaml:5", "already used by contact 0"});
  expectError([&] { readProblemFile(tmp.path() + "/none.yaml"); }, {"none.yaml", "not found"});
}

TEST(ProblemFile, AcceptsContactsAsResultJsonWritesThem) {
  // result.json writes half_size [0, 0] for a point contact and null for an unbounded force.
  TempDir tmp;
  const ProblemFile p = readProblemFile(tmp.write("p.yaml", R"(robot: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], quaternion: [0, 0, 0, 1],
     friction: 0.7, half_size: [0, 0], min_normal_force: 0, max_normal_force: null}
)"));
  ASSERT_EQ(p.stance.size(), 1);
  EXPECT_TRUE(std::isinf(p.stance.contacts[0].max_normal_force));
  EXPECT_TRUE(p.stance.contacts[0].half_size.isZero());
}

TEST(ProblemFile, RobotFramesAreRead) {
  TempDir tmp;
  const std::string path = tmp.write("p.yaml", R"(robot:
  name: go1
  frames:
    FL_ground: {parent: FL_foot, position: [0, 0, -0.02]}
    FR_ground: {parent: FR_foot, position: [0, 0, -0.02], quaternion: [0, 0, 0, 1]}
q: standing
stance:
  - {frame: FL_ground, type: point, position: [0.2, 0.1, 0], friction: 0.6}
)");
  const ProblemFile p = readProblemFile(path);
  ASSERT_EQ(p.robot.frames.size(), 2u);
  EXPECT_EQ(p.robot.frames[0].name, "FL_ground");
  EXPECT_EQ(p.robot.frames[1].parent, "FR_foot");
  EXPECT_EQ(p.robot.frames[0].placement.translation(), Eigen::Vector3d(0, 0, -0.02));

  const std::string bad = tmp.write("bad.yaml", R"(robot:
  name: go1
  frames:
    FL_ground: {parent: FL_foot, xyz: [0, 0, -0.02]}
q: standing
stance:
  - {frame: FL_ground, type: point, position: [0.2, 0.1, 0], friction: 0.6}
)");
  expectError([&] { readProblemFile(bad); }, {bad + ":4", "xyz"});
}

}  // namespace
}  // namespace nspg
