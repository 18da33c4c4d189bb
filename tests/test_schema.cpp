// Each record described once (nspg/io/schema.hpp): every key of it read from a file, written
// into result.json and read back, overridden from C++ and the command line, with the files'
// rules everywhere, and docs/*.schema.json generated from it (Schema.ShippedFilesAreCurrent).

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "nspg/io/problem.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/io/schema.hpp"
#include "test_support.hpp"

using namespace nspg;
using schema::Value;

namespace {

/// A valid value of `f` other than `current`.
Value otherValue(const schema::FieldInfo& f, const Value& current) {
  switch (f.type) {
    case schema::Type::Boolean:
      return !std::get<bool>(current);
    case schema::Type::Integer:
      return std::get<long long>(current) == -1 ? 7LL : std::get<long long>(current) + 3;
    case schema::Type::Unsigned:
      return std::get<std::uint64_t>(current) + 12345;
    case schema::Type::Number: {
      const double x = std::get<double>(current);
      return std::isfinite(x) && x != 0 ? x * 0.5 : 0.25;
    }
    case schema::Type::Vector:
      return Eigen::VectorXd(std::get<Eigen::VectorXd>(current).array() * 0.5 + 0.125);
    case schema::Type::Quaternion:
      return Eigen::VectorXd(Eigen::Vector4d(0, 0, std::sqrt(0.5), std::sqrt(0.5)));
    case schema::Type::String:
      return std::get<std::string>(current) + "_other";
    case schema::Type::Choice:
      for (const auto& c : f.choices)
        if (c != std::get<std::string>(current)) return c;
  }
  return current;
}

/// A value as YAML (a vector as a flow list).
std::string yamlText(const Value& v) {
  if (const auto* x = std::get_if<Eigen::VectorXd>(&v)) {
    std::string s = "[";
    for (Eigen::Index i = 0; i < x->size(); ++i)
      s += (i ? ", " : "") + schema::toText(Value((*x)[i]));
    return s + "]";
  }
  return schema::toText(v);
}

bool same(const Value& a, const Value& b) {
  if (a.index() != b.index()) return false;
  if (const auto* x = std::get_if<Eigen::VectorXd>(&a))
    return x->size() == std::get<Eigen::VectorXd>(b).size() && *x == std::get<Eigen::VectorXd>(b);
  return a == b;
}

/// Every parameter set to a value other than its default.
NSPGParameters otherParameters() {
  NSPGParameters p;
  for (const auto& f : schema::parameters().fields) f.set(p, otherValue(f, f.get(p)));
  return p;
}

std::string problemFile(const NSPGParameters& p) {
  std::string yaml =
      "robot: centauro\nq: home\nstance:\n  - {frame: wheel_1, type: point, position: [0.3, "
      "0.2, 0], friction: 0.5}\nparameters:\n";
  for (const auto& f : schema::parameters().fields)
    yaml += "  " + f.key + ": " + yamlText(f.get(p)) + "\n";
  return yaml;
}

/// The smallest result result.json can hold: a floating base, no posture.
RunResult smallestResult() {
  RunResult r;
  r.method = "nspg";
  r.robot.nq = 7;
  r.robot.nv = 6;
  r.start = Eigen::VectorXd::Zero(7);
  return r;
}

}  // namespace

TEST(Schema, EveryParameterIsReadFromAFile) {
  const NSPGParameters want = otherParameters();
  test::TempDir tmp;
  const ProblemFile problem = readProblemFile(tmp.write("p.yaml", problemFile(want)));
  for (const auto& f : schema::parameters().fields) {
    EXPECT_FALSE(same(f.get(problem.parameters), f.get(NSPGParameters{}))) << f.key;
    EXPECT_TRUE(same(f.get(problem.parameters), f.get(want))) << f.key;
  }
}

TEST(Schema, EveryParameterInForceIsWrittenIntoTheResultAndReadBack) {
  RunResult r = smallestResult();
  r.parameters = otherParameters();
  r.seed = r.parameters.seed;
  const nlohmann::json j = nlohmann::json::parse(resultToJson(r));
  std::set<std::string> written;
  for (const auto& kv : j.at("parameters").items()) written.insert(kv.key());
  const std::vector<std::string> keys = schema::parameters().keys();
  EXPECT_EQ(written, std::set<std::string>(keys.begin(), keys.end()));
  EXPECT_TRUE(j.at("parameters").contains("torque_limits"));
  const RunResult back = resultFromJson(resultToJson(r), "result.json");
  for (const auto& f : schema::parameters().fields)
    EXPECT_TRUE(same(f.get(back.parameters), f.get(r.parameters))) << f.key;
}

