// The command line against hostile input and interruptions (docs/cli.md, exit codes): Ctrl-C
// and SIGTERM end a search at once, with no timeout too; concurrent runs into one folder leave
// one run's files, whole; every option takes the input files' rules; a result the viewer
// can't draw, or of another format version, is refused; infeasible is 1, bad input 2.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace nspg {
namespace {

using test::runCli;
using test::TempDir;
using Json = nlohmann::json;

/// One stance CENTAURO can't reach (a wheel 3 m ahead), and no timeout and no budget: a
/// search that only a signal ends.
const char* const kEndless = R"(robot: centauro
start: homing_balanced
stances:
  - - {frame: contact_1, type: point, position: [3.0, 0.366, 0.0], friction: 0.7}
    - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
    - {frame: contact_3, type: point, position: [-0.5, 0.35, 0.0], friction: 0.7}
    - {frame: contact_4, type: point, position: [-0.5, -0.35, 0.0], friction: 0.7}
parameters: {timeout: 0, max_iterations: -1}
)";

const char* const kEndlessProblem = R"(robot: centauro
q: homing_balanced
stance:
  - {frame: contact_1, type: point, position: [3.0, 0.366, 0.0], friction: 0.7}
  - {frame: contact_2, type: point, position: [0.467, -0.354, 0.0], friction: 0.7}
  - {frame: contact_3, type: point, position: [-0.5, 0.35, 0.0], friction: 0.7}
  - {frame: contact_4, type: point, position: [-0.5, -0.35, 0.0], friction: 0.7}
parameters: {timeout: 0, max_iterations: -1}
)";

struct Interrupted {
  int status = -1;
  double latency_s = -1;  ///< from the signal to the process's end
  std::string log;
};

/// Starts `args`, waits until its search has begun (the "Ctrl-C stops it" warning, then
/// 0.3 s), sends `signal`, and measures how long the process takes to end.
Interrupted interrupt(const TempDir& tmp, const std::string& args, const char* signal) {
  const std::string log = tmp.path() + "/log", res = tmp.path() + "/res";
  const std::string script =
      std::string(NSPG_CLI) + " " + args + " > " + log +
      " 2>&1 & pid=$!; for i in $(seq 1200); do grep -q 'Ctrl-C stops it' " + log +
      " && break; sleep 0.1; done; sleep 0.3; t0=$(date +%s%N); kill -" + signal +
      " $pid; wait $pid; st=$?; t1=$(date +%s%N); echo $st " + "$(( (t1 - t0) / 1000 )) > " + res;
  const int rc = std::system(("bash " + tmp.write("interrupt.sh", script)).c_str());
  EXPECT_EQ(rc, 0);
  Interrupted out;
  std::istringstream in(test::readFile(res));
  long us = -1;
  in >> out.status >> us;
  out.latency_s = static_cast<double>(us) * 1e-6;
  out.log = test::readFile(log);
  std::cout << args.substr(0, args.find(' ')) << ": SIG" << signal << " to exit "
            << 1e3 * out.latency_s << " ms\n";
  return out;
}

// Served promptly: the signal to the exit in a median of 12-15 ms in Release, 0.2 s in the
// slowest run seen (bench/bench_interrupt.cpp, docs/benchmarks.md). The bounds are safety nets
// at over 20x that, which load can't break (issue 22); a sanitized process's exit runs the leak
// check over its whole heap.
const double kLatencyBound = test::kSanitized ? 60.0 : 5.0;

TEST(Interrupt, SigintEndsARunWithNoTimeoutAtOnceAndKeepsTheOldResult) {
  TempDir tmp;
  const std::string file = tmp.write("endless.yaml", kEndless);
  tmp.write("out/result.json", "previous\n");
  const Interrupted r = interrupt(tmp, "run " + file + " --out " + tmp.path() + "/out", "INT");
  EXPECT_EQ(r.status, 130) << r.log;
  EXPECT_LT(r.latency_s, kLatencyBound) << r.log;
  EXPECT_NE(r.log.find("interrupted by signal 2: nothing written"), std::string::npos) << r.log;
  EXPECT_EQ(test::readFile(tmp.path() + "/out/result.json"), "previous\n");
  for (const auto& e : std::filesystem::directory_iterator(tmp.path() + "/out"))
    EXPECT_EQ(e.path().filename().string(), "result.json") << "left behind: " << e.path();
}

