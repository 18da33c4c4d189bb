#pragma once
/// \file ik/hierarchical_ik.hpp
/// The hierarchical IK of the paper (Eq. 13): S = [(Σ_i T_c,i) / T_v] ≪ C_qj.
///
/// Level 1 is the sum of the stance's contact tasks, level 2 the postural task toward q_ref
/// acting only in the null space of level 1, both under the joint position and velocity
/// bounds. One step solves the cascade
///   Δ1 = argmin ‖J Δ − λ_c e‖² + ε‖Δ‖²               s.t. lb ≤ Δ ≤ ub
///   Δ  = argmin ‖Δ − Δ_d‖²     s.t. J Δ = J Δ1,          lb ≤ Δ ≤ ub
/// and integrates q ← q ⊕ Δ. When no bound is active the cascade has the closed form
/// Δ = Δ_d + Jᵀ(J Jᵀ + εI)⁻¹(λ_c e − J Δ_d), which is used first; if it crosses a bound,
/// the two QPs are solved with the configured backend (warm-started, preallocated), on the
/// coupled variables only: a tangent direction no contact task depends on (a zero column of
/// J, e.g. an arm under foot contacts) separates, Δ_i = 0 at level 1 and clamp(Δd_i, lb_i,
/// ub_i) at level 2. Level 1's QP is skipped when its closed form Jᵀ(JJᵀ+εI)⁻¹λ_c e is within
/// the bounds (then it is level 1's optimum).
///
/// Optional linear inequalities A Δ ≤ b (an IKConstraintProvider, e.g. collision avoidance)
/// join the joint bounds as a hard constraint at both levels:
///   Δ1 = argmin ‖J Δ − λ_c e‖² + ε‖Δ‖²  s.t. lb ≤ Δ ≤ ub, A Δ ≤ b
///   Δ  = argmin ‖Δ − Δ_d‖²  s.t. J Δ = J Δ1, lb ≤ Δ ≤ ub, A Δ ≤ b.
/// The closed forms are used only when they satisfy A Δ ≤ b too. A row couples every column
/// it touches, so on a step with rows the QPs run on all nv directions (the reduction above
/// applies to steps without rows). When the rows and the bounds admit no Δ (a demand to
/// move away faster than the velocity limits allow), b is relaxed to max(b, 0), which Δ = 0
/// satisfies (counted in `relaxed_steps`); if a QP still fails, the step falls back to the
/// bounds-only cascade (counted in `inequality_failures`).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "nspg/core/cancellation.hpp"
#include "nspg/ik/contact_task.hpp"
#include "nspg/ik/joint_limits.hpp"
#include "nspg/ik/postural_task.hpp"
#include "nspg/qp/qp_solver.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/stance/bound_stance.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// A Δ ≤ b on the IK step Δ (tangent space, size nv), recomputed at every step.
class IKConstraintProvider {
 public:
  virtual ~IKConstraintProvider() = default;

  /// The most rows update() returns: the IK's workspaces are sized for it once.
  virtual int maxRows() const = 0;

  /// The rows at q: fills the first r rows of A (maxRows() x nv) and b (size maxRows()) and
  /// returns r ≤ maxRows(); must not resize them. `data` holds the placements and joint
  /// Jacobians at q (computeFrameJacobians), so frameJacobian() is valid on it.
  virtual int update(const Stance& stance, const Eigen::VectorXd& q, RobotData& data,
                     Eigen::MatrixXd& A, Eigen::VectorXd& b) = 0;
};

struct IKOptions {
  double contact_gain = 1.0;   ///< λ_c: fraction of the contact error corrected per step
  double postural_gain = 1.0;  ///< λ_v: fraction of the postural error asked per step
  double dt = 0.01;            ///< s: step duration for the velocity limits
  bool use_velocity_limits = true;
  double eps_position = 1e-5;     ///< ε_IK, m: every contact within it...
  double eps_orientation = 1e-4;  ///< ...and within this, rad
  double step_tolerance = 1e-5;   ///< postural task settled when ‖Δ‖∞ below it
  /// Stop only once the postural task has settled (true), or as soon as the contacts are met
  /// after at least one step (false: the NSPG's inner loop, which only needs res_IK <= eps_IK
  /// and continues from the candidate at the next iteration).
  bool settle_postural = true;
  int max_iterations = 100;
  /// s: each solve stops after this much time (≤ 0: no limit); see also IKLimits.
  double max_time = 0;
  double regularization = 1e-10;  ///< ε of level 1 (damping of J Jᵀ)
  QpBackend backend =
      QpBackend::Eiquadprog;  ///< fastest on bound-active steps (docs/benchmarks.md)
};

/// What bounds one solve from outside: a deadline (the generators pass what is left of T, so
/// that a call ends within T plus one IK step) and a cancellation token, both polled before
/// every step.
struct IKLimits {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  const CancellationToken* cancel = nullptr;
};

struct ContactResidual {
  std::string frame;
  double position = 0;     ///< m
  double orientation = 0;  ///< rad (0 for a point contact)
};