TEST(Schema, AResultWithoutTheLaterKeysReadsTheirOldMeaning) {
  RunResult r = smallestResult();
  nlohmann::json j = nlohmann::json::parse(resultToJson(r));
  for (const auto& f : schema::parameters().fields)
    if (!f.in_old_results) j["parameters"].erase(f.key);
  const RunResult back = resultFromJson(j.dump(), "old.json");
  EXPECT_EQ(back.parameters.chains, ChainReading::Srdf);  // what results before `chains` ran
  EXPECT_EQ(back.parameters.strategy, SearchStrategy::Paper);
  j["parameters"].erase("dt");  // a key every result has
  test::expectError([&] { resultFromJson(j.dump(), "old.json"); },
                    {"old.json", "parameters.dt", "missing"});
}

TEST(Schema, EveryContactKeySurvivesTheResult) {
  Contact c;
  for (const auto& f : schema::contact().fields) f.set(c, otherValue(f, f.get(c)));
  c.type = ContactType::Point;  // an upright contact is a point contact
  c.half_size.setZero();
  c.upright = true;
  RunResult r = smallestResult();
  PostureRecord rec;
  rec.stance.contacts = {c};
  rec.stability_stance = rec.stance;
  rec.result.q = Eigen::VectorXd::Zero(7);
  r.postures = {rec};
  const RunResult back = resultFromJson(resultToJson(r), "result.json");
  ASSERT_EQ(back.postures.size(), 1u);
  const Contact& b = back.postures[0].stance.contacts.at(0);
  for (const auto& f : schema::contact().fields) EXPECT_TRUE(same(f.get(b), f.get(c))) << f.key;
}

TEST(Schema, TheResultsOwnRecordsSurviveIt) {
  RunResult r = smallestResult();
  for (const auto& f : schema::stats().fields) f.set(r.stats, otherValue(f, f.get(r.stats)));
  PostureRecord rec;
  for (const auto& f : schema::posture().fields) f.set(rec, otherValue(f, f.get(rec)));
  rec.result.success = false;  // its message is written
  rec.result.message = "no posture";
  rec.result.q = Eigen::VectorXd::Constant(7, 0.5);
  rec.result.check.com = Eigen::Vector3d(0.1, 0.2, 0.3);
  Clearance cl;
  for (const auto& f : schema::clearance().fields) f.set(cl, otherValue(f, f.get(cl)));
  rec.clearance = cl;
  r.postures = {rec};
  PlannerSummary plan;
  plan.planner = "rrt";
  plan.motion = "roll";
  plan.goal.min = plan.goal.max = Eigen::Vector2d::Zero();
  PlannerRun run;
  for (const auto& f : schema::plannerRun().fields) f.set(run, otherValue(f, f.get(run)));
  run.stats.nspg_successes = run.stats.nspg_calls - 1;
  plan.runs = {run};
  r.planner = plan;
  TransitionRecord t;
  for (const auto& f : schema::transition().fields) f.set(t, otherValue(f, f.get(t)));
  t.from = -1;  // from q_start to the one posture
  t.to = 0;
  r.transition_repetitions = 1;
  r.transitions = {t};
  const RunResult back = resultFromJson(resultToJson(r), "result.json");
  for (const auto& f : schema::posture().fields)
    EXPECT_TRUE(same(f.get(back.postures.at(0)), f.get(rec))) << f.key;
  ASSERT_EQ(back.transitions.size(), 1u);
  for (const auto& f : schema::transition().fields)
    EXPECT_TRUE(same(f.get(back.transitions[0]), f.get(t))) << f.key;
  for (const auto& f : schema::stats().fields)
    EXPECT_TRUE(same(f.get(back.stats), f.get(r.stats))) << f.key;
  ASSERT_TRUE(back.postures.at(0).clearance.has_value());
  for (const auto& f : schema::clearance().fields)
    EXPECT_TRUE(same(f.get(*back.postures[0].clearance), f.get(cl))) << f.key;
  ASSERT_TRUE(back.planner.has_value());
  for (const auto& f : schema::plannerRun().fields)
    EXPECT_TRUE(same(f.get(back.planner->runs.at(0)), f.get(run))) << f.key;
}

