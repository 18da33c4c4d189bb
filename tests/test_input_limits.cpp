// Hostile input: the rules of core/input_limits.hpp, applied by the problem and scenario readers
// (every number finite and in range, integers within their type), a key given twice, an empty
// stance, and the bounded expansion of the walk / roll generators (a maximum of stances, found
// before any is made, and a reader that keeps only the first K). Every input is written by
// the test; every error names the file, the line and the key.

#include <chrono>
#include <climits>
#include <cmath>
#include <limits>

#include "alloc_counter.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/io/scenario.hpp"
#include "nspg/stance/stance_patterns.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::expectError;
using test::TempDir;

// ---------------------------------------------------------------------------------------
// The rules themselves (what the CLI applies to its options)

TEST(InputLimits, RealNumbers) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(limits::checkFinite(-3.5, "x"), -3.5);
  expectError([&] { limits::checkFinite(inf, "--dt"); }, {"--dt", "finite"});
  expectError([&] { limits::checkFinite(nan, "--dt"); }, {"--dt", "finite"});
  EXPECT_EQ(limits::checkLength(-1e4, "p"), -1e4);
  EXPECT_EQ(limits::checkLength(1e4, "p"), 1e4);
  expectError([] { limits::checkLength(1e308, "key 'p'"); }, {"key 'p'", "1e+308", "10000"});
  expectError([] { limits::checkLength(-10000.5, "p"); }, {"p: ", "beyond"});
  EXPECT_EQ(limits::checkPositiveLength(0.02, "r"), 0.02);
  expectError([] { limits::checkPositiveLength(0, "r"); }, {"r: ", "> 0"});
  expectError([] { limits::checkPositiveLength(1e200, "size"); }, {"size", "beyond"});
  EXPECT_EQ(limits::checkNonNegativeLength(0, "w"), 0);
  expectError([] { limits::checkNonNegativeLength(-1e-3, "w"); }, {"w", ">= 0"});
  expectError([] { limits::checkPositive(0, "dt"); }, {"dt", "> 0"});
  EXPECT_EQ(limits::checkFriction(10, "mu"), 10);
  EXPECT_EQ(limits::checkFriction(1e-3, "mu"), 1e-3);
  expectError([] { limits::checkFriction(0, "mu"); }, {"mu", "> 0 and <= 10"});
  expectError([] { limits::checkFriction(10.5, "mu"); }, {"mu", "10.5"});
  expectError([&] { limits::checkFriction(nan, "mu"); }, {"mu", "finite"});
}

TEST(InputLimits, TimeoutAndIterationBudget) {
  EXPECT_EQ(limits::checkTimeout(0, "--timeout"), 0);
  EXPECT_EQ(limits::checkTimeout(2.5, "--timeout"), 2.5);
  expectError([] { limits::checkTimeout(-1, "--timeout"); }, {"--timeout", ">= 0", "-1"});
  expectError([] { limits::checkTimeout(std::numeric_limits<double>::infinity(), "T"); },
              {"T", "finite"});
  EXPECT_EQ(limits::checkIterationBudget(-1, "n"), -1);
  EXPECT_EQ(limits::checkIterationBudget(0, "n"), 0);
  EXPECT_EQ(limits::checkIterationBudget(LONG_MAX, "n"), LONG_MAX);
  expectError([] { limits::checkIterationBudget(-5, "--max-iterations"); },
              {"--max-iterations", ">= -1", "-5"});
  EXPECT_TRUE(limits::budgetWarning(0, -1).has_value());
  EXPECT_FALSE(limits::budgetWarning(0, 30).has_value());
  EXPECT_FALSE(limits::budgetWarning(0.5, -1).has_value());
}

