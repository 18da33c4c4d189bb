#include "nspg/ik/velocity_damper.hpp"

#include <cmath>
#include <string>

#include "nspg/error.hpp"

namespace nspg {
namespace {

/// Below it a distance or a witness gap gives no reliable direction, m.
constexpr double kDegenerate = 1e-6;

}  // namespace

void validateVelocityDamper(const VelocityDamperOptions& o) {
  if (!(std::isfinite(o.influence_distance) && std::isfinite(o.safety_distance) &&
        o.influence_distance > o.safety_distance))
    throw Error("velocity damper: needs finite distances with influence_distance (" +
                std::to_string(o.influence_distance) + " m) > safety_distance (" +
                std::to_string(o.safety_distance) + " m)");
  if (!(std::isfinite(o.gain) && o.gain > 0))
    throw Error("velocity damper: gain must be finite and positive, got " + std::to_string(o.gain));
}

VelocityDamperConstraint::VelocityDamperConstraint(const RobotModel& robot,
                                                   CollisionChecker& checker,
                                                   const VelocityDamperOptions& options)
    : robot_(robot),
      checker_(checker),
      options_(options),
      nlinks_(static_cast<int>(robot.collisionLinks().size())),
      nobstacles_(checker.environment().size()),
      J_(6, robot.nv()) {
  validateVelocityDamper(options_);
  for (const auto& link : robot.collisionLinks()) link_frames_.push_back(robot.frameId(link));
  const auto pairs = static_cast<std::size_t>(nlinks_) * static_cast<std::size_t>(nobstacles_);
  pairs_.reserve(pairs);
  previous_normal_.assign(pairs, Eigen::Vector3d::UnitZ());
  has_previous_.assign(pairs, 0);
}

int VelocityDamperConstraint::maxRows() const { return nlinks_ * nobstacles_; }

void VelocityDamperConstraint::resetNormals() {
  std::fill(has_previous_.begin(), has_previous_.end(), 0);
}

Eigen::Vector3d VelocityDamperConstraint::normal(const LinkObstacleDistance& p,
                                                 const Eigen::Vector3d& frame_origin) {
  const std::size_t k = static_cast<std::size_t>(p.link) * static_cast<std::size_t>(nobstacles_) +
                        static_cast<std::size_t>(p.obstacle);
  const Eigen::Vector3d gap = p.on_link - p.on_obstacle;
  const double gap_norm = gap.norm();
  Eigen::Vector3d n;
  if (std::abs(p.distance) > kDegenerate && gap_norm > kDegenerate) {
    n = (p.distance < 0 ? -1.0 : 1.0) / gap_norm * gap;
  } else if (has_previous_[k]) {
    n = previous_normal_[k];
  } else {
    const Eigen::Vector3d to_link = frame_origin - p.on_obstacle;
    n = to_link.norm() > kDegenerate ? to_link.normalized() : Eigen::Vector3d::UnitZ();
  }
  previous_normal_[k] = n;
  has_previous_[k] = 1;
  return n;
}

int VelocityDamperConstraint::update(const Stance& stance, const Eigen::VectorXd& q,
                                     RobotData& data, Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  validateVelocityDamper(options_);
  const double di = options_.influence_distance, ds = options_.safety_distance;
  pairs_.clear();
  if (nobstacles_ == 0) return 0;
  const auto& found = checker_.distances(q, stance, di);
  int row = 0;
  for (const auto& p : found) {
    if (p.distance >= di) continue;
    const int f = link_frames_[static_cast<std::size_t>(p.link)];
    const Eigen::Vector3d origin = framePlacement(robot_, data, f).translation();
    const Eigen::Vector3d n = normal(p, origin);
    frameJacobian(robot_, data, f, J_);
    // −nᵀ J_p = −nᵀ J_v − ((p − p_f) × n)ᵀ J_ω, J_p = J_v − [p − p_f]× J_ω.
    const Eigen::Vector3d r_cross_n = (p.on_link - origin).cross(n);
    A.row(row).noalias() = -n.transpose() * J_.topRows<3>();
    A.row(row).noalias() -= r_cross_n.transpose() * J_.bottomRows<3>();
    b[row] = options_.gain * (p.distance - ds) / (di - ds);
    pairs_.push_back(p);
    ++row;
  }
  return row;
}

}  // namespace nspg
