#include "nspg/run/problem_run.hpp"

#include <filesystem>

#include "nspg/core/error.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

namespace {

/// A problem file read, its robot, q and environment loaded, its stance checked against the
/// robot: what loadProblem and loadProblemScenario hold, each in its own form.
struct ProblemParts {
  ProblemFile file;
  Robot robot;
  Eigen::VectorXd q;
  Environment environment;
  std::vector<std::string> warnings;  ///< the stance's, "FILE: ..."
};

ProblemParts loadParts(const std::string& path) {
  ProblemFile file = readProblemFile(path);
  Robot robot(file.robot);
  Eigen::VectorXd q = problemConfiguration(file, robot);
  validateProblemStance(file, robot);
  Environment environment = problemEnvironment(file);
  std::vector<std::string> warnings;
  for (std::size_t k = 0; k < file.stance.contacts.size(); ++k) {
    const std::string& frame = file.stance.contacts[k].frame;
    const std::string w = robot.contactWarning(file.stance.contacts[k]);
    if (!w.empty())
      warnings.push_back(file.path + ": contact " + std::to_string(k) + " (frame '" + frame +
                         "'): " + w);
  }
  return {std::move(file), std::move(robot), std::move(q), std::move(environment),
          std::move(warnings)};
}

}  // namespace

LoadedProblem loadProblem(const std::string& path) {
  ProblemParts parts = loadParts(path);
  LoadedProblem p;
  p.robot = std::make_shared<const Robot>(std::move(parts.robot));
  p.environment = std::make_shared<const Environment>(std::move(parts.environment));
  p.q = std::move(parts.q);
  p.parameters = parts.file.parameters;
  p.warnings = std::move(parts.warnings);
  p.file = std::move(parts.file);
  return p;
}

PostureResult generateProblem(const LoadedProblem& problem, const CancellationToken* cancel) {
  if (!problem.robot || !problem.environment)
    throw Error("generateProblem: the problem has no robot or environment (use loadProblem)");
  PostureGenerator generator(*problem.robot, problem.environment.get(), problem.parameters);
  return generator.generate(problem.file.stance, problem.q, nullptr, cancel);
}

LoadedScenario loadProblemScenario(const std::string& path) {
  ProblemParts parts = loadParts(path);
  const ProblemFile& file = parts.file;
  Scenario sc;
  sc.path = file.path;
  sc.name = std::filesystem::path(file.path).stem().string();
  sc.description = "problem file " + file.path + ": its stance from its q";
  sc.robot = file.robot;
  sc.start_values = parts.q;
  sc.obstacles = file.obstacles;
  sc.stances = {file.stance};
  sc.stance_keys = {"stance"};
  sc.stance_contact_lines = {file.contact_lines};
  sc.parameters = file.parameters;
  sc.seed = file.parameters.seed;
  sc.warnings = file.warnings;
  return LoadedScenario{std::move(sc),      std::move(parts.robot),    std::move(parts.environment),
                        std::move(parts.q), std::move(parts.warnings), /*place_start=*/false};
}

}  // namespace nspg