TEST(InputLimits, Integers) {
  EXPECT_EQ(limits::parseInteger("42", 1, INT_MAX, "n"), 42);
  EXPECT_EQ(limits::parseInteger("-9223372036854775808", LLONG_MIN, LLONG_MAX, "n"), LLONG_MIN);
  EXPECT_EQ(limits::parseInteger("+7", 0, 9, "n"), 7);
  expectError([] { limits::parseInteger("3000000000", 1, INT_MAX, "key 'repetitions'"); },
              {"key 'repetitions'", "3000000000", "out of range", "2147483647"});
  expectError([] { limits::parseInteger("99999999999999999999", LLONG_MIN, LLONG_MAX, "n"); },
              {"99999999999999999999", "out of range"});
  expectError([] { limits::parseInteger("0", 1, 10, "n"); }, {"out of range [1, 10]"});
  for (const char* bad : {"", "-", "1.5", "1e3", "ten", "0x10", " 1"})
    expectError([&] { limits::parseInteger(bad, 0, 100, "n"); }, {"is not an integer"});
  EXPECT_EQ(limits::parseUnsigned("18446744073709551615", UINT64_MAX, "seed"), UINT64_MAX);
  EXPECT_EQ(limits::parseUnsigned("-0", UINT64_MAX, "seed"), 0u);
  expectError([] { limits::parseUnsigned("99999999999999999999", UINT64_MAX, "--seed"); },
              {"--seed", "99999999999999999999", "out of range"});
  expectError([] { limits::parseUnsigned("-1", UINT64_MAX, "seed"); }, {"seed", ">= 0"});
  EXPECT_EQ(limits::checkRange(5, 1, 5, "k"), 5);
  expectError([] { limits::checkRange(6, 1, 5, "--limit"); }, {"--limit", "6", "[1, 5]"});
  EXPECT_NO_THROW(limits::checkStanceCount(100000, 100000, "s"));
  expectError([] { limits::checkStanceCount(100001, 100000, "key 'stances'"); },
              {"key 'stances'", "100001 stances", "maximum 100000"});
}

// ---------------------------------------------------------------------------------------
// Problem files

const std::string kProblem = R"(robot: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
environment:
  - {name: wall, type: box, position: [1.0, 0.45, 0.9], size: [4.0, 0.2, 1.8]}
parameters:
  timeout: 0.5
  max_iterations: -1
  seed: 3
)";

/// kProblem with `from` replaced by `to` (which must occur).
std::string problemWith(const std::string& from, const std::string& to) {
  std::string t = kProblem;
  const auto at = t.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the problem");
  return t.replace(at, from.size(), to);
}

struct Case {
  const char* what;
  std::string text;
  std::vector<std::string> parts;  ///< besides the file's path
};

void expectFileErrors(const std::vector<Case>& cases,
                      const std::function<void(const std::string&)>& read) {
  TempDir tmp;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string path = tmp.write("bad.yaml", c.text);
    try {
      read(path);
      ADD_FAILURE() << "no error for: " << c.what;
    } catch (const Error& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
      for (const auto& p : c.parts) EXPECT_NE(msg.find(p), std::string::npos) << p << "\n" << msg;
    }
  }
}

TEST(ProblemFileLimits, ValidFileLoadsWithoutWarnings) {
  TempDir tmp;
  const ProblemFile p = readProblemFile(tmp.write("p.yaml", kProblem));
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_EQ(p.parameters.seed, 3u);
  EXPECT_EQ(p.parameters.max_iterations, -1);
}

