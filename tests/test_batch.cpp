// Batches and parallel repetitions: generateBatch gives the same postures on one thread and
// on two, in problem-major order; runScenario with jobs > 1 gives the result of jobs = 1;
// mergeResults of pieces of a run gives the whole run; bad input is an nspg::Error.

#include "nspg/io/scenario.hpp"
#include "nspg/run/batch.hpp"
#include "nspg/run/merge_results.hpp"
#include "nspg/run/run_scenario.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

LoadedProblem corridorProblem() {
  LoadedProblem p = loadProblem(test::sourceDir() + "/examples/centauro_corridor.yaml");
  p.parameters.timeout = 0;
  p.parameters.max_iterations = 300;
  return p;
}

void expectSameResult(const PostureResult& a, const PostureResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.failures.failed_candidates, b.failures.failed_candidates);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.q.size(), b.q.size());
  EXPECT_TRUE(a.q == b.q) << "q differ";
}

TEST(GenerateBatch, SameResultsOnOneAndTwoThreadsInProblemMajorOrder) {
  LoadedProblem a = corridorProblem();
  LoadedProblem b = a;  // the same robot and environment, from another posture
  b.q = a.robot->referencePosture("homing_balanced");
  const std::vector<std::uint64_t> seeds{1, 2, 3};
  const auto one = generateBatch({a, b}, seeds, 1);
  const auto two = generateBatch({a, b}, seeds, 2);
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), 6u);
  for (std::size_t k = 0; k < one.size(); ++k) expectSameResult(one[k], two[k]);
  // Result i · 3 + j is problem i with seed j, as a fresh generator makes it (a thread's
  // generator serves several calls: nothing of one call may reach the next).
  for (std::size_t k = 0; k < two.size(); ++k) {
    LoadedProblem p = k < 3 ? a : b;
    p.parameters.seed = seeds[k % 3];
    expectSameResult(two[k], generateProblem(p));
  }
  EXPECT_GT(one[0].iterations, 0) << "the corridor problem's q collides: the search must run";
  EXPECT_NE(one[0].q, one[3].q);
}

TEST(GenerateBatch, WarmStartingBackendsGetAFreshGeneratorPerCall) {
  LoadedProblem a = corridorProblem();
  a.parameters.ik.backend = QpBackend::QpOases;  // hot-started: a history of its own
  const auto two = generateBatch({a}, {4, 5, 6}, 2);
  for (std::size_t k = 0; k < two.size(); ++k) {
    LoadedProblem p = a;
    p.parameters.seed = 4 + k;
    expectSameResult(two[k], generateProblem(p));
  }
}

TEST(GenerateBatch, EmptySeedsRunEachProblemWithItsOwnSeed) {
  const LoadedProblem a = corridorProblem();
  const auto r = generateBatch({a}, {}, 2);
  ASSERT_EQ(r.size(), 1u);
  expectSameResult(r[0], generateProblem(a));
}

TEST(GenerateBatch, CancelledBatchThrows) {
  LoadedProblem a = corridorProblem();
  a.parameters.max_iterations = -1;  // unbounded: only the token stops it
  CancellationToken cancel;
  cancel.cancel();
  EXPECT_THROW(generateBatch({a, a}, {1, 2}, 2, &cancel), Cancelled);
}

TEST(GenerateBatch, ProblemWithoutRobotIsAnError) {
  test::expectError([] { generateBatch({LoadedProblem{}}, {1}, 1); },
                    {"generateBatch", "problem 0", "no robot"});
}

TEST(ProblemScenario, ARunOfAProblemIsItsNSPGCallPerSeed) {
  const LoadedProblem problem = corridorProblem();
  const LoadedScenario sc =
      loadProblemScenario(test::sourceDir() + "/examples/centauro_corridor.yaml");
  EXPECT_EQ(sc.scenario.name, "centauro_corridor");
  ASSERT_EQ(sc.scenario.stances.size(), 1u);
  RunOptions o;
  o.seed = 2;
  o.repetitions = 3;
  o.parameters.set("timeout", 0.0);
  o.parameters.set("max_iterations", 300);
  const RunResult run = runScenario(sc, o);
  const auto batch = generateBatch({problem}, {2, 3, 4}, 1);
  ASSERT_EQ(run.postures.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(run.postures[k].seed, 2 + k);
    expectSameResult(run.postures[k].result, batch[k]);
  }
  test::expectError([] { loadProblemScenario("/nonexistent/problem.yaml"); },
                    {"/nonexistent/problem.yaml"});
}