TEST(Schema, OverridesAreCheckedByTheFilesRules) {
  schema::ParameterOverrides o;
  test::expectError([&] { o.set("timeout", -1.0); }, {"parameter 'timeout'", ">= 0"});
  test::expectError([&] { o.set("max_iterations", 2.5, "--max-iterations"); },
                    {"--max-iterations", "expected an integer"});
  test::expectError([&] { o.set("max_iterations", -2); }, {"-1: no iteration budget"});
  test::expectError([&] { o.set("strategy", "smart"); }, {"unknown search strategy 'smart'"});
  test::expectError([&] { o.set("stratgey", "paper"); }, {"stratgey", "known:", "strategy"});
  test::expectError([&] { o.set("seed", 3); }, {"seed", "no such parameter to override"});
  test::expectError([&] { o.setText("torque_limits", "yes", "--torque-limits"); },
                    {"--torque-limits", "'yes' is not true or false"});
  test::expectError([&] { o.setText("base_velocity_bound", "1,2"); }, {"expected 3 numbers"});
  EXPECT_TRUE(o.empty());  // a refused value is not kept
  o.setText("base_velocity_bound", "1, 2,3");
  o.set("timeout", 0);  // an integer is a number
  o.set("ik_backend", "eiquadprog");
  o.set("timeout", 0.25);  // set again: the last value
  NSPGParameters p;
  o.apply(p);
  EXPECT_EQ(p.base_velocity_bound, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.timeout, 0.25);
  EXPECT_EQ(p.ik.backend, QpBackend::Eiquadprog);
  EXPECT_EQ(o.values().size(), 3u);
}

TEST(Schema, TheCommandLineTakesEveryParameter) {
  const test::CliRun help = test::runCli("generate --help");
  for (const auto& f : schema::parameters().fields) {  // `seed`: --seed, the run's seed
    std::string option = "--" + f.key;
    std::replace(option.begin(), option.end(), '_', '-');
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
  const test::CliRun plan = test::runCli("plan --help");
  EXPECT_NE(plan.out.find("--torque-limits"), std::string::npos);
  const std::string file = test::sourceDir() + "/examples/hard/anymal_low_ceiling.yaml";
  const test::CliRun bad = test::runCli("generate " + file + " --dt -1");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("--dt: must be > 0, got -1"), std::string::npos) << bad.out;
}

TEST(Schema, TheJsonSchemaOfARecordHasItsKeys) {
  for (const std::string& name : schema::records()) {
    const nlohmann::json j = nlohmann::json::parse(schema::jsonSchema(name));
    std::set<std::string> keys;
    for (const auto& kv : j.at("properties").items())  // a group's keys in its object
      if (kv.value().contains("properties") && !kv.value().contains("description"))
        for (const auto& g : kv.value().at("properties").items()) keys.insert(g.key());
      else
        keys.insert(kv.key());
    const std::map<std::string, std::vector<std::string>> keys_of = {
        {"parameters", schema::parameters().keys()},
        {"parameters-result", schema::parameters().keys()},
        {"contact", schema::contact().keys()},
        {"contact-result", schema::contact().keys()},
        {"stats", schema::stats().keys()},
        {"clearance", schema::clearance().keys()},
        {"planner-run", schema::plannerRun().keys()},
        {"plan-tree-state", schema::planTreeState().keys()},
        {"planner", schema::planner().keys()},
        {"posture", schema::posture().keys()},
        {"transition", schema::transition().keys()}};
    const std::vector<std::string>& want = keys_of.at(name);
    EXPECT_EQ(keys, std::set<std::string>(want.begin(), want.end())) << name;
    EXPECT_EQ(j.at("additionalProperties"), false) << name;
  }
  test::expectError([] { schema::jsonSchema("nope"); }, {"no record 'nope'", "parameters"});
}

TEST(Schema, ThePlannersKeysAreOverriddenByTheirRules) {
  schema::PlannerOverrides o;
  test::expectError([&] { o.set("planner", "prm"); }, {"planner option 'planner'", "rrt"});
  test::expectError([&] { o.set("time_limit", -1.0, "--time-limit"); },
                    {"--time-limit", "[0, 1e7]"});
  test::expectError([&] { o.set("max_calls", 0); }, {"out of range [1, 10000000]"});
  test::expectError([&] { o.set("goal_bias", 1.5); }, {"in [0, 1]"});
  test::expectError([&] { o.set("name", "est"); }, {"no such planner option", "planner"});
  o.set("planner", "est");
  o.setText("time_limit", "0");
  o.set("motion", "step");
  PlannerSpec spec;
  o.apply(spec);
  EXPECT_EQ(spec.planner, "est");
  EXPECT_EQ(spec.time_limit, 0.0);
  EXPECT_EQ(spec.motion, ContactMotion::Step);
  const test::CliRun help = test::runCli("plan --help");
  for (const auto& f : schema::planner().fields) {
    std::string option = "--" + schema::overrideName(f);
    std::replace(option.begin(), option.end(), '_', '-');
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  }
}