TEST(ProblemFileLimits, NumbersOutOfRangeNameFileLineAndKey) {
  const std::vector<Case> cases = {
      {"timeout -1 (was: none)",
       problemWith("timeout: 0.5", "timeout: -1"),
       {":9:", "key 'parameters.timeout'", ">= 0"}},
      {"timeout inf",
       problemWith("timeout: 0.5", "timeout: .inf"),
       {":9:", "key 'parameters.timeout'", "finite"}},
      {"max_iterations -5 (was: none)",
       problemWith("max_iterations: -1", "max_iterations: -5"),
       {":10:", "key 'parameters.max_iterations'", ">= -1", "-5"}},
      {"max_iterations beyond long",
       problemWith("max_iterations: -1", "max_iterations: 99999999999999999999"),
       {":10:", "key 'parameters.max_iterations'", "out of range"}},
      {"seed beyond uint64",
       problemWith("seed: 3", "seed: 99999999999999999999"),
       {":11:", "key 'parameters.seed'", "99999999999999999999", "out of range"}},
      {"negative seed",
       problemWith("seed: 3", "seed: -2"),
       {":11:", "key 'parameters.seed'", ">= 0"}},
      {"reset_every beyond int",
       problemWith("seed: 3", "reset_every: 3000000000"),
       {":11:", "key 'parameters.reset_every'", "out of range"}},
      {"ik_max_iterations not an integer",
       problemWith("seed: 3", "ik_max_iterations: 2.5"),
       {":11:", "key 'parameters.ik_max_iterations'", "not an integer"}},
      {"contact at 1e308",
       problemWith("[0.488, 0.366, 0.0]", "[1e308, 0.366, 0.0]"),
       {":4:", "key 'stance[0].position[0]'", "beyond"}},
      {"contact beyond a double",
       problemWith("[0.488, 0.366, 0.0]", "[0.488, 1e400, 0.0]"),
       {":4:", "key 'stance[0].position[1]'", "range of a double"}},
      {"contact at 10 km",
       problemWith("[0.467, -0.354, 0.0]", "[0.467, -10000.1, 0.0]"),
       {":5:", "key 'stance[1].position[1]'", "10000"}},
      {"base position at 1e308",
       problemWith("q: homing_balanced", "q: [1e308, 0, 0, 0, 0, 0, 1]"),
       {":2:", "key 'q[0]'", "beyond"}},
      {"friction 11",
       problemWith("friction: 0.7}", "friction: 11}"),
       {":4:", "key 'stance[0].friction'", "<= 10"}},
      {"friction nan",
       problemWith("friction: 0.7}", "friction: .nan}"),
       {":4:", "key 'stance[0].friction'", "finite"}},
      {"box of size 1e200",
       problemWith("size: [4.0, 0.2, 1.8]", "size: [4.0, 1e200, 1.8]"),
       {":7:", "key 'environment[0].size[1]'", "beyond"}},
      {"box far away",
       problemWith("position: [1.0, 0.45, 0.9]", "position: [1.0, 0.45, -2e4]"),
       {":7:", "key 'environment[0].position[2]'", "beyond"}},
      {"a contact's type twice",
       problemWith("position: [0.488, 0.366, 0.0], friction: 0.7}",
                   "position: [0.488, 0.366, 0.0], friction: 0.7, type: surface}"),
       {":4:", "duplicate key", "line 4"}},
  };
  expectFileErrors(cases, [](const std::string& p) { readProblemFile(p); });
}

TEST(ProblemFileLimits, SurfaceHalfSizeAndPointCloudResolutionAreLengths) {
  TempDir tmp;
  const std::string surface =
      problemWith("{frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}",
                  "{frame: contact_1, type: surface, position: [0.488, 0.366, 0.0], friction: 0.7, "
                  "half_size: [0.1, 2e4]}");
  const std::string path = tmp.write("s.yaml", surface);
  expectError([&] { readProblemFile(path); },
              {path + ":4:", "key 'stance[0].half_size[1]'", "beyond"});
  tmp.write("c.xyz", "0 0 0\n");
  const std::string cloud = tmp.write(
      "c.yaml", problemWith("size: [4.0, 0.2, 1.8]}",
                            "size: [4.0, 0.2, 1.8]}\n  - {name: scan, type: point_cloud, file: "
                            "c.xyz, resolution: 1e5}"));
  expectError([&] { readProblemFile(cloud); },
              {cloud + ":8:", "key 'environment[1].resolution'", "beyond"});
}

TEST(ProblemFileLimits, TimeoutZeroWithoutBudgetIsAWarning) {
  TempDir tmp;
  const std::string path = tmp.write("p.yaml", problemWith("timeout: 0.5", "timeout: 0"));
  const ProblemFile p = readProblemFile(path);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find(path + ":9: key 'parameters.timeout'"), std::string::npos)
      << p.warnings[0];
  EXPECT_NE(p.warnings[0].find("never ends"), std::string::npos);
  EXPECT_EQ(p.parameters.timeout, 0);
  const ProblemFile q =
      readProblemFile(tmp.write("q.yaml", problemWith("timeout: 0.5\n  max_iterations: -1",
                                                      "timeout: 0\n  max_iterations: 30")));
  EXPECT_TRUE(q.warnings.empty());
  EXPECT_EQ(q.parameters.max_iterations, 30);
}

