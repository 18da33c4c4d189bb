#include "nspg/ik/hierarchical_ik.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "nspg/core/error.hpp"
#include "util/numeric.hpp"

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
  stance_key_ = 0;
  bool same = static_cast<int>(tasks_.size()) == stance.size();
  for (int i = 0; same && i < stance.size(); ++i)
    same = task_frames_[i] == stance.contacts[i].frame &&
           tasks_[i].rows() == ContactTask::rowsOf(stance.contacts[i]);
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
  if (provider_) sizeConstrainedQps();
}

void HierarchicalIK::setInequalityProvider(IKConstraintProvider* provider) {
  provider_ = provider;
  rows_in_ = 0;
  qpi1_.reset();
  qpi2_.reset();
  if (!provider_) return;
  const int rows = provider_->maxRows();
  if (rows < 0)
    throw Error("HierarchicalIK: the inequality provider's maxRows() is negative (" +
                std::to_string(rows) + ")");
  const int nv = model_.nv();
  A_in_.setZero(rows, nv);
  b_in_.setZero(rows);
  Adq_.setZero(rows);
  lbA_in_.setConstant(rows, -kInf);
  ubA_in_.setConstant(rows, kInf);
  dq_free_.setZero(nv);
  sizeConstrainedQps();
}

void HierarchicalIK::sizeConstrainedQps() {
  const int rows = static_cast<int>(b_in_.size());
  const int nv = model_.nv();
  const QpBackend backend = options_.backend;
  if (!qpi1_ || qpi1_->backend() != backend) qpi1_ = makeQpSolver(backend, nv, rows);
  if (!qpi2_ || qpi2_->backend() != backend || qpi2_->numConstraints() != m_ + rows) {
    qpi2_ = makeQpSolver(backend, nv, m_ + rows);
    A2_.setZero(m_ + rows, nv);
    lbA2_.setConstant(m_ + rows, -kInf);
    ubA2_.setConstant(m_ + rows, kInf);
  }
}

void HierarchicalIK::computeTasks(const Eigen::VectorXd& q) {
  // A solve seeded by the previous solve's answer (the NSPG's next candidate) starts where
  // data_ already is: the kinematics are not recomputed for the same q.
  if (q_kinematics_.size() != q.size() || q_kinematics_ != q) {
    computeFrameJacobians(model_, data_, q);
    q_kinematics_ = q;
  }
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
    r.orientation = tasks_[i].rows() == 6   ? e_.segment<3>(row + 3).norm()
                    : tasks_[i].rows() == 5 ? tasks_[i].tilt()
                                            : 0.0;
    result_.worst_position = std::max(result_.worst_position, r.position);
    result_.worst_orientation = std::max(result_.worst_orientation, r.orientation);
    row += tasks_[i].rows();
  }
  result_.contacts_met = result_.worst_position <= options_.eps_position &&
                         result_.worst_orientation <= options_.eps_orientation;
}

bool HierarchicalIK::stepIsFeasible() {
  const auto& lb = limits_.lower();
  const auto& ub = limits_.upper();
  for (int i = 0; i < dq_.size(); ++i)
    if (dq_[i] < lb[i] - kBoundTolerance || dq_[i] > ub[i] + kBoundTolerance) return false;
  return inequalitiesHold(dq_);
}

