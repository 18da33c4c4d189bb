// `nspg check FILE [--json]`: checks the problem's q as it is against its stance: contact
// errors, joint limits, centroidal statics, collisions. Answers "why is this posture rejected?".

#include <cmath>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "loaded_problem.hpp"
#include "posture_json.hpp"

namespace nspg::cli {

void addCheckCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Check a problem's q against its stance and environment");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "problem file (YAML)")->required();
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([file, json]() {
    const LoadedProblem loaded = loadProblemPrintingWarnings(*file);
    const ProblemFile& problem = loaded.file;
    const Robot& robot = *loaded.robot;
    const Eigen::VectorXd& q = loaded.q;
    const Environment& env = *loaded.environment;
    const PostureCheck c =
        checkPosture(robot, &env, problem.stance, problem.stance, q, problem.parameters.check);
    if (*json) {
      Json j;
      addCheckJson(j, problem.stance, problem.stance, c);
      addTorqueJson(j, c, problem.parameters.check.statics.torque_limits);
      std::cout << j.dump(2) << "\n";
      if (!c.feasible) throw CLI::RuntimeError(1);
      return;
    }
    std::cout << (c.feasible ? "feasible" : "NOT feasible: " + c.reasons) << "\n"
              << std::scientific << std::setprecision(2) << "contacts     "
              << (c.contacts_met ? "met" : "NOT met") << "\n";
    for (std::size_t i = 0; i < c.contacts.size(); ++i) {
      const auto& r = c.contacts[i];
      std::cout << "  " << std::left << std::setw(24) << r.frame << " " << r.position << " m  "
                << r.orientation << " rad  wrench";
      if (c.statics.solved)
        for (int k = 0; k < c.statics.wrenches[i].size(); ++k)
          std::cout << " " << std::fixed << std::setprecision(1) << c.statics.wrenches[i][k];
      std::cout << std::scientific << std::setprecision(2) << "\n";
    }
    std::cout << "joint limits " << (c.joint_limits_ok ? "ok" : "CROSSED") << ", worst margin "
              << c.joint_limit_margin << (c.worst_joint.empty() ? "" : " (" + c.worst_joint + ")")
              << "\n"
              << "statics      " << (c.statics.stable ? "stable" : "NOT stable")
              << ", residual force " << c.statics.force_residual << ", moment "
              << c.statics.moment_residual << " m"
              << (c.statics.reason.empty() ? "" : " (" + c.statics.reason + ")") << "\n"
              << "torques      ";
    if (!std::isfinite(c.torque_ratio))
      std::cout << "not computed (statics QP not solved)";
    else if (c.torque_joint.empty())
      std::cout << "no joint has an effort limit";
    else
      std::cout << "worst |tau|/tau_max " << std::fixed << std::setprecision(3) << c.torque_ratio
                << " (" << c.torque_joint << ")" << std::scientific << std::setprecision(2);
    std::cout << (problem.parameters.check.statics.torque_limits
                      ? ", effort limits enforced"
                      : ", effort limits not enforced (parameters.torque_limits: false)")
              << "\n"
              << "collisions   " << (c.collision_free ? "none" : "");
    for (const auto& p : c.collisions.pairs) std::cout << " " << p.first << "-" << p.second;
    std::cout << "\n";
    if (!c.feasible) throw CLI::RuntimeError(1);
  });
}

}  // namespace nspg::cli
