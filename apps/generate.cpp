// `nspg generate FILE [--json] [--seed S] [--max-iterations N] [--timeout T]`: runs the NSPG on
// a problem file; its q is the seed posture q_{i-1}.

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "loaded_problem.hpp"
#include "posture_json.hpp"

namespace nspg::cli {

void addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate a feasible posture (NSPG) for a problem");
  struct Opts {
    std::string file;
    bool json = false;
    long seed = -1, max_iterations = -2;
    double timeout = -1;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("file", o->file, "problem file (YAML)")->required();
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->add_option("--seed", o->seed, "random seed (overrides parameters.seed)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-iterations", o->max_iterations, "iteration budget (-1: none)");
  cmd->add_option("--timeout", o->timeout, "timeout T in seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o]() {
    const LoadedProblem loaded(o->file);
    const ProblemFile& problem = loaded.file;
    const RobotModel& robot = loaded.robot;
    const Eigen::VectorXd& q = loaded.q;
    const Environment env = problemEnvironment(problem);
    NSPGParameters params = problem.parameters;
    if (o->seed >= 0) params.seed = static_cast<std::uint64_t>(o->seed);
    if (o->max_iterations > -2) params.max_iterations = o->max_iterations;
    if (o->timeout >= 0) params.timeout = o->timeout;
    PostureGenerator nspg(robot, &env, params);
    const PostureResult r = nspg.generate(problem.stance, q);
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
  });
}

}  // namespace nspg::cli
