#include "nspg/ik/hierarchical_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nspg {
namespace {

/// Damping of level 1's Hessian JᵀJ + εI in the QP path (JᵀJ alone is singular).
constexpr double kQpRegularization = 1e-8;
constexpr double kBoundTolerance = 1e-12;

}  // namespace

HierarchicalIK::HierarchicalIK(const RobotModel& model, const IKOptions& options)
    : model_(model),
      options_(options),
      data_(model),
      postural_(model),
      limits_(model),
      H_(model.nv(), model.nv()),
      dq_(model.nv()),
      dq1_(model.nv()),
      g_(model.nv()),
      q_next_(model.nq()) {}

HierarchicalIK::~HierarchicalIK() = default;

void HierarchicalIK::setStance(const Stance& stance) {
  bool same = static_cast<int>(tasks_.size()) == stance.size();
  for (int i = 0; same && i < stance.size(); ++i)
    same = task_frames_[i] == stance.contacts[i].frame &&
           tasks_[i].rows() == stance.contacts[i].wrenchSize();
  if (same) {
    for (int i = 0; i < stance.size(); ++i) tasks_[i].setTarget(stance.contacts[i]);
    return;
  }
  tasks_.clear();
  task_frames_.clear();
  m_ = 0;
  for (const auto& c : stance.contacts) {
    tasks_.emplace_back(model_, c);
    task_frames_.push_back(c.frame);
    m_ += tasks_.back().rows();
  }
  const int nv = model_.nv();
  J_.resize(m_, nv);
  e_.resize(m_);
  JJt_.resize(m_, m_);
  w_.resize(m_);
  JDq1_.resize(m_);
  JJt_.setIdentity();
  llt_.compute(JJt_);  // sizes its storage once
  coupling_known_ = false;
  result_.residuals.resize(tasks_.size());
  for (std::size_t i = 0; i < tasks_.size(); ++i) result_.residuals[i].frame = task_frames_[i];
}

void HierarchicalIK::computeTasks(const Eigen::VectorXd& q) {
  computeFrameJacobians(model_, data_, q);
  int row = 0;
  for (auto& t : tasks_) {
    t.compute(model_, data_, e_.segment(row, t.rows()), J_.middleRows(row, t.rows()));
    row += t.rows();
  }
}

void HierarchicalIK::measureResiduals() {
  int row = 0;
  result_.worst_position = result_.worst_orientation = 0;
  for (std::size_t i = 0; i < tasks_.size(); ++i) {
    auto& r = result_.residuals[i];
    r.position = e_.segment<3>(row).norm();
    r.orientation = tasks_[i].rows() == 6 ? e_.segment<3>(row + 3).norm() : 0.0;
    result_.worst_position = std::max(result_.worst_position, r.position);
    result_.worst_orientation = std::max(result_.worst_orientation, r.orientation);
    row += tasks_[i].rows();
  }
  result_.contacts_met = result_.worst_position <= options_.eps_position &&
                         result_.worst_orientation <= options_.eps_orientation;
}

bool HierarchicalIK::stepIsFeasible() const {
  const auto& lb = limits_.lower();
  const auto& ub = limits_.upper();
  for (int i = 0; i < dq_.size(); ++i)
    if (dq_[i] < lb[i] - kBoundTolerance || dq_[i] > ub[i] + kBoundTolerance) return false;
  return true;
}

