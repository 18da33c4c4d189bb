#include "nspg/ik/velocity_damper.hpp"

#include <cmath>
#include <string>

#include "nspg/core/error.hpp"

namespace nspg {
namespace {

/// Below it a distance or a witness gap gives no reliable direction, m.
constexpr double kDegenerate = 1e-6;

/// The pair's unit normal from `on_other` toward `on_this`: sign(d)·gap/‖gap‖ (Coal's witness
/// points swap sides when penetrating); when degenerate, the pair's previous normal, else
/// `fallback` (a direction between the bodies). Remembered in `previous`.
Eigen::Vector3d witnessNormal(double distance, const Eigen::Vector3d& on_this,
                              const Eigen::Vector3d& on_other, const Eigen::Vector3d& fallback,
                              Eigen::Vector3d& previous, char& has_previous) {
  const Eigen::Vector3d gap = on_this - on_other;
  const double gap_norm = gap.norm();
  Eigen::Vector3d n;
  if (std::abs(distance) > kDegenerate && gap_norm > kDegenerate)
    n = (distance < 0 ? -1.0 : 1.0) / gap_norm * gap;
  else if (has_previous)
    n = previous;
  else
    n = fallback.norm() > kDegenerate ? fallback.normalized() : Eigen::Vector3d::UnitZ();
  previous = n;
  has_previous = 1;
  return n;
}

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

VelocityDamperConstraint::VelocityDamperConstraint(const Robot& robot, CollisionChecker& checker,
                                                   const VelocityDamperOptions& options)
    : robot_(robot),
      checker_(checker),
      options_(options),
      nlinks_(static_cast<int>(robot.collision().links().size())),
      nobstacles_(checker.environment().size()),
      nself_(static_cast<int>(robot.collision().pairs().size())),
      J_(6, robot.nv()),
      J2_(6, robot.nv()) {
  validateVelocityDamper(options_);
  for (const auto& link : robot.collision().links()) link_frames_.push_back(robot.frameId(link));
  const auto pairs = static_cast<std::size_t>(nlinks_) * static_cast<std::size_t>(nobstacles_);
  pairs_.reserve(pairs);
  previous_normal_.assign(pairs, Eigen::Vector3d::UnitZ());
  has_previous_.assign(pairs, 0);
  self_pairs_.reserve(static_cast<std::size_t>(nself_));
  const auto links2 = static_cast<std::size_t>(nlinks_) * static_cast<std::size_t>(nlinks_);
  previous_self_normal_.assign(links2, Eigen::Vector3d::UnitZ());
  has_previous_self_.assign(links2, 0);
}

int VelocityDamperConstraint::maxRows() const { return nlinks_ * nobstacles_ + nself_; }

void VelocityDamperConstraint::resetNormals() {
  std::fill(has_previous_.begin(), has_previous_.end(), 0);
  std::fill(has_previous_self_.begin(), has_previous_self_.end(), 0);
}

Eigen::Vector3d VelocityDamperConstraint::selfNormal(const LinkLinkDistance& p,
                                                     const Eigen::Vector3d& origin_first,
                                                     const Eigen::Vector3d& origin_second) {
  const std::size_t k = static_cast<std::size_t>(p.first) * static_cast<std::size_t>(nlinks_) +
                        static_cast<std::size_t>(p.second);
  return witnessNormal(p.distance, p.on_first, p.on_second, origin_first - origin_second,
                       previous_self_normal_[k], has_previous_self_[k]);
}

int VelocityDamperConstraint::selfRows(RobotData& data, int row, Eigen::MatrixXd& A,
                                       Eigen::VectorXd& b) {
  const double di = options_.influence_distance, ds = options_.safety_distance;
  for (const auto& p : checker_.selfDistances(data, di)) {
    if (p.distance >= di || row >= A.rows()) continue;
    const int fa = link_frames_[static_cast<std::size_t>(p.first)];
    const int fb = link_frames_[static_cast<std::size_t>(p.second)];
    const Eigen::Vector3d oa = framePlacement(robot_, data, fa).translation();
    const Eigen::Vector3d ob = framePlacement(robot_, data, fb).translation();
    const Eigen::Vector3d n = selfNormal(p, oa, ob);
    // ḋ = nᵀ (J_a − J_b) Δ with J_x = J_v,x − [p_x − o_x]× J_ω,x (as update()'s rows).
    frameJacobian(robot_, data, fa, J_);
    frameJacobian(robot_, data, fb, J2_);
    const Eigen::Vector3d ra = (p.on_first - oa).cross(n), rb = (p.on_second - ob).cross(n);
    A.row(row).noalias() = -n.transpose() * J_.topRows<3>();
    A.row(row).noalias() -= ra.transpose() * J_.bottomRows<3>();
    A.row(row).noalias() += n.transpose() * J2_.topRows<3>();
    A.row(row).noalias() += rb.transpose() * J2_.bottomRows<3>();
    b[row] = options_.gain * (p.distance - ds) / (di - ds);
    self_pairs_.push_back(p);
    ++row;
  }
  return row;
}

Eigen::Vector3d VelocityDamperConstraint::normal(const LinkObstacleDistance& p,
                                                 const Eigen::Vector3d& frame_origin) {
  const std::size_t k = static_cast<std::size_t>(p.link) * static_cast<std::size_t>(nobstacles_) +
                        static_cast<std::size_t>(p.obstacle);
  return witnessNormal(p.distance, p.on_link, p.on_obstacle, frame_origin - p.on_obstacle,
                       previous_normal_[k], has_previous_[k]);
}

int VelocityDamperConstraint::update(const Stance& stance, const Eigen::VectorXd& q,
                                     RobotData& data, Eigen::MatrixXd& A, Eigen::VectorXd& b) {
  validateVelocityDamper(options_);
  const double di = options_.influence_distance, ds = options_.safety_distance;
  pairs_.clear();
  self_pairs_.clear();
  int row = 0;
  if (nobstacles_ == 0) return options_.self_collision ? selfRows(data, row, A, b) : row;
  const auto& found = checker_.distances(q, stance, di);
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
  return options_.self_collision ? selfRows(data, row, A, b) : row;
}

}  // namespace nspg
