// The directed strategy's velocity: witness points pushed apart, the CoM toward the support.

#include "generator/directed_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <pinocchio/algorithm/jacobian.hpp>

#include "nspg/robot/pinocchio.hpp"

namespace nspg::search {
namespace {

constexpr double kSteps = 3;          // iterations over which a push would clear its depth
constexpr double kNear = 1e-3;        // m: pairs closer than this are pushed apart
constexpr double kClearance = 0.002;  // m pushed beyond contact

}  // namespace

DirectedVelocity::DirectedVelocity(const Robot& robot, double dt)
    : robot_(robot),
      dt_(dt),
      data_(robot),
      nu_(Eigen::VectorXd::Zero(robot.nv())),
      joint_jacobian_(6, robot.nv()),
      point_jacobian_(3, robot.nv()),
      frame_jacobian_(6, robot.nv()),
      v_(robot.nv()) {
  const auto& links = robot.collision().links();
  for (const auto& link : links) link_joint_.push_back(jointOfLink(pinocchioModel(robot), link));
  link_chain_.assign(links.size(), -1);
  for (std::size_t c = 0; c < robot.chains().size(); ++c)
    for (const auto& name : robot.chains()[c].links) {
      const auto it = std::find(links.begin(), links.end(), name);
      if (it != links.end() && link_chain_[static_cast<std::size_t>(it - links.begin())] < 0)
        link_chain_[static_cast<std::size_t>(it - links.begin())] = static_cast<int>(c);
    }
}

void DirectedVelocity::basePush(const Eigen::Vector3d& n, double speed) {
  base_sum_ += speed * speed * n;
  base_weight_ += speed;
}

void DirectedVelocity::push(int link, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                            double speed, const std::vector<char>& constrained) {
  const int chain = link_chain_[static_cast<std::size_t>(link)];
  if (chain < 0 || constrained[static_cast<std::size_t>(chain)]) {
    basePush(n, speed);
    return;
  }
  // ṗ = J_p ν on the chain's joints: J_p = J_lin − [p − o_j]× J_ang (world-aligned).
  const auto j = static_cast<pinocchio::JointIndex>(link_joint_[static_cast<std::size_t>(link)]);
  joint_jacobian_.setZero();
  pinocchio::getJointJacobian(pinocchioModel(robot_), pinocchioData(*kin_), j,
                              pinocchio::LOCAL_WORLD_ALIGNED, joint_jacobian_);
  const Eigen::Vector3d r = p - pinocchioData(*kin_).oMi[j].translation();
  const auto& v = robot_.chains()[static_cast<std::size_t>(chain)].velocityIndices(reading_);
  double norm2 = 0;
  for (int k : v) {
    const Eigen::Vector3d col =
        joint_jacobian_.block<3, 1>(0, k) - r.cross(joint_jacobian_.block<3, 1>(3, k));
    point_jacobian_.col(k) = col;
    norm2 += col.dot(n) * col.dot(n);
  }
  if (norm2 < 1e-12) {  // the chain can't move the point along n: the base does
    basePush(n, speed);
    return;
  }
  // ν_c = s Jᵀn / |Jᵀn|², capped at the joints' velocity limits.
  const auto& vmax = robot_.velocityLimits();
  double scale = speed / norm2;
  for (int k : v) {
    const double w = scale * point_jacobian_.col(k).dot(n);
    if (std::isfinite(vmax[k]) && std::abs(w) > vmax[k]) scale *= vmax[k] / std::abs(w);
  }
  for (int k : v) nu_[k] += scale * point_jacobian_.col(k).dot(n);
}

void DirectedVelocity::compute(const Eigen::VectorXd& q, RobotData* kinematics, bool free,
                               bool stable, CollisionChecker& checker, const BoundStance& stance,
                               const BoundStance& stability, const std::vector<char>& constrained,
                               ChainReading reading) {
  reading_ = reading;
  nu_.setZero();
  progress_ = 0;
  base_sum_.setZero();
  base_weight_ = 0;
  if (!kinematics) {
    computeFrameJacobians(robot_, data_, q);
    kinematics = &data_;
  }
  kin_ = kinematics;
  if (!free) {
    for (const auto& d : checker.collidingDistances(stance.stance(), kNear)) {
      Eigen::Vector3d n = d.distance < 0 ? Eigen::Vector3d(d.on_obstacle - d.on_link)
                                         : Eigen::Vector3d(d.on_link - d.on_obstacle);
      if (n.norm() < 1e-9) continue;
      n.normalize();
      const double depth = std::max(-d.distance, 0.0);
      progress_ = std::max(progress_, depth);
      push(d.link, d.on_link, n, (depth + kClearance) / (kSteps * dt_), constrained);
    }
    for (const auto& d : checker.collidingSelfDistances(kNear)) {
      Eigen::Vector3d n = d.distance < 0 ? Eigen::Vector3d(d.on_second - d.on_first)
                                         : Eigen::Vector3d(d.on_first - d.on_second);
      if (n.norm() < 1e-9) continue;
      n.normalize();
      const double depth = std::max(-d.distance, 0.0);
      progress_ = std::max(progress_, depth);
      const double speed = 0.5 * (depth + kClearance) / (kSteps * dt_);
      push(d.first, d.on_first, n, speed, constrained);
      push(d.second, d.on_second, -n, speed, constrained);
    }
  }
  // The base's pushes, one velocity: their mean weighted by speed (no faster than the
  // fastest), not their sum (twenty links under a ceiling are one reason to move down).
  if (base_weight_ > 0) nu_.head<3>() += base_sum_ / base_weight_;
  if (!stable && stability.stance().size() > 0) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& c : stability.stance().contacts) centroid += c.position;
    centroid /= static_cast<double>(stability.stance().size());
    Eigen::Vector3d dc = centroid - updateCenterOfMass(robot_, *kin_);
    dc.z() = 0;
    progress_ += dc.norm();
    nu_.head<3>() += dc / (kSteps * dt_);
  }
  projectOnContacts(q, stance);
}