bool HierarchicalIK::solveCascade() {
  const auto& lb = limits_.lower();
  const auto& ub = limits_.upper();
  const int nv = model_.nv();
  if (!coupling_known_) {  // J's structural zeros depend on the stance's frames only
    coupled_.clear();
    for (int k = 0; k < nv; ++k)
      if (J_.col(k).cwiseAbs().maxCoeff() > 0) coupled_.push_back(k);
    const int nc = static_cast<int>(coupled_.size());
    Jc_.resize(m_, nc);
    Hc_.resize(nc, nc);
    gc_.resize(nc);
    lbc_.resize(nc);
    ubc_.resize(nc);
    xc_.resize(nc);
    dq1c_.resize(nc);
    qp1_ = makeQpSolver(options_.backend, nc, 0);
    qp2_ = makeQpSolver(options_.backend, nc, m_);
    coupling_known_ = true;
  }
  const int nc = static_cast<int>(coupled_.size());
  for (int i = 0; i < nc; ++i) {
    const int k = coupled_[i];
    Jc_.col(i) = J_.col(k);
    lbc_[i] = lb[k];
    ubc_[i] = ub[k];
  }
  // Decoupled directions: Δ1_k = 0, Δ_k = clamp(Δd_k, lb_k, ub_k).
  dq_ = dq_d_.cwiseMax(lb).cwiseMin(ub);

  // Level 1: closed form (JJᵀ+εI already factored in llt_) when it is within the bounds,
  // else min ½ Δᵀ(JᵀJ + εI)Δ − (λ_c Jᵀe)ᵀΔ  s.t. lb ≤ Δ ≤ ub.
  w_ = options_.contact_gain * e_;
  llt_.solveInPlace(w_);
  dq1c_.noalias() = Jc_.transpose() * w_;
  bool level1_free = true;
  for (int i = 0; i < nc && level1_free; ++i)
    level1_free = dq1c_[i] >= lbc_[i] - kBoundTolerance && dq1c_[i] <= ubc_[i] + kBoundTolerance;
  if (!level1_free) {
    Hc_.noalias() = Jc_.transpose() * Jc_;
    Hc_.diagonal().array() += std::max(options_.regularization, kQpRegularization);
    gc_.noalias() = -options_.contact_gain * (Jc_.transpose() * e_);
    if (qp1_->solve(Hc_, gc_, Jc_.topRows(0), e_.head(0), e_.head(0), lbc_, ubc_, dq1c_) !=
        QpStatus::Solved)
      return false;
  }
  // Level 2: min ½‖Δ − Δ_d‖²  s.t. J Δ = J Δ1, lb ≤ Δ ≤ ub.
  JDq1_.noalias() = Jc_ * dq1c_;
  Hc_.setIdentity();
  for (int i = 0; i < nc; ++i) gc_[i] = -dq_d_[coupled_[i]];
  if (qp2_->solve(Hc_, gc_, Jc_, JDq1_, JDq1_, lbc_, ubc_, xc_) != QpStatus::Solved) return false;
  for (int i = 0; i < nc; ++i) dq_[coupled_[i]] = xc_[i];
  return true;
}

const IKResult& HierarchicalIK::evaluate(const Stance& stance, const Eigen::VectorXd& q) {
  setStance(stance);
  result_.q = q;
  computeTasks(q);
  measureResiduals();
  result_.iterations = 0;
  result_.qp_steps = 0;
  result_.converged = result_.contacts_met;
  result_.message.clear();
  return result_;
}

const IKResult& HierarchicalIK::solve(const Stance& stance, const Eigen::VectorXd& q_seed,
                                      const Eigen::VectorXd& q_ref) {
  setStance(stance);
  result_.q = q_seed;
  JointLimitsConstraint::clampIntoLimits(model_, result_.q);
  result_.iterations = 0;
  result_.qp_steps = 0;
  result_.converged = false;
  result_.message.clear();
  double last_step = std::numeric_limits<double>::infinity();
  bool qp_failed = false;
  for (;;) {
    computeTasks(result_.q);
    measureResiduals();
    if (result_.iterations > 0 && result_.contacts_met &&
        (!options_.settle_postural || last_step <= options_.step_tolerance)) {
      result_.converged = true;
      break;
    }
    if (result_.iterations >= options_.max_iterations) break;

    dq_d_ = postural_.desiredStep(model_, result_.q, q_ref, options_.postural_gain);
    limits_.compute(model_, result_.q, options_.dt, options_.use_velocity_limits);
    // Closed form of the cascade when no bound is active.
    JJt_.noalias() = J_ * J_.transpose();
    JJt_.diagonal().array() += options_.regularization;
    llt_.compute(JJt_);
    w_ = options_.contact_gain * e_;
    w_.noalias() -= J_ * dq_d_;
    llt_.solveInPlace(w_);
    dq_ = dq_d_;
    dq_.noalias() += J_.transpose() * w_;
    if (!stepIsFeasible()) {
      ++result_.qp_steps;
      if (!solveCascade()) {
        qp_failed = true;
        dq_ = dq_.cwiseMax(limits_.lower()).cwiseMin(limits_.upper());
      }
    }
    integrate(model_, result_.q, dq_, 1.0, q_next_);
    result_.q.swap(q_next_);
    last_step = dq_.lpNorm<Eigen::Infinity>();
    ++result_.iterations;
  }
  if (!result_.converged) {
    result_.message = !result_.contacts_met
                          ? "contacts not met after " + std::to_string(result_.iterations) +
                                " iterations (worst " + std::to_string(result_.worst_position) +
                                " m, " + std::to_string(result_.worst_orientation) + " rad)"
                          : "postural task still moving after " +
                                std::to_string(result_.iterations) + " iterations";
    if (qp_failed) result_.message += "; a QP step failed and was clipped to the bounds";
  }
  return result_;
}

IKResult solveIK(const RobotModel& model, const Stance& stance, const Eigen::VectorXd& q_seed,
                 const Eigen::VectorXd& q_ref, const IKOptions& options) {
  HierarchicalIK ik(model, options);
  return ik.solve(stance, q_seed, q_ref);
}

}  // namespace nspg
