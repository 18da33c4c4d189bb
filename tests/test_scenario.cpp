// Scenario files and the stance patterns: the generators' sequences, every field read, the
// shipped scenarios load, and malformed files give an error naming the file, the line and
// the key.

#include <cmath>
#include <tuple>

#include "nspg/io/scenario.hpp"
#include "nspg/stance/stance_patterns.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::expectError;
using test::TempDir;

const char* kCentauroStart = "homing_balanced";

std::string scenarioText(const std::string& stances, const std::string& extra = "") {
  return "robot: centauro\nstart: " + std::string(kCentauroStart) + "\n" + extra + "stances:\n" +
         stances;
}

const std::string kOneStance =
    R"(  - - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}
    - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
)";

Contact foot(const std::string& frame) {
  Contact c;
  c.frame = frame;
  c.type = ContactType::Surface;
  c.half_size = {0.1, 0.05};
  c.friction = 0.8;
  return c;
}

bool sameFrames(const Stance& a, const Stance& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i)
    if (a.contacts[i].frame != b.contacts[i].frame) return false;
  return true;
}

/// Consecutive stances differ by exactly one contact added or removed (§4 connectivity).
int contactDifference(const Stance& a, const Stance& b) {
  int diff = 0;
  for (const auto& c : a.contacts) {
    bool found = false;
    for (const auto& d : b.contacts) found = found || d.frame == c.frame;
    diff += !found;
  }
  for (const auto& c : b.contacts) {
    bool found = false;
    for (const auto& d : a.contacts) found = found || d.frame == c.frame;
    diff += !found;
  }
  return diff;
}

