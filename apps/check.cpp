// `nspg check FILE [--json]`: checks the problem's q as it is against its stance: contact
// errors, joint limits, centroidal statics. Answers "why is this posture rejected?".

#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "json_output.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/statics/centroidal_statics.hpp"

namespace nspg::cli {

void addCheckCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Check a problem's q against its stance");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "problem file (YAML)")->required();
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([file, json]() {
    const ProblemFile problem = readProblemFile(*file);
    const RobotModel robot(problem.robot);
    const Eigen::VectorXd q = problemConfiguration(problem, robot);
    validateProblemStance(problem, robot);

    HierarchicalIK ik(robot);
    const IKResult& contacts = ik.evaluate(problem.stance, q);
    int worst_joint = -1;
    const double margin = JointLimitsConstraint::limitMargin(robot, q, &worst_joint);
    RobotData data(robot);
    const Eigen::Vector3d com = centerOfMass(robot, data, q);
    CentroidalStatics statics(robot.mass());
    const StaticsResult& st = statics.solve(problem.stance, com);
    const bool limits_ok = margin >= 0;

    if (*json) {
      Json j;
      auto list = Json::array();
      for (std::size_t i = 0; i < contacts.residuals.size(); ++i) {
        const auto& c = contacts.residuals[i];
        list.push_back({{"frame", c.frame},
                        {"type", toString(problem.stance.contacts[i].type)},
                        {"position_error", c.position},
                        {"orientation_error", c.orientation},
                        {"wrench", st.solved ? vectorJson(st.wrenches[i]) : Json(nullptr)}});
      }
      j["contacts"] = list;
      j["contacts_met"] = contacts.contacts_met;
      j["joint_limits_ok"] = limits_ok;
      j["joint_limit_margin"] = number(margin);
      j["joint_limit_worst_joint"] =
          worst_joint >= 0 ? Json(robot.jointNames()[worst_joint]) : Json(nullptr);
      j["com"] = vectorJson(com);
      j["stable"] = st.stable;
      j["statics_residual"] = {{"force", st.force_residual}, {"moment", st.moment_residual}};
      j["statics_reason"] = st.reason;
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::cout << std::scientific << std::setprecision(2);
    std::cout << "contacts     " << (contacts.contacts_met ? "met" : "NOT met") << "\n";
    for (std::size_t i = 0; i < contacts.residuals.size(); ++i) {
      const auto& c = contacts.residuals[i];
      std::cout << "  " << std::left << std::setw(24) << c.frame << " " << c.position << " m  "
                << c.orientation << " rad  wrench";
      if (st.solved)
        for (int k = 0; k < st.wrenches[i].size(); ++k)
          std::cout << " " << std::fixed << std::setprecision(1) << st.wrenches[i][k];
      std::cout << std::scientific << std::setprecision(2) << "\n";
    }
    std::cout << "joint limits " << (limits_ok ? "ok" : "CROSSED") << ", worst margin " << margin
              << (worst_joint >= 0 ? " (" + robot.jointNames()[worst_joint] + ")" : "") << "\n"
              << "statics      " << (st.stable ? "stable" : "NOT stable") << ", residual force "
              << st.force_residual << ", moment " << st.moment_residual << " m"
              << (st.reason.empty() ? "" : " (" + st.reason + ")") << "\n";
  });
}

}  // namespace nspg::cli
