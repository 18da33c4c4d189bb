// The run layer: scenario files, run_scenario and plan_scenario, results (read, written,
// merged, pickled as result.json's text) and the paper's statistics.

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

#include "bindings.hpp"
#include "cancellable.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/pipeline/pipeline.hpp"
#include "nspg/run/merge_results.hpp"
#include "nspg/run/plan_scenario.hpp"
#include "nspg/run/problem_run.hpp"
#include "nspg/run/run_scenario.hpp"
#include "schema_values.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace nspg::python {
namespace {

// Every posture of a result as the rows of one (postures, nq) array.
Eigen::MatrixXd postureRows(const RunResult& r) {
  const Eigen::Index nq = r.postures.empty() ? r.start.size() : r.postures.front().result.q.size();
  Eigen::MatrixXd q(static_cast<Eigen::Index>(r.postures.size()), nq);
  for (std::size_t k = 0; k < r.postures.size(); ++k)
    q.row(static_cast<Eigen::Index>(k)) = r.postures[k].result.q.transpose();
  return q;
}

// `--limit` and `--max-stances`.
ScenarioReadOptions readOptions(std::optional<std::size_t> limit,
                                std::optional<std::size_t> max_stances) {
  ScenarioReadOptions read;
  if (limit) read.stance_limit = *limit;
  if (max_stances) read.max_stances = *max_stances;
  return read;
}

// `nspg run`'s options; the keywords: the parameters they override (`fn` names the call).
RunOptions runOptions(const std::string& method, std::optional<int> repetitions,
                      std::optional<std::uint64_t> seed, int jobs, const nb::kwargs& parameters,
                      const std::string& fn, schema::PlannerOverrides* planner = nullptr) {
  RunOptions o;
  o.method = methodFromString(method);
  o.repetitions = repetitions;
  o.seed = seed;
  o.parameters = overridesFrom(parameters, fn, planner);
  o.jobs = jobs;
  return o;
}

}  // namespace