TEST(Interrupt, SigtermEndsGenerateWithNoTimeoutAtOnce) {
  TempDir tmp;
  const std::string file = tmp.write("endless.yaml", kEndlessProblem);
  const Interrupted r = interrupt(tmp, "generate " + file, "TERM");
  EXPECT_EQ(r.status, 143) << r.log;
  EXPECT_LT(r.latency_s, kLatencyBound) << r.log;
}

TEST(ConcurrentRuns, OneFolderEndsWithOneRunsFilesWhole) {
  TempDir tmp;
  const std::string out = tmp.path() + "/out";
  std::string script;
  for (int seed = 1; seed <= 4; ++seed)
    script += std::string(NSPG_CLI) + " run " + test::sourceDir() +
              "/scenarios/centauro_corridor.yaml --limit 3 --max-iterations 300 --timeout 0 "
              "--quiet --seed " +
              std::to_string(seed) + " --out " + out + " > " + tmp.path() + "/log" +
              std::to_string(seed) + " 2>&1 & p" + std::to_string(seed) + "=$!; ";
  script += "s=0; for p in $p1 $p2 $p3 $p4; do wait $p || s=$?; done; exit $s";
  EXPECT_EQ(std::system(("bash " + tmp.write("race.sh", script)).c_str()), 0);
  for (int seed = 1; seed <= 4; ++seed) {
    const std::string log = test::readFile(tmp.path() + "/log" + std::to_string(seed));
    EXPECT_EQ(log.find("error"), std::string::npos) << log;
    EXPECT_EQ(log.find("not written"), std::string::npos) << log;
  }
  const Json j = Json::parse(test::readFile(out + "/result.json"));
  ASSERT_EQ(j["postures"].size(), 3u);
  const auto seed = j["seed"].get<int>();
  EXPECT_GE(seed, 1);
  EXPECT_LE(seed, 4);
  for (const auto& p : j["postures"]) EXPECT_EQ(p["seed"].get<int>(), seed);
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "result.json" || name == "index.html" || name == "scene.js" ||
                name == "nspg-viewer.js" || name == "trajectory.json" || name == "trajectory.csv")
        << "left behind: " << name;
  }
  // the trajectory files whole too
  const Json t = Json::parse(test::readFile(out + "/trajectory.json"));
  EXPECT_EQ(t["names"].size(), j["robot"]["nq"].get<std::size_t>());
  const std::string csv = test::readFile(out + "/trajectory.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n');
}

struct BadOption {
  std::string args;
  std::string named;
};