bool HierarchicalIK::inequalitiesHold(const Eigen::VectorXd& dq) {
  if (rows_in_ == 0) return true;
  Adq_.head(rows_in_).noalias() = A_in_.topRows(rows_in_) * dq;
  for (int i = 0; i < rows_in_; ++i)
    if (Adq_[i] > b_in_[i] + kBoundTolerance) return false;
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
  // Level 2: min ½‖Δ − Δ_d‖²  s.t. J Δ = J Δ1, lb ≤ Δ ≤ ub. The backends may refuse it when
  // its equalities are (nearly) dependent with active bounds; level 1's step, which meets them
  // and the bounds, is then taken as it is (the postural task waits for the next step).
  JDq1_.noalias() = Jc_ * dq1c_;
  Hc_.setIdentity();
  for (int i = 0; i < nc; ++i) gc_[i] = -dq_d_[coupled_[i]];
  const bool level2 = qp2_->solve(Hc_, gc_, Jc_, JDq1_, JDq1_, lbc_, ubc_, xc_) == QpStatus::Solved;
  if (!level2) {
    xc_ = dq1c_;
    ++result_.level2_fallbacks;
  }
  for (int i = 0; i < nc; ++i) dq_[coupled_[i]] = xc_[i];
  return true;
}

bool HierarchicalIK::solveConstrainedCascade() {
  sizeConstrainedQps();
  const auto& lb = limits_.lower();
  const auto& ub = limits_.upper();
  const int rows = static_cast<int>(b_in_.size());
  const int free_rows = rows - rows_in_;
  A_in_.bottomRows(free_rows).setZero();
  ubA_in_.tail(free_rows).setConstant(kInf);
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (attempt == 1) {  // no Δ meets A Δ ≤ b: keep only "no row may shrink", b ← max(b, 0)
      b_in_.head(rows_in_) = b_in_.head(rows_in_).cwiseMax(0.0);
      ++result_.relaxed_steps;
    }
    ubA_in_.head(rows_in_) = b_in_.head(rows_in_);

    // Level 1: the closed form Jᵀ(JJᵀ+εI)⁻¹λ_c e when it meets the bounds and the rows, else
    // min ½ Δᵀ(JᵀJ + εI)Δ − (λ_c Jᵀe)ᵀΔ  s.t. lb ≤ Δ ≤ ub, A Δ ≤ b.
    w_ = options_.contact_gain * e_;
    llt_.solveInPlace(w_);
    dq1_.noalias() = J_.transpose() * w_;
    bool level1_free = inequalitiesHold(dq1_);
    for (int i = 0; i < dq1_.size() && level1_free; ++i)
      level1_free = dq1_[i] >= lb[i] - kBoundTolerance && dq1_[i] <= ub[i] + kBoundTolerance;
    if (!level1_free) {
      H_.noalias() = J_.transpose() * J_;
      H_.diagonal().array() += std::max(options_.regularization, kQpRegularization);
      g_.noalias() = -options_.contact_gain * (J_.transpose() * e_);
      if (qpi1_->solve(H_, g_, A_in_, lbA_in_, ubA_in_, lb, ub, dq1_) != QpStatus::Solved) continue;
    }
    // Level 2: min ½‖Δ − Δ_d‖²  s.t. J Δ = J Δ1, lb ≤ Δ ≤ ub, A Δ ≤ b.
    JDq1_.noalias() = J_ * dq1_;
    A2_.topRows(m_) = J_;
    A2_.bottomRows(rows) = A_in_;
    lbA2_.head(m_) = JDq1_;
    ubA2_.head(m_) = JDq1_;
    ubA2_.tail(rows) = ubA_in_;
    H_.setIdentity();
    g_ = -dq_d_;
    if (qpi2_->solve(H_, g_, A2_, lbA2_, ubA2_, lb, ub, dq_free_) != QpStatus::Solved) continue;
    dq_ = dq_free_;
    return true;
  }
  ++result_.inequality_failures;
  return solveCascade();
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
                                      const Eigen::VectorXd& q_ref, const IKLimits& limits) {
  setStance(stance);
  return run(stance, q_seed, q_ref, limits);
}

const IKResult& HierarchicalIK::solve(const BoundStance& stance, const Eigen::VectorXd& q_seed,
                                      const Eigen::VectorXd& q_ref, const IKLimits& limits) {
  if (stance_key_ == 0 || stance_key_ != stance.key()) {
    setStance(stance.stance());
    stance_key_ = stance.key();
  }
  return run(stance.stance(), q_seed, q_ref, limits);
}

