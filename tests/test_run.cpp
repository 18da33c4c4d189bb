// `nspg run` as a user runs it: every shipped scenario runs and its result.json validates
// against docs/result.schema.json and re-checks feasible from its own content alone; failing
// and interrupted runs; bad scenarios.

#include <csignal>
#include <nlohmann/json.hpp>

#include "nspg/generator/posture_check.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/io/scenario.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::runCli;
using test::TempDir;
using Json = nlohmann::json;

std::string scenarios() { return test::sourceDir() + "/scenarios"; }

using test::validate;

Eigen::VectorXd vec(const Json& a) {
  Eigen::VectorXd v(static_cast<int>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i) v[static_cast<int>(i)] = a[i].get<double>();
  return v;
}

Eigen::Isometry3d pose(const Json& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = vec(p["position"]);
  const Eigen::VectorXd q = vec(p["quaternion"]);
  T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  return T;
}

Stance stanceFrom(const Json& a) {
  Stance s;
  for (const auto& j : a) {
    Contact c;
    c.frame = j["frame"];
    c.type = j["type"] == "point" ? ContactType::Point : ContactType::Surface;
    c.position = vec(j["position"]);
    const Eigen::VectorXd q = vec(j["quaternion"]);
    c.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]);
    c.friction = j["friction"];
    c.half_size = vec(j["half_size"]);
    c.min_normal_force = j["min_normal_force"];
    if (!j["max_normal_force"].is_null()) c.max_normal_force = j["max_normal_force"];
    s.contacts.push_back(c);
  }
  return s;
}

/// Re-checks every posture reported feasible from result.json alone (no scenario): the
/// robot from its paths, the environment from its obstacles, the thresholds from its
/// parameters, each stance from its contacts.
void recheck(const Json& r) {
  RobotSource src;
  src.urdf = r["robot"]["urdf"];
  src.srdf = r["robot"]["srdf"];
  src.package_dirs = r["robot"]["package_dirs"].get<std::vector<std::string>>();
  src.lenient_srdf = true;
  const Robot robot(src);
  ASSERT_EQ(robot.nq(), r["robot"]["nq"].get<int>());
  Environment env;
  for (const auto& o : r["environment"]["obstacles"]) {
    Obstacle ob;
    ob.name = o["name"];
    ob.pose = pose(o["pose"]);
    const std::string type = o["type"];
    if (type == "box") {
      ob.type = ObstacleType::Box;
      ob.size = vec(o["size"]);
    } else if (type == "halfspace") {
      ob.type = ObstacleType::HalfSpace;
    } else {
      ob.type = ObstacleType::Mesh;
      ob.file = o["file"];
      ob.scale = vec(o["scale"]);
    }
    env.add(ob);
  }
  for (const auto& o : r["environment"]["point_clouds"]) {
    Obstacle ob;
    ob.name = o["name"];
    ob.type = ObstacleType::PointCloud;
    ob.pose = pose(o["pose"]);
    ob.file = o["file"];
    ob.resolution = o["resolution"];
    env.add(withPointCloud(ob));
  }
  const Json& par = r["parameters"];
  PostureCheckOptions options;
  options.eps_position = par["eps_ik_position"];
  options.eps_orientation = par["eps_ik_orientation"];
  options.statics.eps_force = par["eps_cs_force"];
  options.statics.eps_moment = par["eps_cs_moment"];
  options.collision.touch_tolerance = par["touch_tolerance"];
  PostureChecker checker(robot, &env, options);
  for (const auto& p : r["postures"]) {
    if (!p["success"].get<bool>()) continue;
    const Stance stance = stanceFrom(p["stance"]), stab = stanceFrom(p["stability_stance"]);
    const PostureCheck c = checker.check(stance, stab, vec(p["q"]));
    EXPECT_TRUE(c.feasible) << "posture " << p["index"] << ": " << c.reasons;
    EXPECT_EQ(p["wrenches"].size(), stab.contacts.size());
  }
}

