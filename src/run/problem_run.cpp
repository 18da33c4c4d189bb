#include "nspg/run/problem_run.hpp"

#include <filesystem>

#include "nspg/core/error.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

LoadedProblem loadProblem(const std::string& path) {
  LoadedProblem p;
  p.file = readProblemFile(path);
  auto robot = std::make_shared<const Robot>(p.file.robot);
  p.q = problemConfiguration(p.file, *robot);
  validateProblemStance(p.file, *robot);
  p.environment = std::make_shared<const Environment>(problemEnvironment(p.file));
  p.parameters = p.file.parameters;
  p.warnings = p.file.warnings;
  for (const auto& w : stanceWarnings(p.file.stance, *robot))
    p.warnings.push_back(p.file.path + ": " + w);
  p.robot = std::move(robot);
  return p;
}

PostureResult generateProblem(const LoadedProblem& problem, const CancellationToken* cancel) {
  if (!problem.robot || !problem.environment)
    throw Error("generateProblem: the problem has no robot or environment (use loadProblem)");
  PostureGenerator generator(*problem.robot, problem.environment.get(), problem.parameters);
  return generator.generate(problem.file.stance, problem.q, nullptr, cancel);
}

LoadedScenario loadProblemScenario(const std::string& path) {
  ProblemFile file = readProblemFile(path);
  Robot robot(file.robot);
  Eigen::VectorXd q = problemConfiguration(file, robot);
  validateProblemStance(file, robot);
  Environment environment = problemEnvironment(file);
  Scenario sc;
  sc.path = file.path;
  sc.name = std::filesystem::path(file.path).stem().string();
  sc.description = "problem file " + file.path + ": its stance from its q";
  sc.robot = file.robot;
  sc.start_values = q;
  sc.obstacles = file.obstacles;
  sc.stances = {file.stance};
  sc.stance_keys = {"stance"};
  sc.stance_contact_lines = {file.contact_lines};
  sc.parameters = file.parameters;
  sc.seed = file.parameters.seed;
  sc.warnings = file.warnings;
  std::vector<std::string> warnings;
  for (const auto& w : stanceWarnings(file.stance, robot)) warnings.push_back(file.path + ": " + w);
  return LoadedScenario{std::move(sc), std::move(robot), std::move(environment), std::move(q),
                        std::move(warnings)};
}

}  // namespace nspg