TEST(Path, FrameFollowsTheSegments) {
  const Path p({{0, 0, 0}, {1, 0, 0}, {1, 2, 0.5}});
  EXPECT_NEAR(p.length(), 1.0 + std::sqrt(4.25), 1e-12);
  const Eigen::Isometry3d a = p.frame(0.5);
  EXPECT_TRUE(a.translation().isApprox(Eigen::Vector3d(0.5, 0, 0)));
  EXPECT_TRUE(a.linear().isIdentity(1e-12));
  const Eigen::Isometry3d b = p.frame(1.0 + std::sqrt(4.25) / 2);
  EXPECT_TRUE(b.translation().isApprox(Eigen::Vector3d(1, 1, 0.25)));
  // x along the horizontal tangent (+y), z stays up
  EXPECT_TRUE(b.linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(b.linear().col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(p.frame(100).translation().isApprox(Eigen::Vector3d(1, 2, 0.5)));
  expectError([] { Path({{0, 0, 0}}); }, {"two waypoints"});
  expectError([] { Path({{0, 0, 0}, {0, 0, 0.0005}}); }, {"1 mm"});
  expectError([] { Path({{0, 0, 0}, {0, 0, 1}}); }, {"vertical"});
}

TEST(WalkStances, AlternatesSingleAndDoubleStances) {
  WalkPattern w;
  w.left = foot("l_sole");
  w.right = foot("r_sole");
  w.path = {{0, 0, 0}, {1, 0, 0}};
  w.step_length = 0.25;
  w.step_width = 0.2;
  const auto stances = walkStances(w);
  // left 0.25, right 0.5, left 0.75, right 1.0, left 1.0: D0 then 5 × (S, D)
  ASSERT_EQ(stances.size(), 11u);
  EXPECT_EQ(stances[0].size(), 2);
  for (std::size_t i = 1; i < stances.size(); ++i) {
    EXPECT_EQ(stances[i].size(), i % 2 ? 1 : 2) << i;
    EXPECT_EQ(contactDifference(stances[i - 1], stances[i]), 1) << i;
  }
  EXPECT_EQ(stances[1].contacts[0].frame, "r_sole");  // left swings first
  EXPECT_EQ(stances[3].contacts[0].frame, "l_sole");
  const auto& last = stances.back();
  EXPECT_TRUE(last.contacts[0].position.isApprox(Eigen::Vector3d(1.0, 0.1, 0)));
  EXPECT_TRUE(last.contacts[1].position.isApprox(Eigen::Vector3d(1.0, -0.1, 0)));
  EXPECT_TRUE(stances[2].contacts[0].position.isApprox(Eigen::Vector3d(0.25, 0.1, 0)));
  EXPECT_TRUE(stances[4].contacts[1].position.isApprox(Eigen::Vector3d(0.5, -0.1, 0)));
  for (const auto& st : stances)
    for (const auto& c : st.contacts) {
      EXPECT_EQ(c.type, ContactType::Surface);
      EXPECT_DOUBLE_EQ(c.friction, 0.8);
    }
}

TEST(WalkStances, RightFirstAndTurningPath) {
  WalkPattern w;
  w.left = foot("l_sole");
  w.right = foot("r_sole");
  w.path = {{0, 0, 0}, {0, 0.6, 0}};  // walking along +y
  w.step_length = 0.3;
  w.step_width = 0.2;
  w.left_first = false;
  w.include_start = false;
  const auto stances = walkStances(w);
  ASSERT_EQ(stances.size(), 6u);  // right 0.3, left 0.6, right 0.6
  EXPECT_EQ(stances[0].contacts[0].frame, "l_sole");
  // left of a walker heading +y is −x
  EXPECT_TRUE(stances[1].contacts[1].position.isApprox(Eigen::Vector3d(0.1, 0.3, 0)));
  const Eigen::Matrix3d R = stances[1].contacts[0].rotation();
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  w.step_length = 0;
  expectError([&] { walkStances(w); }, {"step_length"});
}

TEST(RollStances, SameContactSetMovedAlongThePath) {
  RollPattern r;
  Contact c;
  c.frame = "wheel";
  c.position = {0.3, 0.2, 0.0};
  r.contacts = {c};
  c.frame = "wheel2";
  c.position = {-0.3, 0.2, 0.0};
  r.contacts.push_back(c);
  r.path = {{1, 1, 0}, {1, 2, 0}};
  r.step_length = 0.3;
  const auto stances = rollStances(r);
  ASSERT_EQ(stances.size(), 5u);  // 0, 0.3, 0.6, 0.9, 1.0
  for (const auto& st : stances) EXPECT_TRUE(sameFrames(st, stances[0]));
  // heading +y: the path frame's x is world y, its y is world −x
  EXPECT_TRUE(stances[0].contacts[0].position.isApprox(Eigen::Vector3d(0.8, 1.3, 0)));
  EXPECT_TRUE(stances[4].contacts[1].position.isApprox(Eigen::Vector3d(0.8, 1.7, 0)));
  r.include_start = false;
  EXPECT_EQ(rollStances(r).size(), 4u);
}

TEST(CrawlStances, OneFootAtATimeLiftedThenPlacedOneStrideOn) {
  CrawlPattern c;
  for (const auto& [name, x, y] : {std::tuple<const char*, double, double>{"LH", -0.3, 0.2},
                                   {"LF", 0.3, 0.2},
                                   {"RH", -0.3, -0.2},
                                   {"RF", 0.3, -0.2}}) {
    Contact k;
    k.frame = name;
    k.position = {x, y, 0.0};
    c.contacts.push_back(k);
  }
  c.path = {{0, 0, 0}, {0.25, 0, 0}};
  c.step_length = 0.1;
  const auto stances = crawlStances(c);
  // every foot at 0, then strides to 0.1, 0.2 and 0.25: 8 stances each
  ASSERT_EQ(stances.size(), 1u + 3 * 8);
  EXPECT_EQ(crawlStanceCount(c), stances.size());
  const double s_of_stride[] = {0.1, 0.2, 0.25};
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < 4; ++i) {
      const Stance& lifted = stances[1 + 8 * k + 2 * i];
      const Stance& placed = stances[2 + 8 * k + 2 * i];
      ASSERT_EQ(lifted.size(), 3);
      ASSERT_EQ(placed.size(), 4);
      for (const auto& f : lifted.contacts) EXPECT_NE(f.frame, c.contacts[i].frame);
      // the foot stepped to its stride's s, the others where they were
      const Stance& before = stances[8 * k + 2 * i];
      for (int j = 0; j < 4; ++j) {
        const double dx = placed.contacts[static_cast<std::size_t>(j)].position.x() -
                          c.contacts[static_cast<std::size_t>(j)].position.x();
        if (j == static_cast<int>(i))
          EXPECT_NEAR(dx, s_of_stride[k], 1e-12);
        else
          EXPECT_TRUE(placed.contacts[static_cast<std::size_t>(j)].position.isApprox(
              before.contacts[static_cast<std::size_t>(j)].position));
      }
    }
  c.include_start = false;
  EXPECT_EQ(crawlStances(c).size(), 24u);
  EXPECT_EQ(crawlStances(c, 1000, 5).size(), 5u);
  expectError([&] { crawlStances(c, 10); }, {"the crawl", "step_length 0.1"});
}

TEST(ScenarioFile, ReadsEveryField) {
  TempDir tmp;
  const std::string path = tmp.write("s.yaml", R"(name: test walk
description: two generators and a stance
robot: talos
start: {posture: half_sitting, base_position: [0.1, 0, 1.0], base_quaternion: [0, 0, 0, 1]}
environment:
  - {name: floor, type: halfspace}
stances:
  - - {frame: left_sole_link, type: surface, position: [0, 0.1, 0], friction: 0.8, half_size: [0.1, 0.05]}
    - {frame: right_sole_link, type: surface, position: [0, -0.1, 0], friction: 0.8, half_size: [0.1, 0.05]}
  - walk:
      left: {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      right: {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, 0.05]}
      path: [[0, 0, 0], [0.4, 0, 0]]
      step_length: 0.2
      step_width: 0.2
      first: right
      include_start: false
parameters: {timeout: 1.5, seed: 3, reset_every: 5}
seed: 7
repetitions: 4
)");
  const Scenario s = readScenarioFile(path);
  EXPECT_EQ(s.name, "test walk");
  EXPECT_EQ(s.description, "two generators and a stance");
  EXPECT_EQ(s.start_posture, "half_sitting");
  ASSERT_TRUE(s.start_base_position.has_value());
  EXPECT_EQ(s.obstacles.size(), 1u);
  // 1 explicit + right 0.2, left 0.4, right 0.4 → 6
  ASSERT_EQ(s.stances.size(), 7u);
  EXPECT_EQ(s.stance_keys[0], "stances[0]");
  EXPECT_EQ(s.stance_keys[1], "stances[1].walk");
  EXPECT_EQ(s.stance_contact_lines[0].size(), 2u);
  EXPECT_EQ(s.stance_contact_lines[0][0], 8);
  EXPECT_EQ(s.stances[1].contacts[0].frame, "left_sole_link");  // right swings first
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.parameters.seed, 7u);
  EXPECT_EQ(s.repetitions, 4);
  EXPECT_DOUBLE_EQ(s.parameters.timeout, 1.5);
  EXPECT_EQ(s.parameters.reset_every, 5);
  const Robot& robot = test::talos();
  const Eigen::VectorXd q = scenarioStart(s, robot);
  EXPECT_TRUE(q.head<3>().isApprox(Eigen::Vector3d(0.1, 0, 1.0)));
  EXPECT_NO_THROW(validateScenarioStances(s, robot));
  EXPECT_EQ(scenarioEnvironment(s).size(), 1);
}