TEST(Run, EveryShippedScenarioRunsAndItsResultValidates) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(scenarios())) {
    if (e.path().extension() != ".yaml") continue;
    const std::string file = e.path().string();
    SCOPED_TRACE(file);
    if (test::readFile(file).find("\nplanner:") != std::string::npos) continue;  // nspg plan's
    TempDir out;
    // Deterministic (an iteration budget, no timeout), so that the run does not depend on
    // the machine's speed; shorter under the sanitizers.
    const std::string budget = test::kSanitized ? " --timeout 0 --max-iterations 3000 --limit 4"
                                                : " --timeout 0 --max-iterations 20000";
    // Talos's scanned corridor under the default tip-to-base chains: turning the torso sweeps
    // the arms folded offline into the scan, and 5 of its 53 postures are not found within
    // this budget (90.6 %; 100 % with --chains srdf; design.md, "Chains: the two readings"). A
    // regression guard, not evidence: the others are files the runs were made on.
    // ANYmal's crouch (the paper's strategy: 82 % of it, benchmarks.md "Ball feet") is found
    // whole by the hybrid default within this budget; Talos walking from its SRDF posture
    // between walls (the paper's: 23 %) 28 of its 29 postures (96.6 %). Regression guards at
    // those figures; the evidence is in benchmarks.md ("One default search").
    const std::string name = e.path().filename().string();
    const double floor = name == "talos_corridor_cloud.yaml" ? 90.0
                         : name == "talos_walls.yaml"        ? 95.0
                                                             : 100.0;
    const bool known_failures = floor < 100.0;
    const test::CliRun r = runCli("run " + file + " --out " + out.path() + budget +
                                  (known_failures ? "" : " --strict"));
    EXPECT_EQ(r.status, 0) << r.out;
    const std::string result = out.path() + "/result.json";
    ASSERT_TRUE(std::filesystem::exists(result)) << r.out;
    const test::CliRun v = validate("result.schema.json", result);
    EXPECT_EQ(v.status, 0) << v.out;
    const Json j = Json::parse(test::readFile(result));
    if (known_failures && !test::kSanitized) {
      EXPECT_GE(j["stats"]["success_rate"].get<double>(), floor);
    } else {
      EXPECT_TRUE(j["success"].get<bool>());
      EXPECT_EQ(j["stats"]["success_rate"].get<double>(), 100.0);
    }
    recheck(j);
    // Its transitions, checked and repaired (the first repetition's): measured, not the
    // issue's 100 % target (benchmarks.md, "Transitions of the shipped scenarios"): CENTAURO's
    // rolls all feasible; the walks 48-52 of 53, the stairs 14-15 of 18 (swinging feet and
    // hands against step edges and holds). A regression guard at those figures' floor. With
    // reshape_constrained (the default since 2026-12-25) CENTAURO's legs turn between stances,
    // and one of the scanned corridor's 39 rolls is not feasible at 1 cm (39 of 39 without).
    ASSERT_TRUE(j.contains("transitions"));
    int interpolated = 0, feasible = 0;
    for (const auto& t : j["transitions"]["segments"]) {
      interpolated += t["interpolated"].get<bool>();
      feasible += t["feasible"].get<bool>();
    }
    EXPECT_GT(interpolated, 0);
    if (!test::kSanitized) {
      if (e.path().filename().string().rfind("centauro", 0) == 0)
        EXPECT_GE(feasible, interpolated - 1);
      else
        EXPECT_GE(feasible, 0.75 * interpolated) << feasible << " of " << interpolated;
    }
    EXPECT_TRUE(std::filesystem::exists(out.path() + "/trajectory.csv"));
    const test::CliRun s = validate("scenario.schema.json", file);
    EXPECT_EQ(s.status, 0) << s.out;
    ++n;
  }
  EXPECT_GT(n, 0);
}

const std::string kImpossible = R"(robot: centauro
start: homing_balanced
stances:
  - - {frame: contact_1, type: point, position: [0.488, 0.366, 0.0], friction: 0.7}
    - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
    - {frame: contact_3, type: point, position: [-0.5, 0.35, 0.0], friction: 0.7}
    - {frame: contact_4, type: point, position: [-0.5, -0.35, 0.0], friction: 0.7}
  - - {frame: contact_1, type: point, position: [3.0, 0.366, 0.0], friction: 0.7}
    - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
    - {frame: contact_3, type: point, position: [-0.5, 0.35, 0.0], friction: 0.7}
    - {frame: contact_4, type: point, position: [-0.5, -0.35, 0.0], friction: 0.7}
