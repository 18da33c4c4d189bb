#include "nspg/trajectory/trajectory.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/cubic_segment.hpp"

namespace nspg {

namespace {

/// The free-flyer's twist Δ over its limits: max(‖Δp‖ / v̄, ‖Δθ‖ / ω̄), s.
double baseTime(const Eigen::VectorXd& delta, const TrajectoryOptions& options) {
  return std::max(delta.head<3>().norm() / options.base_linear_velocity,
                  delta.segment<3>(3).norm() / options.base_angular_velocity);
}

}  // namespace

double segmentDuration(const RobotModel& robot, const Eigen::VectorXd& q0,
                       const Eigen::VectorXd& q1, const TrajectoryOptions& options) {
  if (!(options.base_linear_velocity > 0 && options.base_angular_velocity > 0))
    throw Error("trajectory: the base's velocity limits must be positive");
  double T = minimumCubicDuration(robot, q0, q1, options.duration_factor);
  if (robot.rootJoint() == RootJoint::FreeFlyer) {
    Eigen::VectorXd delta;
    difference(robot, q0, q1, delta);
    T = std::max(T, options.duration_factor * 1.5 * baseTime(delta, options));
  }
  return T;
}

double sampleInterval(const RobotModel& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                      const TrajectoryOptions& options) {
  Eigen::VectorXd delta;
  difference(robot, q0, q1, delta);
  const Eigen::VectorXd& vmax = robot.velocityLimits();
  double dt = 0;
  for (int k = 0; k < robot.nv(); ++k)  // the root joint's limits are +∞
    if (std::isfinite(vmax[k]) && vmax[k] > 0) dt = std::max(dt, std::abs(delta[k]) / vmax[k]);
  if (robot.rootJoint() == RootJoint::FreeFlyer) dt = std::max(dt, baseTime(delta, options));
  return options.duration_factor * dt;
}

Trajectory interpolatePostures(const RobotModel& robot,
                               const std::vector<Eigen::VectorXd>& postures,
                               const TrajectoryOptions& options) {
  if (!(std::isfinite(options.rate) && options.rate > 0))
    throw Error("trajectory: rate must be positive, got " + std::to_string(options.rate));
  Trajectory out;
  if (postures.empty()) return out;
  for (std::size_t i = 0; i < postures.size(); ++i)
    validateConfiguration(robot, postures[i], "trajectory: posture " + std::to_string(i));
  out.times.push_back(0);
  out.q.push_back(postures[0]);
  out.posture_times.push_back(0);
  const double dt = 1.0 / options.rate;
  for (std::size_t i = 1; i < postures.size(); ++i) {
    const double T = segmentDuration(robot, postures[i - 1], postures[i], options);
    const CubicSegment segment(robot, postures[i - 1], postures[i], T);
    const double t0 = out.times.back();
    const long n = static_cast<long>(std::ceil(T / dt - 1e-9));  // samples after t0, the end last
    Eigen::VectorXd q;
    for (long k = 1; k < n; ++k) {
      segment.configuration(k * dt, q);
      out.times.push_back(t0 + k * dt);
      out.q.push_back(q);
    }
    if (T > 0) {
      out.times.push_back(t0 + T);
      out.q.push_back(postures[i]);
    }
    out.posture_times.push_back(t0 + T);
  }
  return out;
}

std::vector<std::string> configurationNames(const RobotModel& robot) {
  std::vector<std::string> names;
  const auto& joints = robot.jointNames();
  const auto& nq = robot.jointNq();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (j == 0 && robot.rootJoint() == RootJoint::FreeFlyer) {
      for (const char* c : {"x", "y", "z", "qx", "qy", "qz", "qw"})
        names.push_back(std::string("base_") + c);
    } else if (nq[j] == 1) {
      names.push_back(joints[j]);
    } else if (nq[j] == 2) {
      names.push_back(joints[j] + "_cos");
      names.push_back(joints[j] + "_sin");
    } else {
      for (int k = 0; k < nq[j]; ++k) names.push_back(joints[j] + "_" + std::to_string(k));
    }
  }
  return names;
}

}  // namespace nspg
