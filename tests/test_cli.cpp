// The `nspg robot info` command, as a user runs it.

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace nspg {
namespace {

using test::CliRun;

CliRun run(const std::string& args) { return test::runCli(args); }

void checkInfo(const nlohmann::json& j, const std::string& name, int nq, int nv) {
  for (const char* key :
       {"name", "urdf", "srdf", "package_dirs", "root_joint", "nq", "nv", "mass", "joint_names",
        "chains", "reference_postures", "collision_pairs", "disabled_pairs"})
    ASSERT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["name"], name);
  EXPECT_TRUE(std::filesystem::path(j["urdf"].get<std::string>()).is_absolute());
  EXPECT_TRUE(std::filesystem::exists(j["urdf"].get<std::string>()));
  EXPECT_TRUE(std::filesystem::exists(j["srdf"].get<std::string>()));
  EXPECT_EQ(j["root_joint"], "freeflyer");
  EXPECT_EQ(j["nq"], nq);
  EXPECT_EQ(j["nv"], nv);
  EXPECT_GT(j["mass"].get<double>(), 10.0);
  EXPECT_EQ(j["joint_names"][0], "root_joint");
  EXPECT_NE(j["joint_names"][0], "universe");
  for (const auto& c : j["chains"]) {
    EXPECT_TRUE(c.contains("name") && c.contains("joints") && c.contains("tip"));
    EXPECT_FALSE(c["joints"].empty());
  }
  EXPECT_FALSE(j["reference_postures"].empty());
  EXPECT_EQ(j["reference_postures"][0]["q"].size(), static_cast<std::size_t>(nq));
  EXPECT_FALSE(j["collision_pairs"].empty());
  for (const auto& d : j["disabled_pairs"]) {
    EXPECT_EQ(d["links"].size(), 2u);
    EXPECT_FALSE(d["reason"].get<std::string>().empty());
  }
}

TEST(Cli, RobotInfoCentauroJson) {
  const CliRun r = run("robot info centauro --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  checkInfo(j, "centauro", 46, 45);
  EXPECT_EQ(j["chains"].size(), 9u);
  EXPECT_EQ(j["joint_names"].size(), 40u);
}

TEST(Cli, RobotInfoTalosJson) {
  const CliRun r = run("robot info talos --json");
  ASSERT_EQ(r.status, 0) << r.out;
  checkInfo(nlohmann::json::parse(r.out), "talos", 39, 38);
}

TEST(Cli, RobotInfoText) {
  const CliRun r = run("robot info centauro");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"nq / nv      46 / 45", "front_left_leg", "wheel_1", "homing_balanced",
                        "pairs checked", "pairs disabled"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, RobotInfoByPaths) {
  const auto s = test::walkerSource();
  const CliRun r = run("robot info --urdf " + s.urdf + " --srdf " + s.srdf + " --package-dir " +
                       s.package_dirs[0] + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["name"], "walker");
  EXPECT_EQ(j["nq"], 7 + 4 + 2 + 1);
}

TEST(Cli, ErrorsExitNonZeroWithAMessage) {
  CliRun r = run("robot info centaur");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("unknown robot 'centaur'"), std::string::npos) << r.out;
  r = run("robot info --urdf /nonexistent.urdf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent.urdf"), std::string::npos) << r.out;
  r = run("robot info");
  EXPECT_NE(r.status, 0);
}

}  // namespace
}  // namespace nspg