struct IKResult {
  Eigen::VectorXd q;
  bool converged = false;  ///< contacts met and postural task settled
  bool contacts_met = false;
  int iterations = 0;
  int qp_steps = 0;          ///< steps that needed the QP cascade (a bound or an inequality active)
  int inequality_steps = 0;  ///< steps with at least one inequality row
  int relaxed_steps = 0;     ///< steps whose inequalities were relaxed to max(b, 0)
  int inequality_failures = 0;  ///< steps that fell back to the bounds-only cascade
  /// Steps whose level-2 QP failed (dependent equalities where J is singular): level 1's step
  /// was taken, the postural task left out of that step.
  int level2_fallbacks = 0;
  bool cancelled = false;  ///< stopped by IKLimits::cancel
  std::vector<ContactResidual> residuals;
  double worst_position = 0;
  double worst_orientation = 0;
  std::string message;  ///< why it did not converge, if it did not
};

class HierarchicalIK {
 public:
  explicit HierarchicalIK(const RobotModel& model, const IKOptions& options = {});
  ~HierarchicalIK();

  /// solveIK(σ, q_seed, q_ref): at least one step from q_seed (clamped into the joint
  /// limits), until the contacts are met and the postural task has settled, or the iteration
  /// cap, the time budget or `limits`. The stance must be valid for the robot
  /// (validateStance). Afterwards data() holds the kinematics at result().q.
  const IKResult& solve(const Stance& stance, const Eigen::VectorXd& q_seed,
                        const Eigen::VectorXd& q_ref, const IKLimits& limits = {});
  /// The same on a bound stance: its tasks are rebuilt only when its key changes.
  const IKResult& solve(const BoundStance& stance, const Eigen::VectorXd& q_seed,
                        const Eigen::VectorXd& q_ref, const IKLimits& limits = {});

  /// Residuals of q as it is against the stance (no step taken); data() then holds the
  /// kinematics at q.
  const IKResult& evaluate(const Stance& stance, const Eigen::VectorXd& q);

  /// The placements and joint Jacobians at the last q the IK evaluated (result().q after
  /// solve or evaluate), for the checks of that candidate: nothing recomputed. The caller may
  /// compute the CoM in it (updateCenterOfMass) but must not move it to another q.
  RobotData& data() { return data_; }

  /// Inequalities A Δ ≤ b imposed on every step from now on (null: none). Not owned: it
  /// must outlive its use. Sizes the workspaces for provider->maxRows() rows.
  void setInequalityProvider(IKConstraintProvider* provider);
  IKConstraintProvider* inequalityProvider() const { return provider_; }

  /// The rows of the last step taken (A: rows x nv, b), for inspection.
  Eigen::Ref<const Eigen::MatrixXd> lastInequalityMatrix() const { return A_in_.topRows(rows_in_); }
  Eigen::Ref<const Eigen::VectorXd> lastInequalityBound() const { return b_in_.head(rows_in_); }
  /// The last step Δ taken (tangent space).
  const Eigen::VectorXd& lastStep() const { return dq_; }

  const IKOptions& options() const { return options_; }
  IKOptions& options() { return options_; }

 private:
  void setStance(const Stance& stance);
  const IKResult& run(const Stance& stance, const Eigen::VectorXd& q_seed,
                      const Eigen::VectorXd& q_ref, const IKLimits& limits);
  void computeTasks(const Eigen::VectorXd& q);
  void measureResiduals();
  bool stepIsFeasible();
  bool inequalitiesHold(const Eigen::VectorXd& dq);
  bool solveCascade();
  bool solveConstrainedCascade();
  void sizeConstrainedQps();

  const RobotModel& model_;
  IKOptions options_;
  RobotData data_;
  Eigen::VectorXd q_kinematics_;  ///< the q data_ holds the kinematics of (empty: none)
  PosturalTask postural_;
  JointLimitsConstraint limits_;
  std::vector<ContactTask> tasks_;
  std::vector<std::string> task_frames_;
  std::uint64_t stance_key_ = 0;  ///< of the bound stance the tasks hold (0: none known)
  int m_ = 0;
  Eigen::MatrixXd J_, JJt_, H_;
  Eigen::VectorXd e_, w_, dq_, dq1_, dq_d_, g_, JDq1_, q_next_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  std::unique_ptr<QpSolver> qp1_, qp2_;
  std::vector<int> coupled_;  ///< tangent indices with a nonzero column of J
  bool coupling_known_ = false;
  Eigen::MatrixXd Jc_, Hc_;
  Eigen::VectorXd gc_, lbc_, ubc_, xc_, dq1c_;
  // Inequalities A Δ ≤ b (rows_in_ of A_in_ in use; the rest zero with ubA = +∞).
  IKConstraintProvider* provider_ = nullptr;
  int rows_in_ = 0;
  Eigen::MatrixXd A_in_, A2_;
  Eigen::VectorXd b_in_, Adq_, lbA_in_, ubA_in_, lbA2_, ubA2_, dq_free_;
  std::unique_ptr<QpSolver> qpi1_, qpi2_;
  IKResult result_;
};

/// One-shot convenience: HierarchicalIK(model, options).solve(stance, q_seed, q_ref).
IKResult solveIK(const RobotModel& model, const Stance& stance, const Eigen::VectorXd& q_seed,
                 const Eigen::VectorXd& q_ref, const IKOptions& options = {});

}  // namespace nspg