TEST(ScenarioFile, DefaultsAndStemName) {
  TempDir tmp;
  const Scenario s = readScenarioFile(tmp.write("corridor_x.yaml", scenarioText(kOneStance)));
  EXPECT_EQ(s.name, "corridor_x");
  EXPECT_EQ(s.repetitions, 1);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.stances.size(), 1u);
  EXPECT_EQ(scenarioStart(s, test::centauro()).size(), test::centauro().nq());
}

TEST(ScenarioFile, ShippedScenariosLoad) {
  const std::string dir = test::sourceDir() + "/scenarios";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = readScenarioFile(e.path().string());
    const Robot robot(s.robot);
    EXPECT_EQ(scenarioStart(s, robot).size(), robot.nq());
    EXPECT_NO_THROW(validateScenarioStances(s, robot));
    EXPECT_NO_THROW(scenarioEnvironment(s));
    EXPECT_FALSE(s.description.empty()) << "say how the stances are known to be feasible";
    for (std::size_t i = 1; i < s.stances.size(); ++i)
      EXPECT_LE(contactDifference(s.stances[i - 1], s.stances[i]), 1)
          << "stances " << i - 1 << " and " << i << " are not connected (§4)";
    ++n;
  }
  EXPECT_GT(n, 0);
}

struct Malformed {
  const char* what;
  std::string text;
  std::vector<std::string> parts;
};