const IKResult& HierarchicalIK::run(const Stance& stance, const Eigen::VectorXd& q_seed,
                                    const Eigen::VectorXd& q_ref, const IKLimits& limits) {
  result_.q = q_seed;
  JointLimitsConstraint::clampIntoLimits(model_, result_.q);
  result_.iterations = 0;
  result_.qp_steps = 0;
  result_.inequality_steps = 0;
  result_.relaxed_steps = 0;
  result_.inequality_failures = 0;
  result_.level2_fallbacks = 0;
  result_.converged = false;
  result_.cancelled = false;
  result_.message.clear();
  double last_step = std::numeric_limits<double>::infinity();
  bool qp_failed = false, out_of_time = false, diverged = false;
  const auto started = std::chrono::steady_clock::now();
  auto deadline = limits.deadline;
  if (options_.max_time > 0)
    deadline = std::min(deadline,
                        started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(options_.max_time)));
  const bool timed = deadline != std::chrono::steady_clock::time_point::max();
  for (;;) {
    computeTasks(result_.q);
    measureResiduals();
    if (result_.iterations > 0 && result_.contacts_met &&
        (!options_.settle_postural || last_step <= options_.step_tolerance)) {
      result_.converged = true;
      break;
    }
    if (result_.iterations >= options_.max_iterations) break;
    if (limits.cancel && limits.cancel->cancelled()) {
      result_.cancelled = true;
      break;
    }
    if (timed && std::chrono::steady_clock::now() >= deadline) {
      out_of_time = true;
      break;
    }

    dq_d_ = postural_.desiredStep(model_, result_.q, q_ref, options_.postural_gain);
    limits_.compute(model_, result_.q, options_.dt, options_.use_velocity_limits);
    rows_in_ = 0;
    if (provider_) {
      rows_in_ = provider_->update(stance, result_.q, data_, A_in_, b_in_);
      if (rows_in_ < 0 || rows_in_ > b_in_.size() || A_in_.rows() != b_in_.size() ||
          A_in_.cols() != model_.nv())
        throw Error("HierarchicalIK: the inequality provider returned " + std::to_string(rows_in_) +
                    " rows for at most " + std::to_string(b_in_.size()) + " (or resized A, b)");
      if (rows_in_ > 0) ++result_.inequality_steps;
    }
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
      if (!(rows_in_ > 0 ? solveConstrainedCascade() : solveCascade())) {
        qp_failed = true;
        dq_ = dq_.cwiseMax(limits_.lower()).cwiseMin(limits_.upper());
      }
    }
    integrate(model_, result_.q, dq_, 1.0, q_next_);
    if (!q_next_.allFinite()) {  // an overflow upstream: stop at the last finite q
      diverged = true;
      break;
    }
    // The QPs meet the bounds to their tolerance only: q never leaves the limits.
    JointLimitsConstraint::clampIntoLimits(model_, q_next_);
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
    if (out_of_time) result_.message += "; stopped at its time budget";
    if (diverged) result_.message += "; a step gave a non-finite q (stopped before it)";
    if (result_.cancelled) result_.message += "; cancelled";
    if (qp_failed) result_.message += "; a QP step failed and was clipped to the bounds";
    if (result_.level2_fallbacks > 0)
      result_.message += "; " + std::to_string(result_.level2_fallbacks) +
                         " steps took level 1's step (level 2's equalities were dependent)";
    if (result_.inequality_failures > 0)
      result_.message += "; " + std::to_string(result_.inequality_failures) +
                         " steps could not meet the inequalities and ignored them";
  }
  return result_;
}

IKResult solveIK(const RobotModel& model, const Stance& stance, const Eigen::VectorXd& q_seed,
                 const Eigen::VectorXd& q_ref, const IKOptions& options) {
  HierarchicalIK ik(model, options);
  return ik.solve(stance, q_seed, q_ref);
}

}  // namespace nspg
