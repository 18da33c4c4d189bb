// `nspg generate FILE [--json] [--seed S] [--PARAMETER VALUE ...]`: runs the NSPG on a problem
// file; its q is the seed posture q_{i-1}.

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "loaded_problem.hpp"
#include "nspg/core/input_limits.hpp"
#include "posture_json.hpp"
#include "search_options.hpp"
#include "signals.hpp"

namespace nspg::cli {

void addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate a feasible posture (NSPG) for a problem");
  struct Opts {
    std::string file;
    bool json = false;
    SearchOptions search;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("file", o->file, "problem file (YAML)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  o->search.add(cmd, "random seed (overrides parameters.seed)");
  cmd->callback([o]() {
    const auto seed = o->search.seedValue();
    const schema::ParameterOverrides overrides = o->search.overrides();
    const LoadedProblem loaded = loadProblemPrintingWarnings(o->file);
    const ProblemFile& problem = loaded.file;
    const Robot& robot = *loaded.robot;
    const Eigen::VectorXd& q = loaded.q;
    const Environment& env = *loaded.environment;
    NSPGParameters params = problem.parameters;
    overrides.apply(params);
    if (seed) params.seed = *seed;
    // The handlers before the warning that says Ctrl-C stops the search.
    const CancellationToken* cancel = cancelOnSignals();
    if (const auto w = limits::budgetWarning(params.timeout, params.max_iterations))
      std::cerr << "nspg: warning: " << *w << " (Ctrl-C stops it)\n";
    PostureGenerator nspg(robot, &env, params);
    const PostureResult r = nspg.generate(problem.stance, q, nullptr, cancel);
    if (r.cancelled) throw Cancelled(cancel->signal());
    if (o->json) {
      Json j;
      j["success"] = r.success;
      j["q"] = vectorJson(r.q);
      j["time_s"] = r.time_s;
      j["iterations"] = r.iterations;
      j["failures"] = {{"collision", r.failures.collision},
                       {"stability", r.failures.stability},
                       {"ik", r.failures.ik},
                       {"failed_candidates", r.failures.failed_candidates}};
      j["wrenches"] = r.success ? wrenchesJson(problem.stance, r.check.statics) : Json::array();
      j["message"] = r.message;
      Json check;
      addCheckJson(check, problem.stance, problem.stance, r.check);
      j["check"] = check;
      std::cout << j.dump(2) << "\n";
      if (!r.success) throw CLI::RuntimeError(1);
      return;
    }
    std::cout << (r.success ? "success" : "FAILED") << " in " << std::fixed << std::setprecision(4)
              << r.time_s << " s, " << r.iterations
              << " iterations (failed candidates: " << r.failures.collision << " collision, "
              << r.failures.stability << " stability, " << r.failures.ik << " IK)\n";
    if (!r.success) std::cout << r.message << "\n";
    std::cout << std::defaultfloat << std::setprecision(9) << "q";
    for (int i = 0; i < r.q.size(); ++i) std::cout << " " << r.q[i];
    std::cout << "\n";
    if (!r.success) throw CLI::RuntimeError(1);
  });
}

}  // namespace nspg::cli