TEST(ScenarioFile, MalformedFilesNameFileLineAndKey) {
  const std::vector<Malformed> cases = {
      {"unknown key",
       scenarioText(kOneStance, "colour: red\n"),
       {":3:", "key 'colour'", "unknown"}},
      {"missing robot", "start: homing\nstances:\n" + kOneStance, {"key 'robot'", "missing"}},
      {"unknown robot", "robot: r2d2\nstart: x\nstances:\n" + kOneStance, {":1:", "key 'robot'"}},
      {"missing start", "robot: centauro\nstances:\n" + kOneStance, {"key 'start'", "missing"}},
      {"missing stances", "robot: centauro\nstart: homing_balanced\n", {"key 'stances'"}},
      {"wrong type",
       scenarioText(kOneStance, "repetitions: many\n"),
       {":3:", "key 'repetitions'", "integer"}},
      {"zero repetitions", scenarioText(kOneStance, "repetitions: 0\n"), {"key 'repetitions'"}},
      {"bad quaternion",
       scenarioText("  - - {frame: contact_1, type: point, position: [0, 0, 0], quaternion: [0, 0, "
                    "0, 2], friction: 0.7}\n"),
       {":4:", "key 'stances[0][0].quaternion'", "norm"}},
      {"bad base quaternion",
       "robot: centauro\nstart: {posture: homing, base_quaternion: [1, 1, 0, 0]}\nstances:\n" +
           kOneStance,
       {":2:", "key 'start.base_quaternion'"}},
      {"unknown generator",
       scenarioText("  - {fly: {path: [[0, 0, 0], [1, 0, 0]]}}\n"),
       {":4:", "key 'stances[0].fly'", "unknown"}},
      {"walk with one waypoint",
       scenarioText("  - walk:\n      left: {frame: a, type: point, friction: 0.5}\n      right: "
                    "{frame: b, type: point, friction: 0.5}\n      path: [[0, 0, 0]]\n      "
                    "step_length: 0.2\n      step_width: 0.2\n"),
       {":7:", "key 'stances[0].walk.path'", "two waypoints"}},
      {"walk step_length",
       scenarioText("  - walk:\n      left: {frame: a, type: point, friction: "
                    "0.5}\n      right: {frame: b, type: point, friction: "
                    "0.5}\n      path: [[0, 0, 0], [1, 0, 0]]\n      "
                    "step_length: -1\n      step_width: 0.2\n"),
       {":8:", "key 'stances[0].walk.step_length'", "> 0"}},
      {"position in a template",
       scenarioText("  - roll:\n      contacts: [{frame: a, type: point, friction: 0.5}]\n      "
                    "path: [[0, 0, 0], [1, 0, 0]]\n      step_length: 0.2\n"),
       {":5:", "key 'stances[0].roll.contacts[0].position'", "missing"}},
      {"missing cloud",
       scenarioText(kOneStance,
                    "environment:\n  - {name: scan, type: point_cloud, "
                    "file: nowhere.ply, resolution: 0.02}\n"),
       {":4:", "key 'environment[0].file'", "not found"}},
      {"empty stance", scenarioText("  - []\n"), {":4:", "key 'stances[0]'", "at least one"}},
  };
  TempDir tmp;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string path = tmp.write("bad.yaml", c.text);
    try {
      readScenarioFile(path);
      ADD_FAILURE() << "no error for: " << c.what;
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      for (const auto& p : c.parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
    }
  }
}

TEST(ScenarioFile, ErrorsAgainstTheRobotNameTheStance) {
  TempDir tmp;
  const std::string path = tmp.write(
      "s.yaml",
      scenarioText("  - roll:\n      contacts:\n        - {frame: contact_1, type: point, "
                   "position: [0, 0, 0], friction: 0.7}\n        - {frame: wheel_9, "
                   "type: point, position: [0, 0, 0], friction: 0.7}\n      path: [[0, "
                   "0, 0], [1, 0, 0]]\n      step_length: 0.5\n"));
  const Scenario s = readScenarioFile(path);
  expectError([&] { validateScenarioStances(s, test::centauro()); },
              {path + ":7:", "key 'stances[0].roll' (stance 0)", "wheel_9"});
  const std::string bad_start =
      tmp.write("t.yaml", "robot: centauro\nstart: crouching\nstances:\n" + kOneStance);
  const Scenario t = readScenarioFile(bad_start);
  expectError([&] { scenarioStart(t, test::centauro()); },
              {bad_start + ":2:", "key 'start'", "crouching"});
  const std::string short_q =
      tmp.write("u.yaml", "robot: centauro\nstart: [0, 0, 1]\nstances:\n" + kOneStance);
  const Scenario u = readScenarioFile(short_q);
  expectError([&] { scenarioStart(u, test::centauro()); }, {short_q + ":2:", "key 'start'"});
}

TEST(ScenarioFile, UnreadablePointCloudNamesFileAndObstacle) {
  TempDir tmp;
  tmp.write("scan.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n");
  const std::string path =
      tmp.write("s.yaml", scenarioText(kOneStance,
                                       "environment:\n  - {name: scan, type: point_cloud, file: "
                                       "scan.ply, resolution: 0.02}\n"));
  const Scenario s = readScenarioFile(path);
  expectError([&] { scenarioEnvironment(s); }, {path, "obstacle 'scan'", "scan.ply"});
}

}  // namespace
}  // namespace nspg