void bindRun(nb::module_& m) {
  nb::class_<LoadedScenario>(m, "Scenario", "A scenario file loaded (load_scenario).")
      .def_prop_ro("path", [](const LoadedScenario& s) { return s.scenario.path; })
      .def_prop_ro("name", [](const LoadedScenario& s) { return s.scenario.name; })
      .def_prop_ro("description", [](const LoadedScenario& s) { return s.scenario.description; })
      .def_prop_ro("seed", [](const LoadedScenario& s) { return s.scenario.seed; })
      .def_prop_ro("repetitions", [](const LoadedScenario& s) { return s.scenario.repetitions; })
      .def_prop_ro("stances", [](const LoadedScenario& s) { return s.scenario.stances; })
      .def_prop_ro("parameters", [](const LoadedScenario& s) { return s.scenario.parameters; })
      .def_prop_ro("has_planner",
                   [](const LoadedScenario& s) { return s.scenario.planner.has_value(); })
      .def_ro("robot", &LoadedScenario::robot)
      .def_ro("environment", &LoadedScenario::environment)
      .def_ro("q_start", &LoadedScenario::q_start)
      .def_prop_ro("warnings", [](const LoadedScenario& s) {
        std::vector<std::string> w = s.scenario.warnings;
        w.insert(w.end(), s.warnings.begin(), s.warnings.end());
        return w;
      });

  m.def(
      "load_scenario",
      [](const std::string& path, std::optional<std::size_t> limit,
         std::optional<std::size_t> max_stances) {
        const ScenarioReadOptions read = readOptions(limit, max_stances);
        nb::gil_scoped_release release;
        return loadScenario(path, read);
      },
      "path"_a, "limit"_a = nb::none(), "max_stances"_a = nb::none(),
      "Reads and loads a scenario file (docs/scenarios.md); `limit` K: only its first K stances "
      "(`nspg run --limit`); `max_stances`: the most a generator may expand to (`--max-stances`, "
      "default 100,000).");

  m.def(
      "load_problem_scenario",
      [](const std::string& path) {
        nb::gil_scoped_release release;
        return loadProblemScenario(path);
      },
      "path"_a,
      "A problem file as a scenario of one stance: run_scenario(it, seed=s, repetitions=R) "
      "makes the postures of `nspg generate FILE --seed s + r`.");

  nb::class_<SequenceStats> stats(m, "Stats", "The paper's statistics (Eqs. 22–23, Tables 2–3).");
  defSchemaProperties(stats, schema::stats(), "Stats", false);

  nb::class_<PostureRecord>(m, "PostureRecord", "One NSPG call of a run.")
      .def_ro("index", &PostureRecord::index, "the stance's index in the sequence")
      .def_ro("repetition", &PostureRecord::repetition)
      .def_ro("seed", &PostureRecord::seed)
      .def_ro("stance", &PostureRecord::stance)
      .def_ro("stability_stance", &PostureRecord::stability_stance)
      .def_ro("result", &PostureRecord::result)
      .def_ro("displacement", &PostureRecord::displacement)
      .def_ro("clearance", &PostureRecord::clearance, "None unless transitions were checked");

  nb::class_<PlanTreeState> tree_state(
      m, "PlanTreeState", "One state of a planner's tree: where a plan went and where it stopped.");
  defSchemaProperties(tree_state, schema::planTreeState(), "PlanTreeState", false);
  nb::class_<PlannerRun> planner_run(
      m, "PlannerRun", "One plan of `nspg plan` (a repetition): what the planner did.");
  defSchemaProperties(planner_run, schema::plannerRun(), "PlannerRun", false);
  planner_run.def_ro("tree", &PlannerRun::tree, "every state of its tree, the start first");

  nb::class_<RobotDescription>(m, "RobotDescription")
      .def_ro("name", &RobotDescription::name)
      .def_ro("urdf", &RobotDescription::urdf)
      .def_ro("srdf", &RobotDescription::srdf)
      .def_ro("package_dirs", &RobotDescription::package_dirs)
      .def_ro("joint_names", &RobotDescription::joint_names)
      .def_ro("nq", &RobotDescription::nq)
      .def_ro("nv", &RobotDescription::nv);

  nb::class_<RunResult>(m, "RunResult", "What a run produced (result.json as one value).")
      .def_ro("nspg_version", &RunResult::nspg_version)
      .def_ro("scenario_name", &RunResult::scenario_name)
      .def_ro("scenario_file", &RunResult::scenario_file)
      .def_ro("method", &RunResult::method)
      .def_ro("robot", &RunResult::robot)
      .def_ro("start", &RunResult::start, "q_start as given")
      .def_prop_ro(
          "start_placed",
          [](const RunResult& r) -> std::optional<Eigen::VectorXd> {
            if (!r.start_placed) return std::nullopt;
            return r.start_placed->q;
          },
          "q_start placed on the first stance, the run's actual start (None in older results)")
      .def_ro("parameters", &RunResult::parameters)
      .def_ro("seed", &RunResult::seed)
      .def_ro("repetitions", &RunResult::repetitions)
      .def_ro("postures", &RunResult::postures)
      .def_ro("transitions", &RunResult::transitions, "check_transitions; [] when not checked")
      .def_ro("transition_repetitions", &RunResult::transition_repetitions)
      .def_ro("stats", &RunResult::stats)
      .def_ro("success", &RunResult::success)
      .def_ro("created", &RunResult::created)
      .def_prop_ro("is_plan", [](const RunResult& r) { return r.planner.has_value(); })
      .def_prop_ro(
          "planner_runs",
          [](const RunResult& r) {
            return r.planner ? r.planner->runs : std::vector<PlannerRun>{};
          },
          "a plan's PlannerRun per repetition, its tree included ([] for a run of stances)")
      .def_prop_ro("failed", &RunResult::failed)
      .def_prop_ro("q", &postureRows, "every posture's q, one row each: (postures, nq)")
      .def("to_json", &resultToJson, "result.json's text")
      .def("__getstate__", &resultToJson)
      .def("__setstate__", [](RunResult& r, const std::string& text) {
        new (&r) RunResult(resultFromJson(text, "pickle"));
      });

  m.def(
      "run_scenario",
      [](const LoadedScenario& scenario, const std::string& method, std::optional<int> repetitions,
         std::optional<std::uint64_t> seed, int jobs, const nb::kwargs& parameters) {
        const RunOptions o =
            runOptions(method, repetitions, seed, jobs, parameters, "run_scenario");
        return cancellable(
            [&](const CancellationToken* cancel) { return runScenario(scenario, o, {}, cancel); });
      },
      "scenario"_a, nb::kw_only(), "method"_a = "nspg", "repetitions"_a = nb::none(),
      "seed"_a = nb::none(), "jobs"_a = 1, "parameters"_a,
      "`nspg run`: the scenario's postures, repetition r seeded seed + r; `jobs` repetitions at "
      "once (0: one per core); the other keywords override parameters (any key of "
      "nspg.Parameters). Ctrl-C stops it (KeyboardInterrupt).");

  m.def(
      "plan",
      [](const LoadedScenario& scenario, const std::string& method, std::optional<int> repetitions,
         std::optional<std::uint64_t> seed, const nb::kwargs& parameters) {
        PlanOptions o;
        o.run = runOptions(method, repetitions, seed, 1, parameters, "plan", &o.planner);
        return cancellable(
            [&](const CancellationToken* cancel) { return planScenario(scenario, o, {}, cancel); });
      },
      "scenario"_a, nb::kw_only(), "method"_a = "nspg", "repetitions"_a = nb::none(),
      "seed"_a = nb::none(), "parameters"_a,
      "`nspg plan`: stances planned with OMPL, every motion a generator call (`method`: nspg "
      "or constrained-ik); the other keywords override the planner's keys (planner='est', "
      "time_limit=60, max_calls=500, ...: `nspg schema planner`) and the parameters.");

  nb::class_<Pipeline>(
      m, "Pipeline",
      "The whole job, as `nspg run` / `nspg plan` do it: a scenario (or a problem) "
      "loaded, its postures generated or planned, the transitions checked, every "
      "output written.")
      .def(
          "__init__",
          [](Pipeline* self, const std::string& path, bool problem,
             std::optional<std::size_t> limit, std::optional<std::size_t> max_stances) {
            const ScenarioReadOptions read = readOptions(limit, max_stances);
            nb::gil_scoped_release release;
            new (self) Pipeline(problem ? Pipeline::fromProblem(path)
                                        : Pipeline::fromScenario(path, read));
          },
          "path"_a, nb::kw_only(), "problem"_a = false, "limit"_a = nb::none(),
          "max_stances"_a = nb::none(),
          "A scenario file (`problem=True`: a problem file, as a one-stance scenario).")
      .def_prop_ro(
          "scenario", [](const Pipeline& p) -> const LoadedScenario& { return p.scenario(); },
          nb::rv_policy::reference_internal)
      .def_prop_ro("warnings", &Pipeline::warnings)
      .def_prop_ro("plans", &Pipeline::plans, "the scenario has a planner: solve() plans")
      .def(
          "solve",
          [](Pipeline& p, const std::string& method, std::optional<int> repetitions,
             std::optional<std::uint64_t> seed, int jobs, int transitions,
             const nb::kwargs& parameters) {
            PipelineOptions& o = p.options();
            o.planner = {};
            o.run = runOptions(method, repetitions, seed, jobs, parameters, "Pipeline.solve",
                               &o.planner);
            o.transition_repetitions = transitions;
            p.validate();
            RunResult r = cancellable([&](const CancellationToken* cancel) {
              p.setCancel(cancel);
              try {
                RunResult out = p.solve();
                p.setCancel(nullptr);
                return out;
              } catch (...) {
                p.setCancel(nullptr);
                throw;
              }
            });
            return r;
          },
          nb::kw_only(), "method"_a = "nspg", "repetitions"_a = nb::none(), "seed"_a = nb::none(),
          "jobs"_a = 1, "transitions"_a = 1, "parameters"_a,
          "Generates (or plans, for a planning scenario), then checks and repairs the first "
          "`transitions` repetitions' transitions; the result. The other keywords override "
          "the planner's keys (as for plan) and the parameters (any key of nspg.Parameters). "
          "Ctrl-C stops it.")
      .def(
          "write",
          [](const Pipeline& p, const std::string& dir) {
            PipelineFiles f;
            {
              nb::gil_scoped_release release;
              f = p.write(dir);
            }
            nb::dict out;
            out["result"] = f.result;
            out["trajectory_json"] = f.trajectory_json;
            out["trajectory_csv"] = f.trajectory_csv;
            out["viewer"] = f.viewer;
            out["warnings"] = f.warnings;
            return out;
          },
          "dir"_a,
          "result.json, trajectory.json/.csv (when transitions were checked) and the viewer page "
          "in `dir`; their paths ('' when not written) and the warnings.");

  m.def(
      "read_result",
      [](const std::string& path) {
        nb::gil_scoped_release release;
        return readResultFile(path);
      },
      "path"_a, "A result.json (nspg.Error names the file and key at fault).");
  m.def(
      "write_result",
      [](const RunResult& result, const std::string& path) {
        nb::gil_scoped_release release;
        writeResultFile(result, path);
      },
      "result"_a, "path"_a, "Writes result.json whole or not at all.");
  m.def("result_from_json", &resultFromJson, "text"_a, "source"_a = "<text>");
  m.def(
      "merge_results",
      [](std::vector<RunResult> pieces) {
        nb::gil_scoped_release release;
        return mergeResults(std::move(pieces));
      },
      "pieces"_a,
      "Pieces of one run (consecutive seeds) as the result of one run over all their seeds.");
}

}  // namespace nspg::python