TEST(ProblemFileLimits, DuplicateKeysNameBothLines) {
  const std::vector<Case> cases = {
      {"robot twice (yaml-cpp kept the first)",
       "robot: talos\n" + kProblem,
       {":2:", "key 'robot'", "duplicate key", "first given at line 1"}},
      {"a contact's key twice",
       problemWith("friction: 0.7}", "friction: 0.7, frame: contact_3}"),
       {":4:", "key 'stance[0].frame'", "duplicate key", "line 4"}},
      {"a parameter twice",
       problemWith("seed: 3", "seed: 3\n  timeout: 2"),
       {":12:", "key 'parameters.timeout'", "duplicate key", "first given at line 9"}},
      {"an obstacle's key twice",
       problemWith("size: [4.0, 0.2, 1.8]}", "size: [4.0, 0.2, 1.8], name: other}"),
       {":7:", "key 'environment[0].name'", "duplicate key"}},
      {"a robot mapping's key twice",
       problemWith("robot: centauro", "robot:\n  urdf: a.urdf\n  urdf: b.urdf"),
       {":3:", "key 'robot.urdf'", "duplicate key", "first given at line 2"}},
  };
  expectFileErrors(cases, [](const std::string& p) { readProblemFile(p); });
}

TEST(ProblemFileLimits, EmptyStanceIsAnError) {
  const std::vector<Case> cases = {
      {"stance: []",
       "robot: centauro\nq: homing_balanced\nstance: []\n",
       {":3:", "key 'stance'", "at least one contact"}},
      {"stance: (null)", "robot: centauro\nq: homing_balanced\nstance:\n", {"key 'stance'"}},
  };
  expectFileErrors(cases, [](const std::string& p) { readProblemFile(p); });
}

// ---------------------------------------------------------------------------------------
// Scenario files

std::string scenario(const std::string& stances, const std::string& extra = "") {
  return "robot: talos\nstart: half_sitting\n" + extra + "stances:\n" + stances;
}

/// A walk generator entry of `stances` (starting on line 4 of `scenario()` with no extra).
std::string walk(const std::string& path, const std::string& step_length) {
  return "  - walk:\n"
         "      left: {frame: left_sole_link, type: surface, friction: 0.8, half_size: [0.1, "
         "0.05]}\n"
         "      right: {frame: right_sole_link, type: surface, friction: 0.8, half_size: [0.1, "
         "0.05]}\n"
         "      path: " +
         path + "\n      step_length: " + step_length + "\n      step_width: 0.2\n";
}

std::string roll(const std::string& path, const std::string& step_length) {
  return "  - roll:\n      contacts:\n"
         "        - {frame: contact_1, type: point, position: [0.35, 0.35, 0.0], friction: 0.7}\n"
         "      path: " +
         path + "\n      step_length: " + step_length + "\n";
}

const std::string kStance =
    "  - - {frame: left_sole_link, type: surface, position: [0, 0.1, 0], friction: 0.8, "
    "half_size: [0.1, 0.05]}\n";

TEST(ScenarioFileLimits, NumbersOutOfRangeNameFileLineAndKey) {
  const std::vector<Case> cases = {
      {"repetitions beyond int",
       scenario(kStance, "repetitions: 99999999999\n"),
       {":3:", "key 'repetitions'", "out of range"}},
      {"seed beyond uint64",
       scenario(kStance, "seed: 99999999999999999999\n"),
       {":3:", "key 'seed'", "out of range"}},
      {"timeout -1",
       scenario(kStance, "parameters: {timeout: -1}\n"),
       {":3:", "key 'parameters.timeout'", ">= 0"}},
      {"max_iterations -5",
       scenario(kStance, "parameters: {max_iterations: -5}\n"),
       {":3:", "key 'parameters.max_iterations'", ">= -1"}},
      {"base position at 1e308",
       "robot: talos\nstart: {posture: half_sitting, base_position: [0, 1e308, 1]}\nstances:\n" +
           kStance,
       {":2:", "key 'start.base_position[1]'", "beyond"}},
      {"start q at 1e308",
       "robot: talos\nstart: [1e308, 0, 1]\nstances:\n" + kStance,
       {":2:", "key 'start[0]'", "beyond"}},
      {"waypoint at 1e12 m",
       scenario(walk("[[0, 0, 0], [1e12, 0, 0]]", "0.2")),
       {":7:", "key 'stances[0].walk.path[1][0]'", "beyond"}},
      {"a path longer than 10 km",
       scenario(roll("[[-9000, 0, 0], [9000, 0, 0]]", "0.2")),
       {":7:", "key 'stances[0].roll.path'", "path's length", "beyond"}},
      {"step_length 1 km beyond",
       scenario(roll("[[0, 0, 0], [1, 0, 0]]", "2e4")),
       {":8:", "key 'stances[0].roll.step_length'", "beyond"}},
      {"a contact of a stance at 1e308",
       scenario("  - - {frame: left_sole_link, type: surface, position: [1e308, 0.1, 0], "
                "friction: 0.8, half_size: [0.1, 0.05]}\n"),
       {":4:", "key 'stances[0][0].position[0]'", "beyond"}},
      {"friction 100 in a template",
       scenario("  - roll:\n      contacts:\n        - {frame: contact_1, type: point, "
                "position: [0, 0, 0], friction: 100}\n      path: [[0, 0, 0], [1, 0, 0]]\n"
                "      step_length: 0.2\n"),
       {":6:", "key 'stances[0].roll.contacts[0].friction'", "<= 10"}},
  };
  expectFileErrors(cases, [](const std::string& p) { readScenarioFile(p); });
}