TEST(Options, EveryOptionTakesTheFilesRulesAndUsageErrorsExitTwo) {
  const std::string sc = test::sourceDir() + "/scenarios/centauro_corridor.yaml --out /tmp/x ";
  const std::string pr = test::sourceDir() + "/examples/centauro_wheels.yaml ";
  const std::vector<BadOption> cases = {
      {"run " + sc + "--seed 99999999999999999999", "--seed"},
      {"run " + sc + "--seed -3", "--seed"},
      {"run " + sc + "--timeout nan", "--timeout"},
      {"run " + sc + "--timeout -1", "--timeout"},
      {"run " + sc + "--timeout 1e999", "--timeout"},
      {"run " + sc + "--repetitions 0", "--repetitions"},
      {"run " + sc + "--repetitions 3000000000", "--repetitions"},
      {"run " + sc + "--max-iterations -5", "--max-iterations"},
      {"run " + sc + "--limit 0", "--limit"},
      {"run " + sc + "--jobs -1", "--jobs"},
      {"run " + sc + "--jobs two", "--jobs"},
      {"run " + sc + "--method fast", "--method"},
      {"run " + sc + "--bogus", "--bogus"},
      {"generate " + pr + "--timeout inf", "--timeout"},
      {"generate " + pr + "--seed 1.5", "--seed"},
      {"frobnicate", "subcommand"},
  };
  for (const auto& c : cases) {
    const test::CliRun r = runCli(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.named), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_LT(r.out.size(), 2000u) << c.args << "\n" << r.out;
  }
  const test::CliRun v = runCli("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("nspg 0."), std::string::npos) << v.out;
  EXPECT_EQ(runCli("run --help").status, 0);
}

TEST(Options, AnUnwritableOutputFolderFailsBeforeAnyWork) {
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliRun r = runCli("run " + test::sourceDir() +
                                "/scenarios/centauro_corridor.yaml --out /proc/version/out");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("/proc/version/out"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("stance"), std::string::npos) << r.out;  // no posture was generated
  // Before any work: no stance (above), and in the time of reading the file (the whole test
  // takes ~0.1 s; the bound is a safety net at 50x that, which load can't break).
  EXPECT_LT(s, test::kSanitized ? 60.0 : 5.0);
}

TEST(ExitCodes, InfeasibleIsOneAndAnEmptyStanceIsBadInput) {
  TempDir tmp;
  std::string bounded = kEndlessProblem;
  bounded.replace(bounded.find("max_iterations: -1"), 18, "max_iterations: 20");
  const std::string file = tmp.write("hopeless.yaml", bounded);
  const test::CliRun g = runCli("generate " + file);
  EXPECT_EQ(g.status, 1) << g.out;
  EXPECT_NE(g.out.find("FAILED"), std::string::npos) << g.out;
  EXPECT_EQ(runCli("check " + file).status, 1);
  const std::string empty =
      tmp.write("empty.yaml", "robot: centauro\nq: homing_balanced\nstance: []\n");
  for (const char* cmd : {"check", "project", "generate"}) {
    const test::CliRun r = runCli(std::string(cmd) + " " + empty);
    EXPECT_EQ(r.status, 2) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("empty.yaml:3"), std::string::npos) << cmd << "\n" << r.out;
  }
}

TEST(View, ARefusedResultNamesThePostureAndTheField) {
  TempDir tmp;
  const std::string out = tmp.path() + "/out";
  const test::CliRun run = runCli("run " + test::sourceDir() +
                                  "/scenarios/centauro_corridor.yaml --limit 2 --max-iterations "
                                  "200 --timeout 0 --quiet --out " +
                                  out);
  ASSERT_EQ(run.status, 0) << run.out;
  Json j = Json::parse(test::readFile(out + "/result.json"));
  j["postures"][1]["q"][0] = 1e308;
  const std::string huge = tmp.write("huge.json", j.dump());
  const test::CliRun v = runCli("view " + huge + " --out " + tmp.path() + "/view");
  EXPECT_EQ(v.status, 2) << v.out;
  EXPECT_NE(v.out.find("postures[1].q"), std::string::npos) << v.out;
  EXPECT_FALSE(std::filesystem::exists(tmp.path() + "/view/index.html"));

  j = Json::parse(test::readFile(out + "/result.json"));
  j["format_version"] = 99;
  const test::CliRun f = runCli("view " + tmp.write("v99.json", j.dump()));
  EXPECT_EQ(f.status, 2) << f.out;
  EXPECT_NE(f.out.find("format_version 99"), std::string::npos) << f.out;

  j = Json::parse(test::readFile(out + "/result.json"));
  j["postures"][0]["stance"][0].erase("friction");
  const test::CliRun k = runCli("view " + tmp.write("nokey.json", j.dump()));
  EXPECT_EQ(k.status, 2) << k.out;
  EXPECT_NE(k.out.find("key 'postures[0].stance[0].friction': missing"), std::string::npos)
      << k.out;
}

}  // namespace
}  // namespace nspg
