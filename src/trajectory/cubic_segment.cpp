#include "nspg/trajectory/cubic_segment.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg {

double minimumCubicDuration(const RobotModel& robot, const Eigen::VectorXd& q0,
                            const Eigen::VectorXd& q1, double factor) {
  if (!(std::isfinite(factor) && factor >= 1.0))
    throw Error("trajectory: the duration factor must be at least 1, got " +
                std::to_string(factor));
  validateConfiguration(robot, q0, "trajectory: the segment's start");
  validateConfiguration(robot, q1, "trajectory: the segment's end");
  Eigen::VectorXd delta;
  difference(robot, q0, q1, delta);
  const Eigen::VectorXd& vmax = robot.velocityLimits();
  double t = 0;
  for (int k = 0; k < robot.nv(); ++k)  // the root joint's limits are +∞
    if (std::isfinite(vmax[k]) && vmax[k] > 0) t = std::max(t, 1.5 * std::abs(delta[k]) / vmax[k]);
  return factor * t;
}

CubicSegment::CubicSegment(const RobotModel& robot, const Eigen::VectorXd& q0,
                           const Eigen::VectorXd& q1, double duration)
    : robot_(&robot), q0_(q0), q1_(q1), duration_(duration) {
  validateConfiguration(robot, q0, "trajectory: the segment's start");
  validateConfiguration(robot, q1, "trajectory: the segment's end");
  if (!(std::isfinite(duration) && duration >= 0))
    throw Error("trajectory: a segment's duration must be finite and non-negative, got " +
                std::to_string(duration));
  difference(robot, q0_, q1_, delta_);
}

void CubicSegment::configuration(double t, Eigen::VectorXd& q) const {
  if (t <= 0 && duration_ > 0) {
    q = q0_;
    return;
  }
  if (duration_ <= 0 || t >= duration_) {
    q = q1_;
    return;
  }
  integrate(*robot_, q0_, delta_, progress(t), q);
}

double CubicSegment::progress(double t) const {
  if (duration_ <= 0 || t >= duration_) return 1.0;
  if (t <= 0) return 0.0;
  const double tau = t / duration_;
  return tau * tau * (3.0 - 2.0 * tau);
}

void CubicSegment::velocity(double t, Eigen::VectorXd& v) const {
  if (duration_ <= 0 || t <= 0 || t >= duration_) {
    v.setZero(delta_.size());
    return;
  }
  const double tau = t / duration_;
  v.noalias() = (6.0 * tau * (1.0 - tau) / duration_) * delta_;
}

}  // namespace nspg
