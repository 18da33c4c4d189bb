#pragma once
/// \file statics/centroidal_statics.hpp
/// Quasi-static stability of a stance: the centroidal statics QP of the paper (§3.3, Eq. 14)
/// in the stacked contact wrenches F (3 per point contact: the force; 6 per surface contact:
/// the force then the torque; all in the WORLD frame, at the contact point):
///
///   min_F ‖G F + m g‖²_W1 + ‖F‖²_W2                                          (14a)
///   s.t.  −F_max ≤ F ≤ F_max                                                 (14b)
///         every contact wrench inside its contact wrench cone                (14c–e)
///
/// The balance G F + m g = 0 (Eq. 15, with the sign corrected as in docs/design.md, Centroidal
/// statics) is
///   Σ f_i + m g = 0   and   Σ (p_i − p_CoM) × f_i + Σ τ_i = 0,   g = (0, 0, −9.81),
/// moments about the CoM. The cone of a contact (frame R_i, z = normal into the robot) is, in
/// its own frame, the square pyramid inscribed in the friction cone, μ' = μ/√2:
///   |f_x|, |f_y| ≤ μ' f_z,   min_normal_force ≤ f_z ≤ max_normal_force,
/// and for a surface contact of half-sizes X, Y also the CoP rectangle and the yaw-torque
/// bound of Caron et al. (2015) with the same μ':
///   |τ_x| ≤ Y f_z,   |τ_y| ≤ X f_z,
///   −μ'(X+Y) f_z + |Y f_x − μ'τ_x| + |X f_y − μ'τ_y|  ≤  τ_z
///                 ≤  μ'(X+Y) f_z − |Y f_x + μ'τ_x| − |X f_y + μ'τ_y|.
/// Being inside the inscribed pyramid, every wrench the QP returns is physically realizable.
///
/// Internally the QP is solved in the wrenches divided by the weight m·|g| (forces
/// dimensionless, torques in metres), so its numbers are of order one for any robot.
///
/// Joint torques (beyond the paper, statics/joint_torques.hpp): given a JointTorques at the
/// posture, the result carries τ = g(q) − Σ J_cᵀ w_c of its wrenches and the worst joint's
/// |τ_j|/τ_max,j; with `torque_limits` the bounds |τ_j| ≤ τ_max,j of the limited actuated
/// joints are rows of the QP, (−τ_max − g)/(m|g|) ≤ −Σ J_cᵀ x_c ≤ (τ_max − g)/(m|g|) in the
/// scaled wrenches x, and a posture is stable only if its wrenches meet them.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "nspg/qp/qp_solver.hpp"
#include "nspg/stance/bound_stance.hpp"
#include "nspg/stance/contact.hpp"
#include "nspg/stance/stance.hpp"
#include "nspg/statics/joint_torques.hpp"

namespace nspg {

struct StaticsOptions {
  QpBackend backend = QpBackend::Eiquadprog;  ///< fastest here (docs/benchmarks.md)
  QpSettings qp;
  /// |g|, m/s² (gravity is −gravity along world z).
  double gravity = 9.81;
  /// Stability thresholds (docs/design.md, Centroidal statics): stable when ‖Σf + m g‖/(m|g|) ≤
  /// eps_force (dimensionless) and ‖Σ(p − c)×f + Στ‖/(m|g|) ≤ eps_moment (metres: an equivalent CoM
  /// offset). 1e-3 = 0.1 % of the weight and 1 mm, far above the solvers' accuracy and below
  /// any physically meaningful imbalance.
  double eps_force = 1e-3;
  double eps_moment = 1e-3;
  /// Eq. 14b: every component of F is bounded by force_limit·m|g| (N for forces, N·m for
  /// torques). Relative to the weight so that it means the same for a 30 kg and a 120 kg robot
  /// (an absolute 1000 N would already cut CENTAURO's 1150 N weight on one contact); 10 leaves
  /// room for large internal (squeezing) forces while keeping the QP bounded.
  double force_limit = 10.0;
  /// W1 = diag(1, 1, 1, w, w, w)/(m|g|)²: the weight of the moment rows (1/m²) against the
  /// force rows, so that the cost is force_residual² + moment_weight·moment_residual².
  double moment_weight = 1.0;
  /// W2 = regularization·I/(m|g|)²: makes the Hessian positive definite and picks the
  /// smallest wrenches among the balancing ones (an even split for a symmetric stance). At
  /// 1e-6 it shifts the residuals by about 1e-6·|F|/(m|g|), three orders below eps_*.
  double regularization = 1e-6;
  /// Tolerance of the a-posteriori check of every returned wrench against its cone (as in
  /// wrenchSatisfiesContact, with the weight as the absolute floor): each inequality may be
  /// violated by constraint_tolerance·(m|g| + the magnitude of its terms). The solvers meet
  /// the rows to about 1e-7 of the weight (eiquadprog's stopping rule is the loosest);
  /// 1e-6·m|g| (0.6 mN for 60 kg) is physically nothing and still catches a wrong answer.
  double constraint_tolerance = 1e-6;
  /// The URDF's effort limits as rows of the QP, |τ_j| ≤ τ_max,j for every actuated joint
  /// with a limit (statics/joint_torques.hpp): a posture whose balance asks more torque of
  /// a joint than its actuator has is not stable. Needs the joint torques at the posture
  /// (the solve() overloads taking a JointTorques or a RobotData). Off by default (the
  /// paper has no such rows). A returned τ may exceed τ_max,j by constraint_tolerance·(m|g|·1 m
  /// + τ_max,j).
  bool torque_limits = false;
};

struct StaticsResult {
  bool solved = false;  ///< the QP returned Solved
  QpStatus qp_status = QpStatus::Failed;
  /// solved, both residuals below their thresholds and every wrench verified in its cone.
  bool stable = false;
  double force_residual = 0.0;   ///< ‖Σf + m g‖ / (m|g|), dimensionless
  double moment_residual = 0.0;  ///< ‖Σ(p − c)×f + Στ‖ / (m|g|), metres
  /// Per contact, in the stance's order: the world-frame wrench at the contact point (f, or
  /// f then τ), N and N·m. When solved, each is inside its cone: the QP's answer, clamped onto
  /// the cone when it was off by less than constraint_tolerance (if it was off by more, the
  /// result is not stable and `reason` names the contact). The residuals are those of these
  /// wrenches.
  std::vector<Eigen::VectorXd> wrenches;
  Eigen::VectorXd F;   ///< the wrenches stacked
  std::string reason;  ///< why not stable (empty when stable)
  /// With a JointTorques (option on or off) and solved: τ = g(q) − Σ J_cᵀ w_c of `wrenches`
  /// (size nv; the floating base's six entries are the residual of the balance), and the
  /// worst limited joint's |τ_j|/τ_max,j with its index in RobotModel::jointNames() (0 and −1
  /// when no joint is limited). Otherwise torques_computed is false, the ratio NaN.
  bool torques_computed = false;
  Eigen::VectorXd tau;
  double worst_torque_ratio = std::numeric_limits<double>::quiet_NaN();
  int worst_torque_joint = -1;
};

class CentroidalStatics {
 public:
  /// `mass`: the robot's total mass, kg. Throws nspg::Error if not finite and positive or if
  /// an option is out of range.
  explicit CentroidalStatics(double mass, const StaticsOptions& options = {});
  ~CentroidalStatics();
  CentroidalStatics(CentroidalStatics&&) noexcept;
  CentroidalStatics& operator=(CentroidalStatics&&) noexcept;

