// Links the installed libnspg: loads CENTAURO by name, places a wheel at its reference posture.
#include <iostream>
#include <nspg/robot/kinematics.hpp>
#include <nspg/robot/robot_catalog.hpp>
#include <nspg/robot/robot_model.hpp>

int main() {
  const nspg::RobotModel robot(nspg::robotSource("centauro"));
  nspg::RobotData data(robot);
  const Eigen::VectorXd q = robot.referencePosture("homing_balanced");
  nspg::computeKinematics(robot, data, q);
  const Eigen::Isometry3d wheel = nspg::framePlacement(robot, data, robot.frameId("contact_1"));
  std::cout << robot.name() << " nq " << robot.nq() << " contact_1 z " << wheel.translation().z()
            << "\n";
  return robot.nq() == 46 && wheel.translation().z() < 0 ? 0 : 1;
}
