#include "nspg/run/problem_run.hpp"

#include "nspg/error.hpp"
#include "nspg/stance.hpp"

namespace nspg {

LoadedProblem loadProblem(const std::string& path) {
  LoadedProblem p;
  p.file = readProblemFile(path);
  auto robot = std::make_shared<const RobotModel>(p.file.robot);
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

}  // namespace nspg
