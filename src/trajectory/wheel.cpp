#include "nspg/trajectory/wheel.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>

#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"

namespace nspg {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A steering axis within 45° of the vertical at q (a leg turned in tilts it by some degrees),
// a rolling axis perpendicular to it (a relation of the two joints, the same at every q).
constexpr double kUpright = 0.7;        // |cos| between a steering axis and the vertical
constexpr double kPerpendicular = 0.1;  // |cos| between the rolling and steering axes, at most

double wrap(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

/// World axes and origins of every joint at q.
struct Axes {
  pinocchio::Data data;
  pinocchio::Data::Matrix6x J;
  Axes(const pinocchio::Model& model, const Eigen::VectorXd& q) : data(model), J(6, model.nv) {
    J.setZero();
    pinocchio::computeJointJacobians(model, data, q);
    pinocchio::updateFramePlacements(model, data);
  }
  /// The world axis of a one-dof joint: the angular part of its Jacobian column.
  Eigen::Vector3d axis(const pinocchio::Model& model, pinocchio::JointIndex j) {
    pinocchio::getJointJacobian(model, data, j, pinocchio::LOCAL_WORLD_ALIGNED, J);
    return J.col(model.joints[j].idx_v()).tail<3>().normalized();
  }
};

bool revolute1(const pinocchio::Model& model, pinocchio::JointIndex j) {
  const std::string s = model.joints[j].shortname();
  return model.joints[j].nv() == 1 && model.joints[j].nq() == 1 &&
         s.find("JointModelR") == 0;  // JointModelRX/RY/RZ, JointModelRevoluteUnaligned
}

}  // namespace

std::vector<WheelJoints> findWheels(const RobotModel& robot, const Stance& stance,
                                    const Eigen::VectorXd& q) {
  validateConfiguration(robot, q, "wheels: q");
  const auto& model = pinocchioModel(robot);
  Axes at(model, q);
  const auto& unbounded = robot.unboundedRevoluteJoints();
  std::vector<WheelJoints> out;
  for (const auto& c : stance.contacts) {
    const int f = robot.frameId(c.frame);
    const pinocchio::JointIndex steer = model.frames[static_cast<std::size_t>(f)].parentJoint;
    if (steer == 0 || !revolute1(model, steer)) continue;
    const Eigen::Vector3d s_axis = at.axis(model, steer);
    if (std::abs(s_axis.z()) < kUpright) continue;
    // the rolling joint: an unbounded revolute child of the steering joint, axis horizontal
    for (pinocchio::JointIndex j = 1; j < model.joints.size(); ++j) {
      if (model.parents[j] != steer || !revolute1(model, j)) continue;
      if (std::find(unbounded.begin(), unbounded.end(), model.names[j]) == unbounded.end())
        continue;
      const Eigen::Vector3d a = at.axis(model, j);
      if (std::abs(a.dot(s_axis)) > kPerpendicular) continue;
      const Eigen::Vector3d p = at.data.oMf[static_cast<std::size_t>(f)].translation();
      const Eigen::Vector3d o = at.data.oMi[j].translation();
      WheelJoints w;
      w.contact_frame = c.frame;
      w.steering_joint = model.names[steer];
      w.rolling_joint = model.names[j];
      w.steering_q = model.joints[steer].idx_q();
      w.rolling_q = model.joints[j].idx_q();
      w.radius = ((p - o) - (p - o).dot(a) * a).norm();  // distance from the rolling axis
      out.push_back(w);
      break;
    }
  }
  return out;
}

WheelMove wheelMove(const RobotModel& robot, const WheelJoints& wheel, const Eigen::VectorXd& q,
                    const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  if (!(wheel.radius > 0)) throw Error("wheels: '" + wheel.contact_frame + "' has no radius");
  validateConfiguration(robot, q, "wheels: q");
  const auto& model = pinocchioModel(robot);
  Axes at(model, q);
  const auto steer = static_cast<pinocchio::JointIndex>(model.getJointId(wheel.steering_joint));
  const auto roll = static_cast<pinocchio::JointIndex>(model.getJointId(wheel.rolling_joint));
  const Eigen::Vector3d s = at.axis(model, steer), a = at.axis(model, roll);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  WheelMove m;
  const Eigen::Vector2d d = (to - from).head<2>();
  m.distance = d.norm();
  m.steer = q[wheel.steering_q];
  if (m.distance < 1e-12) return m;
  const Eigen::Vector3d t = a.cross(n);  // where α > 0 rolls the contact
  const double heading = std::atan2(t.y(), t.x());
  const double phi = std::atan2(d.y(), d.x());  // Eq. 24, in the world
  // A turn δ of the steering joint turns the heading by δ·sign(s_z).
  const double sign = s.z() >= 0 ? 1.0 : -1.0;
  const double lo = model.lowerPositionLimit[wheel.steering_q];
  const double hi = model.upperPositionLimit[wheel.steering_q];
  bool found = false;
  // The heading after a turn δ about the (nearly vertical) steering axis s.
  auto headingAfter = [&](double delta) {
    const Eigen::Vector3d t2 = (Eigen::AngleAxisd(delta, s) * a).cross(n);
    return std::atan2(t2.y(), t2.x());
  };
  for (double backward : {0.0, 1.0}) {
    const double want = phi + backward * kPi;
    double turn = sign * wrap(want - heading);
    for (int k = 0; k < 8; ++k) turn += sign * wrap(want - headingAfter(turn));  // s tilted
    turn = wrap(turn);
    const double target = q[wheel.steering_q] + turn;
    if (target < lo || target > hi) continue;
    if (!found || std::abs(turn) < std::abs(m.turn)) {
      m.turn = turn;
      m.steer = target;
      m.roll = (backward > 0 ? -1.0 : 1.0) * m.distance / wheel.radius;  // Eq. 25
      found = true;
    }
  }
  m.feasible = found;
  return m;
}

}  // namespace nspg