  /// Solves Eq. 14 for the stance with the CoM at `com` (world frame). Throws nspg::Error on
  /// an invalid stance (validateStance) or a non-finite CoM. The reference stays valid until
  /// the next call. After the first call with a given sequence of contact types, repeated
  /// calls with that sequence allocate nothing and warm-start the QP.
  const StaticsResult& solve(const Stance& stance, const Eigen::Vector3d& com);
  /// The same on a stance validated when it was bound.
  const StaticsResult& solve(const BoundStance& stance, const Eigen::Vector3d& com);

  /// The same with the joint torques: `torques` updated at the posture for this stance
  /// (JointTorques::update; null: none, allowed only with torque_limits off). Throws
  /// nspg::Error when it was updated for another number or type of contacts. The result
  /// carries τ and the worst torque ratio; with torque_limits the effort limits are rows of
  /// the QP. Allocation-free after the first call as above.
  const StaticsResult& solve(const Stance& stance, const Eigen::Vector3d& com,
                             const JointTorques* torques);
  const StaticsResult& solve(const BoundStance& stance, const Eigen::Vector3d& com,
                             const JointTorques* torques);
  /// The same, the statics keeping a JointTorques of `robot` (built on the first such call)
  /// and updating it from `data`, which holds the placements and joint Jacobians at q
  /// (JointTorques::update).
  const StaticsResult& solve(const BoundStance& stance, const Eigen::Vector3d& com,
                             const RobotModel& robot, RobotData& data, const Eigen::VectorXd& q);
  const StaticsResult& solve(const Stance& stance, const Eigen::Vector3d& com,
                             const RobotModel& robot, RobotData& data, const Eigen::VectorXd& q);

  double mass() const { return mass_; }
  const StaticsOptions& options() const { return options_; }

 private:
  struct Workspace;
  Workspace& workspaceFor(const Stance& stance, int torque_rows);
  const StaticsResult& solveValid(const Stance& stance, const Eigen::Vector3d& com,
                                  const JointTorques* torques);
  JointTorques& ownTorques(const RobotModel& robot);

  double mass_;
  StaticsOptions options_;
  std::vector<std::unique_ptr<Workspace>> workspaces_;  // one per contact-type layout
  int last_ = -1;
  StaticsResult empty_result_;                 // for a stance with no contact
  std::unique_ptr<JointTorques> own_torques_;  // for the overloads taking a RobotData
};

/// Whether a world-frame wrench (size 3 for a point contact, 6 for a surface, at the contact
/// point) lies in the contact's wrench cone (see the file comment; the force bounds
/// min/max_normal_force included), checked in the contact frame. Each inequality a·w ≤ b may
/// be violated by at most tol·(1 + Σ|a_j w_j| + |b|), the 1 in N (N·m for the torque rows):
/// relative to the size of its terms, with an absolute floor. When it does not hold and `why`
/// is not null, *why says which inequality fails and by how much (no allocation when *why
/// has 400 characters of capacity).
bool wrenchSatisfiesContact(const Contact& contact, const Eigen::VectorXd& world_wrench, double tol,
                            std::string* why = nullptr);

}  // namespace nspg