TEST(ScenarioFileLimits, DuplicateKeysAtEveryLevel) {
  const std::vector<Case> cases = {
      {"robot twice",
       "robot: talos\nrobot: centauro\nstart: half_sitting\nstances:\n" + kStance,
       {":2:", "key 'robot'", "duplicate key", "first given at line 1"}},
      {"stances twice",
       scenario(kStance) + "stances:\n" + kStance,
       {":5:", "key 'stances'", "duplicate key", "first given at line 3"}},
      {"start mapping",
       "robot: talos\nstart: {posture: half_sitting, posture: x}\nstances:\n" + kStance,
       {":2:", "key 'start.posture'", "duplicate key"}},
      {"a generator twice in one entry",
       scenario("  - {roll: {}, roll: {}}\n"),
       {":4:", "key 'stances[0].roll'", "duplicate key"}},
      {"a walk's key",
       scenario(walk("[[0, 0, 0], [1, 0, 0]]", "0.2\n      step_length: 0.3")),
       {":9:", "key 'stances[0].walk.step_length'", "duplicate key", "first given at line 8"}},
      {"a template's key",
       scenario("  - roll:\n      contacts:\n        - {frame: contact_1, frame: contact_2, "
                "type: point, position: [0, 0, 0], friction: 0.7}\n      path: [[0, 0, 0], "
                "[1, 0, 0]]\n      step_length: 0.2\n"),
       {":6:", "key 'stances[0].roll.contacts[0].frame'", "duplicate key"}},
      {"parameters",
       scenario(kStance, "parameters:\n  dt: 0.01\n  dt: 0.02\n"),
       {":5:", "key 'parameters.dt'", "duplicate key", "first given at line 4"}},
      {"an obstacle",
       scenario(kStance, "environment:\n  - {name: floor, type: halfspace, type: box}\n"),
       {":4:", "key 'environment[0].type'", "duplicate key"}},
  };
  expectFileErrors(cases, [](const std::string& p) { readScenarioFile(p); });
}

TEST(ScenarioFileLimits, TimeoutZeroWithoutBudgetIsAWarning) {
  TempDir tmp;
  const std::string path =
      tmp.write("s.yaml", scenario(kStance, "parameters:\n  dt: 0.01\n  timeout: 0\n"));
  const Scenario s = readScenarioFile(path);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find(path + ":5: key 'parameters.timeout'"), std::string::npos)
      << s.warnings[0];
  EXPECT_TRUE(readScenarioFile(tmp.write("t.yaml", scenario(kStance))).warnings.empty());
  EXPECT_TRUE(readScenarioFile(tmp.write("u.yaml", scenario(kStance,
                                                            "parameters: {timeout: 0, "
                                                            "max_iterations: 0}\n")))
                  .warnings.empty());
}

TEST(ScenarioFileLimits, SeedTakesTheWholeUint64Range) {
  TempDir tmp;
  const Scenario s =
      readScenarioFile(tmp.write("s.yaml", scenario(kStance, "seed: 18446744073709551615\n")));
  EXPECT_EQ(s.seed, UINT64_MAX);
  EXPECT_EQ(s.parameters.seed, UINT64_MAX);
}

