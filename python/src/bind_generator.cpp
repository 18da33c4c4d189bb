// The generator (generate, check, project), its parameters and results, problem files and
// batches. Every call that searches runs without the GIL and stops on Ctrl-C (cancellable).

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

#include "bindings.hpp"
#include "cancellable.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/generator/posture_check.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/run/batch.hpp"
#include "nspg/run/problem_run.hpp"
#include "schema_values.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace nspg::python {
namespace {

// The stability stance argument: None means the stance itself.
const Stance* orSelf(const std::optional<Stance>& s) { return s ? &*s : nullptr; }

// One NSPG call of a problem; nspg.Cancelled when its token stopped it.
PostureResult generateChecked(const LoadedProblem& problem, const CancellationToken* cancel) {
  PostureResult r = generateProblem(problem, cancel);
  if (r.cancelled) throw Cancelled(cancel ? cancel->signal() : 0);
  return r;
}

}  // namespace

void bindGenerator(nb::module_& m) {
  nb::class_<NSPGParameters> parameters(
      m, "Parameters",
      "The NSPG's parameters, the keys of a file's `parameters` (docs/problem-format.md): "
      "Parameters(timeout=0, max_iterations=400, ...).");
  parameters
      .def(
          "__init__",
          [](NSPGParameters* p, const nb::kwargs& kwargs) {
            NSPGParameters out;
            for (auto [k, v] : kwargs) {
              if (v.is_none()) continue;
              const std::string key = nb::cast<std::string>(k);
              const auto* f = schema::parameters().find(key);
              if (!f) throw Error("Parameters: no parameter '" + key + "'");
              const std::string where = "Parameters(" + key + "=...)";
              f->set(out, schema::checked(*f, fromPython(v, where), where));
            }
            new (p) NSPGParameters(out);
          },
          "A record of the defaults, the keywords' keys set.")
      .def("to_dict",
           [](const NSPGParameters& p) {
             nb::dict d;
             for (const auto& f : schema::parameters().fields)
               d[f.key.c_str()] = toPython(f.get(p));
             return d;
           })
      .def("__repr__", [](const NSPGParameters& p) {
        std::string s = "nspg.Parameters(";
        for (const auto& f : schema::parameters().fields)
          s += (s.back() == '(' ? "" : ", ") + f.key + "=" + schema::toText(f.get(p));
        return s + ")";
      });
  defSchemaProperties(parameters, schema::parameters(), "Parameters");

  nb::class_<FailureCounts>(m, "FailureCounts")
      .def_ro("collision", &FailureCounts::collision)
      .def_ro("stability", &FailureCounts::stability)
      .def_ro("ik", &FailureCounts::ik)
      .def_ro("failed_candidates", &FailureCounts::failed_candidates);

  nb::class_<ContactResidual>(m, "ContactResidual")
      .def_ro("frame", &ContactResidual::frame)
      .def_ro("position", &ContactResidual::position)
      .def_ro("orientation", &ContactResidual::orientation);

  nb::class_<PostureCheck>(m, "PostureCheck", "Every check of a posture.")
      .def_ro("feasible", &PostureCheck::feasible)
      .def_ro("contacts_met", &PostureCheck::contacts_met)
      .def_ro("contacts", &PostureCheck::contacts)
      .def_ro("worst_position", &PostureCheck::worst_position)
      .def_ro("worst_orientation", &PostureCheck::worst_orientation)
      .def_ro("joint_limits_ok", &PostureCheck::joint_limits_ok)
      .def_ro("collision_free", &PostureCheck::collision_free)
      .def_prop_ro("stable", [](const PostureCheck& c) { return c.statics.stable; })
      .def_prop_ro("wrenches", [](const PostureCheck& c) { return c.statics.wrenches; })
      .def_ro("com", &PostureCheck::com)
      .def_prop_ro("colliding_pairs",
                   [](const PostureCheck& c) {
                     std::vector<std::string> out;
                     for (const auto& p : c.collisions.pairs)
                       out.push_back(p.first + "-" + p.second);
                     return out;
                   })
      .def_ro("reasons", &PostureCheck::reasons);

  nb::class_<PostureResult>(m, "PostureResult", "One NSPG call's result; q a numpy array (nq,).")
      .def_ro("success", &PostureResult::success)
      .def_ro("cancelled", &PostureResult::cancelled)
      .def_ro("q", &PostureResult::q)
      .def_ro("time_s", &PostureResult::time_s)
      .def_ro("iterations", &PostureResult::iterations)
      .def_ro("failures", &PostureResult::failures)
      .def_ro("check", &PostureResult::check)
      .def_ro("message", &PostureResult::message)
      .def_ro("ik_calls", &PostureResult::ik_calls)
      .def_ro("cs_calls", &PostureResult::cs_calls)
      .def_ro("cc_calls", &PostureResult::cc_calls)
      .def("__repr__", [](const PostureResult& r) {
        return std::string("<nspg.PostureResult ") + (r.success ? "success" : "failed") + ", " +
               std::to_string(r.iterations) + " iterations>";
      });

  nb::class_<PostureGenerator>(m, "Generator",
                               "The NSPG (Algorithm 1) for a robot in an environment.")
      .def(
          "__init__",
          [](PostureGenerator* g, const Robot& robot, const Environment* environment,
             const NSPGParameters& parameters) {
            new (g) PostureGenerator(robot, environment, parameters);
          },
          "robot"_a, "environment"_a.none() = nb::none(), "parameters"_a = NSPGParameters(),
          nb::keep_alive<1, 2>(), nb::keep_alive<1, 3>())
      .def(
          "generate",
          [](PostureGenerator& g, const Stance& stance, const Eigen::VectorXd& q_prev,
             const std::optional<Stance>& stability_stance) {
            return cancellable([&](const CancellationToken* cancel) {
              PostureResult r = g.generate(stance, q_prev, orSelf(stability_stance), cancel);
              if (r.cancelled) throw Cancelled(cancel->signal());
              return r;
            });
          },
          "stance"_a, "q_prev"_a, "stability_stance"_a = nb::none(),
          "NSPG(q_prev, σ): a feasible posture near q_prev, stable on stability_stance "
          "(None: the stance).")
      .def_prop_rw(
          "parameters", [](const PostureGenerator& g) { return g.parameters(); },
          [](PostureGenerator& g, const NSPGParameters& p) { g.parameters() = p; });

  m.def(
      "check",
      [](const Robot& robot, const Environment* environment, const Stance& stance,
         const Eigen::VectorXd& q, const std::optional<Stance>& stability_stance) {
        nb::gil_scoped_release release;
        return checkPosture(robot, environment, stance,
                            stability_stance ? *stability_stance : stance, q);
      },
      "robot"_a, "environment"_a.none(), "stance"_a, "q"_a, "stability_stance"_a = nb::none(),
      "Every check of q on a stance (contacts, joint limits, collisions, statics).");

  nb::class_<IKResult>(m, "IKResult")
      .def_ro("q", &IKResult::q)
      .def_ro("converged", &IKResult::converged)
      .def_ro("contacts_met", &IKResult::contacts_met)
      .def_ro("iterations", &IKResult::iterations)
      .def_ro("residuals", &IKResult::residuals)
      .def_ro("worst_position", &IKResult::worst_position)
      .def_ro("worst_orientation", &IKResult::worst_orientation)
      .def_ro("message", &IKResult::message);

  m.def(
      "project",
      [](const Robot& robot, const Stance& stance, const Eigen::VectorXd& q,
         const std::optional<Eigen::VectorXd>& reference) {
        validateConfiguration(robot, q, "q");
        if (reference) validateConfiguration(robot, *reference, "reference");
        nb::gil_scoped_release release;
        HierarchicalIK ik(robot);
        return IKResult(ik.solve(stance, q, reference ? *reference : q));
      },
      "robot"_a, "stance"_a, "q"_a, "reference"_a = nb::none(),
      "solveIK(σ, q, reference): q projected onto the stance's contacts (hierarchical IK, "
      "`nspg project`).");

  nb::class_<LoadedProblem>(m, "Problem", "A problem file loaded (load_problem).")
      .def_prop_ro("path", [](const LoadedProblem& p) { return p.file.path; })
      .def_prop_ro(
          "robot", [](const LoadedProblem& p) -> const Robot& { return *p.robot; },
          nb::rv_policy::reference_internal)
      .def_prop_ro(
          "environment",
          [](const LoadedProblem& p) -> const Environment& { return *p.environment; },
          nb::rv_policy::reference_internal)
      .def_rw("q", &LoadedProblem::q)
      .def_prop_rw(
          "stance", [](const LoadedProblem& p) { return p.file.stance; },
          [](LoadedProblem& p, const Stance& s) { p.file.stance = s; })
      .def_rw("parameters", &LoadedProblem::parameters)
      .def_prop_ro("warnings",
                   [](const LoadedProblem& p) {
                     std::vector<std::string> w = p.file.warnings;
                     w.insert(w.end(), p.warnings.begin(), p.warnings.end());
                     return w;
                   })
      .def("__copy__", [](const LoadedProblem& p) { return p; });

  m.def(
      "load_problem",
      [](const std::string& path) {
        nb::gil_scoped_release release;
        return loadProblem(path);
      },
      "path"_a,
      "Reads a problem file (docs/problem-format.md); nspg.Error names the file, line "
      "and key at fault.");

  m.def(
      "generate",
      [](const LoadedProblem& problem, std::optional<std::uint64_t> seed, const nb::kwargs& kw) {
        LoadedProblem p = problem;
        overridesFrom(kw, "generate").apply(p.parameters);
        if (seed) p.parameters.seed = *seed;
        return cancellable(
            [&](const CancellationToken* cancel) { return generateChecked(p, cancel); });
      },
      "problem"_a, nb::kw_only(), "seed"_a = nb::none(), "kwargs"_a,
      "NSPG on a problem (`nspg generate FILE`), its parameters overridden by the keywords "
      "(any key of nspg.Parameters: max_iterations=400, timeout=0, strategy='directed', ...).");

  m.def(
      "generate_batch",
      [](const std::vector<LoadedProblem>& problems, const std::vector<std::uint64_t>& seeds,
         int threads) {
        if (threads < 0)
          throw Error("generate_batch: threads must be at least 0, got " + std::to_string(threads));
        return cancellable([&](const CancellationToken* cancel) {
          return generateBatch(problems, seeds, threads, cancel);
        });
      },
      "problems"_a, "seeds"_a = std::vector<std::uint64_t>{}, "threads"_a = 0,
      "Every problem with every seed on `threads` threads (0: one per core); results "
      "problem-major. Identical for any thread count with timeout 0 and a budget.");
}

}  // namespace nspg::python
