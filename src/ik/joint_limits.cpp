#include "nspg/ik/joint_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "util/numeric.hpp"

namespace nspg {
namespace {}

JointLimitsConstraint::JointLimitsConstraint(const RobotModel& model)
    : lb_(model.nv()), ub_(model.nv()) {}

void JointLimitsConstraint::compute(const RobotModel& model, const Eigen::VectorXd& q, double dt,
                                    bool use_velocity_limits) {
  const auto& lo = model.lowerPositionLimits();
  const auto& hi = model.upperPositionLimits();
  const auto& vmax = model.velocityLimits();
  lb_.setConstant(-kInf);
  ub_.setConstant(kInf);
  const auto n = model.jointNames().size();
  for (std::size_t j = 0; j < n; ++j) {
    const int iq = model.jointIdxQ()[j], iv = model.jointIdxV()[j];
    const int nv = model.jointNv()[j];
    if (use_velocity_limits)
      for (int k = 0; k < nv; ++k) {
        const double step = vmax[iv + k] * dt;
        lb_[iv + k] = -step;
        ub_[iv + k] = step;
      }
    if (model.jointNq()[j] != 1 || nv != 1 || !std::isfinite(lo[iq])) continue;
    lb_[iv] = std::max(lb_[iv], lo[iq] - q[iq]);
    ub_[iv] = std::min(ub_[iv], hi[iq] - q[iq]);
    if (lb_[iv] > ub_[iv]) lb_[iv] = ub_[iv] = std::clamp(0.0, lo[iq] - q[iq], hi[iq] - q[iq]);
  }
}

double JointLimitsConstraint::clampIntoLimits(const RobotModel& model, Eigen::VectorXd& q) {
  const auto& lo = model.lowerPositionLimits();
  const auto& hi = model.upperPositionLimits();
  double worst = 0;
  for (int i = 0; i < q.size(); ++i) {
    if (!std::isfinite(lo[i])) continue;
    worst = std::max({worst, lo[i] - q[i], q[i] - hi[i]});
    q[i] = std::clamp(q[i], lo[i], hi[i]);
  }
  return worst;
}

double JointLimitsConstraint::limitMargin(const RobotModel& model, const Eigen::VectorXd& q,
                                          int* joint) {
  const auto& lo = model.lowerPositionLimits();
  const auto& hi = model.upperPositionLimits();
  double margin = kInf;
  if (joint) *joint = -1;
  for (std::size_t j = 0; j < model.jointNames().size(); ++j) {
    const int iq = model.jointIdxQ()[j];
    if (model.jointNq()[j] != 1 || !std::isfinite(lo[iq])) continue;
    const double m = std::min(q[iq] - lo[iq], hi[iq] - q[iq]);
    if (m < margin) {
      margin = m;
      if (joint) *joint = static_cast<int>(j);
    }
  }
  return margin;
}

}  // namespace nspg