/// Seconds `f` takes.
double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(ScenarioFileLimits, HugeExpansionsFailFastNamingKeyAndCount) {
  TempDir tmp;
  const std::string tiny_walk =
      tmp.write("w.yaml", scenario(walk("[[0, 0, 0], [1, 0, 0]]", "1e-9")));
  const std::string tiny_roll =
      tmp.write("r.yaml", scenario(roll("[[0, 0, 0], [1, 0, 0]]", "1e-9")));
  // within the bound of 1e4 m, but 10^13 steps
  const std::string long_walk =
      tmp.write("l.yaml", scenario(walk("[[0, 0, 0], [9999, 0, 0]]", "1e-9")));
  for (const auto& [path, parts] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {tiny_walk,
            {":4:", "key 'stances[0].walk'", "step_length 1e-09",
             "stances, more than the maximum 100000"}},
           {tiny_roll,
            {"key 'stances[0].roll'", "step_length 1e-09",
             "stances, more than the maximum 100000"}},
           {long_walk,
            {"key 'stances[0].walk'", "path of 9999 m", "stances, more than the maximum 100000"}},
       }) {
    SCOPED_TRACE(path);
    const double t = seconds([&] {
      try {
        readScenarioFile(path);
        ADD_FAILURE() << "no error";
      } catch (const Error& e) {
        const std::string msg = e.what();
        EXPECT_EQ(msg.rfind(path, 0), 0u) << msg;
        for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << p << "\n" << msg;
      }
    });
    // The count comes before the stances (each case takes a few ms; 10^13 stances would take
    // hours): a bound at > 100x the measured time, which load can't break.
    EXPECT_LT(t, test::kSanitized ? 10.0 : 2.0) << "the count must come before the stances";
  }
}

TEST(ScenarioFileLimits, MaximumOfStancesCanBeRaised) {
  TempDir tmp;
  // 1 m in steps of 1 mm: 2 × 1001 + 1 = 2003 stances
  const std::string path = tmp.write("w.yaml", scenario(walk("[[0, 0, 0], [1, 0, 0]]", "0.001")));
  EXPECT_EQ(readScenarioFile(path).stances.size(), 2003u);
  ScenarioReadOptions o;
  o.max_stances = 2002;
  expectError([&] { readScenarioFile(path, o); },
              {path + ":4:", "key 'stances[0].walk'", "2003 stances", "maximum 2002"});
  o.max_stances = 2003;
  EXPECT_EQ(readScenarioFile(path, o).stances.size(), 2003u);
  // several entries: the total counts
  const std::string two =
      tmp.write("t.yaml", scenario(walk("[[0, 0, 0], [1, 0, 0]]", "0.001") + kStance));
  expectError([&] { readScenarioFile(two, o); },
              {two + ":10:", "key 'stances' up to stances[1]", "2004 stances", "maximum 2003"});
}

TEST(ScenarioFileLimits, ExplicitListLongerThanTheMaximum) {
  TempDir tmp;
  std::string stances;
  for (int i = 0; i < 5; ++i) stances += kStance;
  const std::string path = tmp.write("s.yaml", scenario(stances));
  EXPECT_EQ(readScenarioFile(path).stances.size(), 5u);
  ScenarioReadOptions o;
  o.max_stances = 4;
  expectError([&] { readScenarioFile(path, o); },
              {path + ":4:", "key 'stances'", "5 entries", "maximum 4"});
}

