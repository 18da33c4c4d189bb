// `nspg project FILE [--json]`: solveIK of the problem's q onto its stance (q is the seed and
// the postural reference).

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "json_output.hpp"
#include "loaded_problem.hpp"
#include "nspg/ik/hierarchical_ik.hpp"

namespace nspg::cli {

void addProjectCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("project", "Project a problem's q onto its stance (hierarchical IK)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "problem file (YAML)")->required();
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([file, json]() {
    const LoadedProblem loaded = loadProblemPrintingWarnings(*file);
    const ProblemFile& problem = loaded.file;
    const Robot& robot = *loaded.robot;
    const Eigen::VectorXd& q = loaded.q;
    HierarchicalIK ik(robot);
    const IKResult& r = ik.solve(problem.stance, q, q);
    if (*json) {
      Json j;
      j["q"] = vectorJson(r.q);
      j["ik_residual"] = {{"position", r.worst_position}, {"orientation", r.worst_orientation}};
      auto contacts = Json::array();
      for (const auto& c : r.residuals)
        contacts.push_back(
            {{"frame", c.frame}, {"position", c.position}, {"orientation", c.orientation}});
      j["contacts"] = contacts;
      j["iterations"] = r.iterations;
      j["converged"] = r.converged;
      j["message"] = r.message;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << (r.converged ? "converged" : "NOT converged") << " after " << r.iterations
              << " iterations" << (r.message.empty() ? "" : ": " + r.message) << "\n"
              << std::scientific << std::setprecision(2) << "ik residual  " << r.worst_position
              << " m, " << r.worst_orientation << " rad (worst contact)\n";
    for (const auto& c : r.residuals)
      std::cout << "  " << std::left << std::setw(24) << c.frame << " " << c.position << " m  "
                << c.orientation << " rad\n";
    std::cout << std::defaultfloat << std::setprecision(9) << "q";
    for (int i = 0; i < r.q.size(); ++i) std::cout << " " << r.q[i];
    std::cout << "\n";
  });
}

}  // namespace nspg::cli
