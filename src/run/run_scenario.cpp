#include "nspg/run/run_scenario.hpp"

#include <ctime>
#include <limits>
#include <memory>
#include <mutex>
#include <set>

#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/generator/constrained_ik_generator.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/run/start_placement.hpp"
#include "run/result_header.hpp"
#include "util/parallel_for.hpp"

#ifndef NSPG_VERSION
#define NSPG_VERSION "unknown"
#endif

namespace nspg {
std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

RunResult resultHeader(const LoadedScenario& ls, const RunOptions& o) {
  const Scenario& sc = ls.scenario;
  RunResult out;
  out.nspg_version = NSPG_VERSION;
  out.scenario_name = sc.name;
  out.scenario_file = sc.path;
  out.scenario_description = sc.description;
  out.method = toString(o.method);
  out.robot = describeRobot(ls.robot);
  out.obstacles = sc.obstacles;
  out.start = ls.q_start;
  out.parameters = runParameters(sc, o);
  out.seed = out.parameters.seed;
  out.repetitions = o.repetitions ? *o.repetitions : sc.repetitions;
  if (out.repetitions < 1)
    throw Error("run option repetitions: must be at least 1, got " +
                std::to_string(out.repetitions));
  if (out.seed >
      std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(out.repetitions - 1))
    throw Error("run option seed: " + std::to_string(out.seed) + " + " +
                std::to_string(out.repetitions - 1) + " repetitions overflows a 64-bit seed");
  return out;
}

ConstrainedIKOptions constrainedIKOptions(const RunOptions& options) {
  ConstrainedIKOptions o = options.constrained_ik;
  if (const auto* b = options.parameters.find("ik_backend"))
    o.backend = qpBackendFromString(std::get<std::string>(*b));
  return o;
}

LoadedScenario loadScenario(const std::string& path, const ScenarioReadOptions& options) {
  Scenario sc = readScenarioFile(path, options);
  Robot robot(sc.robot);
  Eigen::VectorXd q_start = scenarioStart(sc, robot);
  validateScenarioStances(sc, robot);
  Environment env = scenarioEnvironment(sc);
  std::vector<std::string> warnings;
  std::set<std::string> frames;  // warned once per frame, at its first contact
  for (std::size_t i = 0; i < sc.stances.size(); ++i)
    for (std::size_t k = 0; k < sc.stances[i].contacts.size(); ++k) {
      const std::string& frame = sc.stances[i].contacts[k].frame;
      if (!frames.insert(frame).second) continue;
      const std::string w = robot.contactWarning(sc.stances[i].contacts[k]);
      if (!w.empty())
        warnings.push_back(sc.path + ": stance " + std::to_string(i) + ", contact " +
                           std::to_string(k) + " (frame '" + frame + "'): " + w);
    }
  if (sc.planner) {
    const std::string at = sc.path + ":" + std::to_string(sc.planner_line) + ": key 'planner': ";
    try {
      validatePlannerSpec(*sc.planner, robot);
    } catch (const Error& e) {
      throw Error(at + e.what());
    }
    for (std::size_t k = 0; k < sc.planner->contacts.size(); ++k) {
      const std::string& frame = sc.planner->contacts[k].contact.frame;
      if (!frames.insert(frame).second) continue;
      const std::string w = robot.contactWarning(sc.planner->contacts[k].contact);
      if (!w.empty())
        warnings.push_back(at + "contacts[" + std::to_string(k) + "] (frame '" + frame +
                           "'): " + w);
    }
  }
  return LoadedScenario{std::move(sc), std::move(robot), std::move(env), std::move(q_start),
                        std::move(warnings)};
}

NSPGParameters runParameters(const Scenario& sc, const RunOptions& o) {
  NSPGParameters p = sc.parameters;
  o.parameters.apply(p);
  p.seed = o.seed ? *o.seed : sc.seed;
  return p;
}

RunResult runScenario(const LoadedScenario& ls, const RunOptions& o,
                      const ProgressCallback& progress, const CancellationToken* cancel) {
  const Scenario& sc = ls.scenario;
  const Robot& robot = ls.robot;
  if (sc.stances.empty())
    throw Error(sc.path +
                ": no 'stances' to run: a planning scenario ('planner', 'goal') is run by "
                "nspg plan");
  RunResult out = resultHeader(ls, o);
  if (o.jobs < 0)
    throw Error("run option jobs: must be at least 0 (0: one per core), got " +
                std::to_string(o.jobs));

  if (ls.place_start)
    out.start_placed =
        placeStart(robot, &ls.environment, sc.stances[0], ls.q_start, out.parameters.check);
  const std::size_t n = sc.stances.size();
  std::mutex progress_lock;
  std::size_t done = 0;
  // Repetitions are independent (each from q_start, its own generator and seed): run at once.
  std::vector<SequenceResult> sequences(static_cast<std::size_t>(out.repetitions));
  const ConstrainedIKOptions constrained_ik = constrainedIKOptions(o);
  parallelFor(sequences.size(), o.jobs, [&](std::size_t k, int) {
    const int rep = static_cast<int>(k);
    NSPGParameters p = out.parameters;
    p.seed = out.seed + static_cast<std::uint64_t>(rep);
    const auto generator = makeGenerator(o.method, robot, &ls.environment, p, constrained_ik);
    SequenceResult seq = generateSequence(
        *generator, sc.stances, out.startPosture(),
        [&](std::size_t i, const PostureResult& r) {
          if (r.cancelled || (cancel && cancel->cancelled()))
            throw Cancelled(cancel ? cancel->signal() : 0);
          if (!progress) return;
          const std::lock_guard<std::mutex> lock(progress_lock);
          ++done;
          progress({rep, out.repetitions, i, n, done, n * static_cast<std::size_t>(out.repetitions),
                    &r});
        },
        cancel);
    sequences[k] = std::move(seq);
  });
  std::vector<PostureResult> all;
  for (int rep = 0; rep < out.repetitions; ++rep) {
    SequenceResult& seq = sequences[static_cast<std::size_t>(rep)];
    for (std::size_t i = 0; i < seq.postures.size(); ++i) {
      PostureRecord rec;
      rec.index = i;
      rec.repetition = rep;
      rec.seed = out.seed + static_cast<std::uint64_t>(rep);
      rec.stance = sc.stances[i];
      rec.stability_stance = std::move(seq.stability_stances[i]);
      rec.displacement = seq.displacement[i];
      all.push_back(seq.postures[i]);
      rec.result = std::move(seq.postures[i]);
      out.postures.push_back(std::move(rec));
    }
  }
  out.stats = computeStats(all);
  out.success = out.failed() == 0;
  out.created = isoNow();
  return out;
}

}  // namespace nspg