TEST(ScenarioFileLimits, StanceLimitKeepsOnlyTheFirstK) {
  TempDir tmp;
  // a walk of 2 × 10^5 + 3 stances (within a raised maximum), then an entry that is broken:
  // with a limit of 10 only the first 10 stances are made, and the rest is not read
  const std::string path = tmp.write(
      "s.yaml", scenario(walk("[[0, 0, 0], [10, 0, 0]]", "1e-4") + "  - {not: a stance}\n"));
  ScenarioReadOptions o;
  o.max_stances = 1000000;
  o.stance_limit = 10;
  g_allocations = 0;
  g_counting = true;
  const Scenario s = readScenarioFile(path, o);
  g_counting = false;
  ASSERT_EQ(s.stances.size(), 10u);
  EXPECT_EQ(s.stance_keys.size(), 10u);
  EXPECT_EQ(s.stance_contact_lines.size(), 10u);
  EXPECT_TRUE(s.stances_truncated);
  if (kAllocationCounting) {  // (not under AddressSanitizer)
    EXPECT_LT(g_allocations.load(), 20000) << "memory must follow K, not the 200003 stances";
  }
  // the same first stances as the whole walk
  WalkPattern w;
  w.left.frame = "left_sole_link";
  w.right.frame = "right_sole_link";
  w.path = {{0, 0, 0}, {10, 0, 0}};
  w.step_length = 1e-4;
  const auto first = walkStances(w, 1000000, 10);
  ASSERT_EQ(first.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    ASSERT_EQ(s.stances[i].size(), first[i].size()) << i;
    for (int c = 0; c < first[i].size(); ++c)
      EXPECT_TRUE(s.stances[i].contacts[c].position.isApprox(first[i].contacts[c].position));
  }
  // without the limit: the broken entry is read
  o.stance_limit = 0;
  expectError([&] { readScenarioFile(path, o); }, {path + ":10:", "key 'stances[1].not'"});
  // a limit beyond the stances keeps them all, not truncated
  o.stance_limit = 3;
  const std::string small = tmp.write("t.yaml", scenario(kStance + kStance));
  EXPECT_EQ(readScenarioFile(small, o).stances.size(), 2u);
  EXPECT_FALSE(readScenarioFile(small, o).stances_truncated);
  o.stance_limit = 1;
  EXPECT_EQ(readScenarioFile(small, o).stances.size(), 1u);
  EXPECT_TRUE(readScenarioFile(small, o).stances_truncated);
}

// ---------------------------------------------------------------------------------------
// The generators' counts

TEST(StancePatternCounts, MatchTheStancesMade) {
  Contact c;
  c.frame = "a";
  WalkPattern w;
  w.left = c;
  w.right = c;
  w.right.frame = "b";
  RollPattern r;
  r.contacts = {c};
  for (const double L : {0.001, 0.3, 1.0, 1.2, 2.5, 7.77})
    for (const double step : {0.001, 0.1, 0.2, 0.25, 0.3, 0.7, 1.0, 3.0})
      for (const bool start : {true, false}) {
        SCOPED_TRACE(std::to_string(L) + " / " + std::to_string(step));
        w.path = r.path = {{0, 0, 0}, {L, 0, 0}};
        w.step_length = r.step_length = step;
        w.include_start = r.include_start = start;
        EXPECT_EQ(walkStanceCount(w), walkStances(w, SIZE_MAX).size());
        EXPECT_EQ(rollStanceCount(r), rollStances(r, SIZE_MAX).size());
        EXPECT_EQ(walkStances(w, SIZE_MAX, 3).size(), std::min<std::size_t>(3, walkStanceCount(w)));
        EXPECT_EQ(rollStances(r, SIZE_MAX, 2).size(), std::min<std::size_t>(2, rollStanceCount(r)));
      }
  w.path = r.path = {{0, 0, 0}, {1, 0, 0}};
  w.step_length = r.step_length = 1e-300;
  EXPECT_EQ(walkStanceCount(w), SIZE_MAX);  // saturated
  EXPECT_GT(rollStanceCount(r), std::size_t{1} << 60);
  expectError([&] { walkStances(w); }, {"the walk", "more than the maximum 100000"});
  expectError([&] { rollStances(r); }, {"the roll", "more than the maximum 100000"});
  w.step_length = 0.001;
  w.include_start = true;
  expectError([&] { walkStances(w, 100); }, {"2003 stances", "maximum 100"});
}

TEST(StancePatternCounts, ManyWaypointsStayFast) {
  // 200,000 waypoints 1 cm apart and 40,000 stances: the path frame is a binary search, not
  // a walk along the waypoints for each stance
  RollPattern r;
  Contact c;
  c.frame = "a";
  r.contacts = {c};
  for (int i = 0; i < 200000; ++i) r.path.emplace_back(0.01 * i, i % 2 ? 0.001 : 0.0, 0.0);
  r.step_length = 0.05;
  std::vector<Stance> stances;
  const double t = seconds([&] { stances = rollStances(r); });
  EXPECT_EQ(stances.size(), rollStanceCount(r));
  EXPECT_GT(stances.size(), 39000u);
  // Linear in the path (the whole test takes ~70 ms in Release): > 25x, a safety net.
  EXPECT_LT(t, test::kSanitized ? 10.0 : 2.0);
  EXPECT_NEAR(stances.back().contacts[0].position.x(), 0.01 * 199999, 1e-9);
}

}  // namespace
}  // namespace nspg