void DirectedVelocity::projectOnContacts(const Eigen::VectorXd& q, const BoundStance& stance) {
  // ν (base linear velocity in the world) as Pinocchio's v (base frame); the joints complete it
  // so that the contacts stay: v_j ← v_j − J_jᵀ (J_j J_jᵀ + λI)⁻¹ J_c v, J_j the joints' columns
  // of J_c (the base keeps its push; the legs fold under it).
  int rows = 0;
  for (const auto& c : stance.stance().contacts) rows += c.type == ContactType::Surface ? 6 : 3;
  if (rows == 0) return;
  contact_jacobian_.resize(rows, robot_.nv());
  int r = 0;
  for (int k = 0; k < stance.size(); ++k) {
    frameJacobian(robot_, *kin_, stance.frameIds()[static_cast<std::size_t>(k)], frame_jacobian_);
    const int n =
        stance.stance().contacts[static_cast<std::size_t>(k)].type == ContactType::Surface ? 6 : 3;
    contact_jacobian_.middleRows(r, n) = frame_jacobian_.topRows(n);
    r += n;
  }
  const Eigen::Quaterniond base(q[6], q[3], q[4], q[5]);
  v_ = nu_;
  v_.head<3>() = base.conjugate() * nu_.head<3>();
  const int nj = robot_.nv() - 6;
  const auto Jj = contact_jacobian_.rightCols(nj);
  gram_.noalias() = Jj * Jj.transpose();
  gram_.diagonal().array() += 1e-6;
  v_.tail(nj).noalias() -= Jj.transpose() * gram_.ldlt().solve(contact_jacobian_ * v_);
  nu_ = v_;
  nu_.head<3>() = base * v_.head<3>();
}

}  // namespace nspg::search