namespace nspg {
namespace {

std::string example(const std::string& name) {
  return std::string(NSPG_TEST_DATA_DIR) + "/../../examples/" + name;
}

TEST(Cli, ProjectMeetsTheContacts) {
  const CliRun r = run("project " + example("centauro_wheels.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_LT(j["ik_residual"]["position"].get<double>(), 1e-4);
  EXPECT_EQ(j["q"].size(), 46u);
  EXPECT_GT(j["q"][2].get<double>(), 0.7);  // the base rose onto the wheels
  EXPECT_GE(j["iterations"].get<int>(), 1);
}

TEST(Cli, CheckExplainsARejectedPosture) {
  // q as it is (base at the origin): contacts 0.79 m off, statically stable on the stance.
  CliRun r = run("check " + example("centauro_wheels.yaml") + " --json");
  ASSERT_EQ(r.status, 1) << r.out;  // not feasible (docs/cli.md, exit codes)
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["contacts"].size(), 4u);
  for (const auto& c : j["contacts"]) {
    EXPECT_GT(c["position_error"].get<double>(), 0.7);
    EXPECT_EQ(c["wrench"].size(), 3u);
  }
  EXPECT_FALSE(j["contacts_met"].get<bool>());
  EXPECT_TRUE(j["joint_limits_ok"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  double fz = 0;
  for (const auto& c : j["contacts"]) fz += c["wrench"][2].get<double>();
  EXPECT_NEAR(fz, 117.118 * 9.81, 1.0);
  // Talos: surface wrenches have 6 numbers.
  r = run("check " + example("talos_feet.yaml") + " --json");
  j = nlohmann::json::parse(r.out);
  ASSERT_EQ(r.status, j["feasible"].get<bool>() ? 0 : 1) << r.out;
  EXPECT_EQ(j["contacts"][0]["wrench"].size(), 6u);
  for (const char* k : {"joint_limit_margin", "statics_residual", "stable", "joint_limits_ok"})
    EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Cli, ProjectThenCheckPasses) {
  test::TempDir tmp;
  const CliRun p = run("project " + example("talos_feet.yaml") + " --json");
  ASSERT_EQ(p.status, 0) << p.out;
  const auto q = nlohmann::json::parse(p.out)["q"];
  std::string text = test::readFile(example("talos_feet.yaml"));
  text.replace(text.find("q: half_sitting"), 15, "q: " + q.dump());
  const CliRun c = run("check " + tmp.write("projected.yaml", text) + " --json");
  ASSERT_EQ(c.status, 0) << c.out;
  const auto j = nlohmann::json::parse(c.out);
  EXPECT_TRUE(j["contacts_met"].get<bool>());
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_TRUE(j["joint_limits_ok"].get<bool>());
}

TEST(Cli, ProblemErrorsExitTwo) {
  test::TempDir tmp;
  const CliRun r =
      run("check " +
          tmp.write("bad.yaml", "robot: centauro\nq: homing_balanced\nstance: []\nextra: 1\n"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bad.yaml:4: key 'extra': unknown key"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace nspg

namespace nspg {
namespace {

TEST(Cli, GenerateFindsAFeasiblePostureAndRepeats) {
  const std::string args =
      "generate " + example("centauro_corridor.yaml") + " --json --max-iterations 3000 --timeout 0";
  const CliRun a = run(args), b = run(args);
  ASSERT_EQ(a.status, 0) << a.out;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_TRUE(j["success"].get<bool>()) << j["message"];
  EXPECT_TRUE(j["check"]["feasible"].get<bool>());
  EXPECT_TRUE(j["check"]["collisions"].empty());
  EXPECT_EQ(j["wrenches"].size(), 4u);
  EXPECT_GT(j["iterations"].get<int>(), 0);
  EXPECT_GT(j["failures"]["collision"].get<int>(), 0);
  EXPECT_EQ(j["q"], nlohmann::json::parse(b.out)["q"]);  // same seed and budget: same posture
}

TEST(Cli, CheckListsTheCollidingPairs) {
  const CliRun r = run("check " + example("centauro_corridor.yaml") + " --json");
  ASSERT_EQ(r.status, 1) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["collision_free"].get<bool>());
  EXPECT_FALSE(j["feasible"].get<bool>());
  bool hand_on_wall = false;
  for (const auto& p : j["collisions"]) hand_on_wall |= p[1] == "wall_left";
  EXPECT_TRUE(hand_on_wall) << j["collisions"].dump();
}

}  // namespace
}  // namespace nspg