LoadedScenario corridorScenario() {
  ScenarioReadOptions read;
  read.stance_limit = 3;
  return loadScenario(test::sourceDir() + "/scenarios/talos_corridor.yaml", read);
}

RunOptions budgeted(int repetitions, std::uint64_t seed) {
  RunOptions o;
  o.repetitions = repetitions;
  o.seed = seed;
  o.parameters.set("timeout", 0.0);
  o.parameters.set("max_iterations", 300);
  return o;
}

void expectSameRun(const RunResult& a, const RunResult& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.repetitions, b.repetitions);
  ASSERT_EQ(a.postures.size(), b.postures.size());
  for (std::size_t k = 0; k < a.postures.size(); ++k) {
    EXPECT_EQ(a.postures[k].repetition, b.postures[k].repetition);
    EXPECT_EQ(a.postures[k].index, b.postures[k].index);
    EXPECT_EQ(a.postures[k].seed, b.postures[k].seed);
    EXPECT_EQ(a.postures[k].displacement, b.postures[k].displacement);
    expectSameResult(a.postures[k].result, b.postures[k].result);
  }
  EXPECT_EQ(a.stats.calls, b.stats.calls);
  EXPECT_EQ(a.stats.success_rate, b.stats.success_rate);
  EXPECT_EQ(a.stats.iterations_mean, b.stats.iterations_mean);
  EXPECT_EQ(a.stats.fail_cc_pct, b.stats.fail_cc_pct);
  EXPECT_EQ(a.success, b.success);
}

TEST(RunJobs, RepetitionsOnTwoThreadsGiveTheResultOfOne) {
  const LoadedScenario sc = corridorScenario();
  RunOptions o = budgeted(4, 7);
  const RunResult one = runScenario(sc, o);
  o.jobs = 2;
  std::size_t last_done = 0;
  bool in_order = true;
  const RunResult two = runScenario(sc, o, [&](const RunProgress& e) {
    in_order = in_order && e.done == last_done + 1;  // one call at a time, counted once
    last_done = e.done;
  });
  EXPECT_TRUE(in_order);
  EXPECT_EQ(last_done, 12u);
  expectSameRun(one, two);
  ASSERT_EQ(two.postures.size(), 12u);
  EXPECT_EQ(two.postures[3].repetition, 1);
  EXPECT_EQ(two.postures[3].seed, 8u);
  o.jobs = -1;
  test::expectError([&] { runScenario(sc, o); }, {"jobs", "-1"});
}

TEST(MergeResults, PiecesOfARunMergeIntoTheWholeRun) {
  const LoadedScenario sc = corridorScenario();
  const RunResult whole = runScenario(sc, budgeted(3, 5));
  const RunResult first = runScenario(sc, budgeted(2, 5));
  const RunResult last = runScenario(sc, budgeted(1, 7));
  expectSameRun(mergeResults({last, first}), whole);  // any order: sorted by seed
  test::expectError([&] { mergeResults({first, first}); }, {"piece 1", "seed 5", "overlap"});
  test::expectError(
      [&] {
        mergeResults({runScenario(sc, budgeted(1, 8)), first});
      },
      {"piece 1", "gap"});
  RunOptions other = budgeted(1, 7);
  other.parameters.set("max_iterations", 10);
  test::expectError(
      [&] {
        mergeResults({first, runScenario(sc, other)});
      },
      {"piece 1", "other parameters"});
  test::expectError([] { mergeResults({}); }, {"no result"});
}

}  // namespace
}  // namespace nspg
