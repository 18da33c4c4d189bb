#include "nspg/io/run_result.hpp"

namespace nspg {

RobotDescription describeRobot(const RobotModel& m) {
  RobotDescription d;
  d.name = m.name();
  d.urdf = m.urdfPath();
  d.srdf = m.srdfPath();
  d.package_dirs = m.packageDirs();
  d.root_joint = toString(m.rootJoint());
  d.joint_names = m.jointNames();
  d.nq = m.nq();
  d.nv = m.nv();
  d.mass = m.mass();
  return d;
}

RobotSource robotSource(const RobotDescription& robot) {
  RobotSource s;
  s.name = robot.name;
  s.urdf = robot.urdf;
  s.srdf = robot.srdf;
  s.package_dirs = robot.package_dirs;
  s.lenient_srdf = true;
  return s;
}

int RunResult::failed() const {
  int n = 0;
  for (const auto& p : postures) n += p.result.success ? 0 : 1;
  return n;
}

bool PlannerSummary::goalReached() const {
  for (const auto& r : runs)
    if (!r.stats.goal_reached) return false;
  return !runs.empty();
}

}  // namespace nspg