parameters: {timeout: 0, max_iterations: 30}
)";

TEST(Run, FailedStancesExitZeroAndSaySoButStrictFails) {
  TempDir tmp;
  const std::string file = tmp.write("impossible.yaml", kImpossible);
  const test::CliRun r = runCli("run " + file + " --out " + tmp.path() + "/out");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("1 posture(s) not found"), std::string::npos) << r.out;
  const Json j = Json::parse(test::readFile(tmp.path() + "/out/result.json"));
  EXPECT_FALSE(j["success"].get<bool>());
  EXPECT_TRUE(j["postures"][0]["success"].get<bool>());
  EXPECT_FALSE(j["postures"][1]["success"].get<bool>());
  EXPECT_FALSE(j["postures"][1]["message"].get<std::string>().empty());
  EXPECT_EQ(j["stats"]["success_rate"].get<double>(), 50.0);
  EXPECT_EQ(validate("result.schema.json", tmp.path() + "/out/result.json").status, 0);
  const test::CliRun strict = runCli("run " + file + " --out " + tmp.path() + "/out2 --strict");
  EXPECT_EQ(strict.status, 1) << strict.out;
}

TEST(Run, SameSeedSameResult) {
  TempDir tmp;
  const std::string file = tmp.write("impossible.yaml", kImpossible);
  const std::string opts = " --repetitions 2 --seed 5 --quiet";
  ASSERT_EQ(runCli("run " + file + " --out " + tmp.path() + "/a" + opts).status, 0);
  ASSERT_EQ(runCli("run " + file + " --out " + tmp.path() + "/b" + opts).status, 0);
  const Json a = Json::parse(test::readFile(tmp.path() + "/a/result.json"));
  const Json b = Json::parse(test::readFile(tmp.path() + "/b/result.json"));
  ASSERT_EQ(a["postures"].size(), 4u);
  EXPECT_EQ(a["seed"], 5);
  EXPECT_EQ(a["postures"][2]["seed"], 6);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(a["postures"][i]["q"], b["postures"][i]["q"]);
}

TEST(Run, InvalidScenarioExitsNonZeroAndWritesNothing) {
  TempDir tmp;
  const std::string file =
      tmp.write("bad.yaml", "robot: centauro\nstart: homing_balanced\nstances: 3\n");
  const test::CliRun r = runCli("run " + file + " --out " + tmp.path() + "/out");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find(file + ":3: key 'stances'"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() + "/out/result.json"));
  const test::CliRun missing = runCli("run " + tmp.path() + "/none.yaml --out " + tmp.path());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("none.yaml: file not found"), std::string::npos) << missing.out;
}

TEST(Run, InterruptedRunLeavesNoHalfWrittenFile) {
  TempDir tmp;
  // Many hopeless stances with no timeout and no budget: only the signal ends the run, sent
  // once its search has begun (the "Ctrl-C stops it" warning), however loaded the machine.
  std::string text = "robot: centauro\nstart: homing_balanced\nstances:\n";
  for (int i = 0; i < 200; ++i)
    text += "  - - {frame: contact_1, type: point, position: [3.0, 0.366, 0.0], friction: 0.7}\n";
  text += "parameters: {timeout: 0, max_iterations: -1}\n";
  const std::string file = tmp.write("long.yaml", text);
  const std::string out = tmp.path() + "/out";
  tmp.write("out/result.json", "previous\n");
  const std::string log_file = tmp.path() + "/log";
  const std::string cmd = std::string(NSPG_CLI) + " run " + file + " --out " + out + " --quiet > " +
                          log_file + " 2>&1 & pid=$!; for i in $(seq 3000); do grep -q " +
                          "'Ctrl-C stops it' " + log_file +
                          " && break; sleep 0.1; done; sleep 0.3; kill -TERM $pid; wait $pid";
  const int status = std::system(cmd.c_str());
  EXPECT_NE(WEXITSTATUS(status), 0);
  const std::string log = test::readFile(tmp.path() + "/log");
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_EQ(test::readFile(out + "/result.json"), "previous\n");
  EXPECT_FALSE(std::filesystem::exists(out + "/.result.json.tmp"));
}

}  // namespace
}  // namespace nspg
