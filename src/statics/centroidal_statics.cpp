#include "nspg/statics/centroidal_statics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "nspg/core/error.hpp"
#include "util/numeric.hpp"

namespace nspg {
namespace {

constexpr int kPointRows = 5;     // Eq. 16a: 4 pyramid faces + the normal-force row
constexpr int kSurfaceRows = 17;  // + Eq. 16b: 4 CoP rows + Eq. 16c: 8 yaw rows

/// The friction coefficient of the square pyramid inscribed in the cone of μ.
double inscribedMu(double mu) { return mu / std::sqrt(2.0); }

int rowsOf(ContactType t) { return t == ContactType::Point ? kPointRows : kSurfaceRows; }
int colsOf(ContactType t) { return t == ContactType::Point ? 3 : 6; }

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

/// Eqs. 16a–c in the contact frame: C·w_local ≤ 0 row by row, except row 4 (f_z, bounded by
/// the normal-force limits). Rows: 0–3 pyramid |f_x|, |f_y| ≤ μ'f_z; 4 f_z; for a surface
/// 5–8 CoP |τ_x| ≤ Y f_z, |τ_y| ≤ X f_z; 9–12 τ_z ≤ τ_max and 13–16 τ_z ≥ τ_min (Caron et
/// al. 2015, one row per sign pattern of the two absolute values).
void localConeRows(const Contact& c, Eigen::Matrix<double, kSurfaceRows, 6>& C) {
  const double mu = inscribedMu(c.friction);
  C.setZero();
  C.row(0) << 1, 0, -mu, 0, 0, 0;
  C.row(1) << -1, 0, -mu, 0, 0, 0;
  C.row(2) << 0, 1, -mu, 0, 0, 0;
  C.row(3) << 0, -1, -mu, 0, 0, 0;
  C.row(4) << 0, 0, 1, 0, 0, 0;
  if (c.type == ContactType::Point) return;
  const double X = c.half_size.x(), Y = c.half_size.y();
  C.row(5) << 0, 0, -Y, 1, 0, 0;
  C.row(6) << 0, 0, -Y, -1, 0, 0;
  C.row(7) << 0, 0, -X, 0, 1, 0;
  C.row(8) << 0, 0, -X, 0, -1, 0;
  int r = 9;
  for (double s1 : {1.0, -1.0})
    for (double s2 : {1.0, -1.0}) {
      // s1(Y f_x + μ'τ_x) + s2(X f_y + μ'τ_y) − μ'(X+Y) f_z + τ_z ≤ 0
      C.row(r) << s1 * Y, s2 * X, -mu * (X + Y), s1 * mu, s2 * mu, 1.0;
      // s1(Y f_x − μ'τ_x) + s2(X f_y − μ'τ_y) − μ'(X+Y) f_z − τ_z ≤ 0
      C.row(r + 4) << s1 * Y, s2 * X, -mu * (X + Y), -s1 * mu, -s2 * mu, -1.0;
      ++r;
    }
}

/// One inequality "value ≤ 0" of the wrench-cone check, with the magnitude of its terms.
struct Check {
  const char* name;
  double value;
  double scale;
};

/// The check behind wrenchSatisfiesContact, with the absolute floor of the tolerance (in N,
/// and N·m for the torque rows) as a parameter: each "value ≤ 0" may reach
/// tol·(floor + scale).
bool checkWrench(const Contact& contact, const Eigen::VectorXd& world_wrench, double tol,
                 double floor, std::string* why) {
  char buf[400];
  auto say = [&](int len) {
    if (why != nullptr && len > 0) why->assign(buf);
    return false;
  };
  const int size = contact.wrenchSize();
  if (world_wrench.size() != size)
    return say(std::snprintf(buf, sizeof buf, "wrench has %d components, a %s contact has %d",
                             static_cast<int>(world_wrench.size()), toString(contact.type), size));
  if (!world_wrench.allFinite()) return say(std::snprintf(buf, sizeof buf, "wrench is not finite"));

  // Into the contact frame (z = normal).
  const Eigen::Matrix3d Rt = contact.orientation.normalized().toRotationMatrix().transpose();
  const Eigen::Vector3d f = Rt * world_wrench.head<3>();
  const Eigen::Vector3d t =
      size == 6 ? Eigen::Vector3d(Rt * world_wrench.tail<3>()) : Eigen::Vector3d::Zero();
  const double mu = inscribedMu(contact.friction);
  const double X = contact.half_size.x(), Y = contact.half_size.y();

  Check checks[8];
  int k = 0;
  checks[k++] = {"friction pyramid |f_x| <= mu/sqrt(2) f_z", std::abs(f.x()) - mu * f.z(),
                 std::abs(f.x()) + mu * std::abs(f.z())};
  checks[k++] = {"friction pyramid |f_y| <= mu/sqrt(2) f_z", std::abs(f.y()) - mu * f.z(),
                 std::abs(f.y()) + mu * std::abs(f.z())};
  checks[k++] = {"f_z >= min_normal_force", contact.min_normal_force - f.z(),
                 std::abs(contact.min_normal_force) + std::abs(f.z())};
  if (std::isfinite(contact.max_normal_force))
    checks[k++] = {"f_z <= max_normal_force", f.z() - contact.max_normal_force,
                   std::abs(contact.max_normal_force) + std::abs(f.z())};
  if (contact.type == ContactType::Surface) {
    checks[k++] = {"CoP |tau_x| <= Y f_z", std::abs(t.x()) - Y * f.z(),
                   std::abs(t.x()) + Y * std::abs(f.z())};
    checks[k++] = {"CoP |tau_y| <= X f_z", std::abs(t.y()) - X * f.z(),
                   std::abs(t.y()) + X * std::abs(f.z())};
    const double yaw_scale = std::abs(t.z()) + Y * std::abs(f.x()) + X * std::abs(f.y()) +
                             mu * (std::abs(t.x()) + std::abs(t.y())) +
                             mu * (X + Y) * std::abs(f.z());
    const double tau_max =
        mu * (X + Y) * f.z() - std::abs(Y * f.x() + mu * t.x()) - std::abs(X * f.y() + mu * t.y());
    const double tau_min =
        -mu * (X + Y) * f.z() + std::abs(Y * f.x() - mu * t.x()) + std::abs(X * f.y() - mu * t.y());
    checks[k++] = {"yaw torque tau_z <= tau_max", t.z() - tau_max, yaw_scale};
    checks[k++] = {"yaw torque tau_z >= tau_min", tau_min - t.z(), yaw_scale};
  }
  for (int i = 0; i < k; ++i) {
    if (checks[i].value <= tol * (floor + checks[i].scale)) continue;
    if (size == 6)
      return say(std::snprintf(buf, sizeof buf,
                               "%s violated by %.4g (contact frame: f = (%.6g, %.6g, %.6g) N, "
                               "tau = (%.6g, %.6g, %.6g) N m)",
                               checks[i].name, checks[i].value, f.x(), f.y(), f.z(), t.x(), t.y(),
                               t.z()));
    return say(std::snprintf(buf, sizeof buf,
                             "%s violated by %.4g (contact frame: f = (%.6g, %.6g, %.6g) N)",
                             checks[i].name, checks[i].value, f.x(), f.y(), f.z()));
  }
  return true;
}

/// Moves a world-frame wrench that is within tolerance of its cone onto the cone: clamps, in
/// the contact frame, f_z to its bounds, then f_x, f_y to the pyramid, then τ_x, τ_y to the
/// CoP rectangle, then τ_z to [τ_min, τ_max] (non-empty once the others hold). Each step
/// keeps the earlier ones, so the result is in the cone up to rounding.
void clampIntoCone(const Contact& c, Eigen::VectorXd& world_wrench) {
  const Eigen::Matrix3d R = c.orientation.normalized().toRotationMatrix();
  Eigen::Vector3d f = R.transpose() * world_wrench.head<3>();
  const double mu = inscribedMu(c.friction);
  auto clamp = [](double v, double lo, double hi) { return std::min(std::max(v, lo), hi); };
  f.z() = clamp(f.z(), c.min_normal_force, c.max_normal_force);
  f.x() = clamp(f.x(), -mu * f.z(), mu * f.z());
  f.y() = clamp(f.y(), -mu * f.z(), mu * f.z());
  world_wrench.head<3>() = R * f;
  if (c.type != ContactType::Surface) return;
  const double X = c.half_size.x(), Y = c.half_size.y();
  Eigen::Vector3d t = R.transpose() * world_wrench.tail<3>();
  t.x() = clamp(t.x(), -Y * f.z(), Y * f.z());
  t.y() = clamp(t.y(), -X * f.z(), X * f.z());
  const double tau_max =
      mu * (X + Y) * f.z() - std::abs(Y * f.x() + mu * t.x()) - std::abs(X * f.y() + mu * t.y());
  const double tau_min =
      -mu * (X + Y) * f.z() + std::abs(Y * f.x() - mu * t.x()) + std::abs(X * f.y() - mu * t.y());
  t.z() = clamp(t.z(), tau_min, tau_max);
  world_wrench.tail<3>() = R * t;
}

}  // namespace

bool wrenchSatisfiesContact(const Contact& contact, const Eigen::VectorXd& world_wrench, double tol,
                            std::string* why) {
  return checkWrench(contact, world_wrench, tol, 1.0, why);
}

/// The QP of one contact-type layout: its solver and every matrix, sized once.
struct CentroidalStatics::Workspace {
  std::vector<ContactType> layout;
  std::vector<int> col, row;  // first variable / constraint row of each contact
  int n = 0, m = 0;
  int torque_row = 0, torque_rows = 0;  // the effort-limit rows, after the cone rows
  Eigen::MatrixXd G, WG, H, A;
  Eigen::VectorXd g, lbA, ubA, lb, ub, x;
  std::unique_ptr<QpSolver> solver;
  StaticsResult result;
  std::string why;  // scratch for wrenchSatisfiesContact

  Workspace(const Stance& stance, int t_rows, const StaticsOptions& o) {
    for (const Contact& c : stance.contacts) {
      layout.push_back(c.type);
      col.push_back(n);
      row.push_back(m);
      n += colsOf(c.type);
      m += rowsOf(c.type);
    }
    torque_row = m;
    torque_rows = t_rows;
    m += t_rows;
    G.setZero(6, n);
    WG.setZero(6, n);
    H.setZero(n, n);
    A.setZero(m, n);
    g.setZero(n);
    lbA.setZero(m);
    ubA.setZero(m);
    lb.setConstant(n, -o.force_limit);  // Eq. 14b, in units of the weight
    ub.setConstant(n, o.force_limit);
    x.setZero(n);
    solver = makeQpSolver(o.backend, n, m, o.qp);
    result.F.setZero(n);
    for (ContactType t : layout) result.wrenches.emplace_back(Eigen::VectorXd::Zero(colsOf(t)));
    result.reason.reserve(1024);
    why.reserve(512);
  }

  bool matches(const Stance& stance, int t_rows) const {
    if (static_cast<int>(layout.size()) != stance.size() || torque_rows != t_rows) return false;
    for (std::size_t i = 0; i < layout.size(); ++i)
      if (layout[i] != stance.contacts[i].type) return false;
    return true;
  }
};

CentroidalStatics::CentroidalStatics(double mass, const StaticsOptions& options)
    : mass_(mass), options_(options) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(mass))
    throw Error("CentroidalStatics: the mass must be finite and > 0 kg, got " +
                std::to_string(mass));
  const struct {
    const char* name;
    double value;
    bool zero_ok;
  } opts[] = {{"gravity", options.gravity, false},
              {"eps_force", options.eps_force, false},
              {"eps_moment", options.eps_moment, false},
              {"force_limit", options.force_limit, false},
              {"moment_weight", options.moment_weight, false},
              {"regularization", options.regularization, false},
              {"constraint_tolerance", options.constraint_tolerance, true}};
  for (const auto& o : opts)
    if (!(positive(o.value) || (o.zero_ok && o.value == 0.0)))
      throw Error(std::string("CentroidalStatics: option ") + o.name +
                  " must be finite and > 0, got " + std::to_string(o.value));
  empty_result_.solved = true;
  empty_result_.qp_status = QpStatus::Solved;
  empty_result_.force_residual = 1.0;
  empty_result_.reason = "no contacts: nothing balances gravity";
}

CentroidalStatics::~CentroidalStatics() = default;
CentroidalStatics::CentroidalStatics(CentroidalStatics&&) noexcept = default;
CentroidalStatics& CentroidalStatics::operator=(CentroidalStatics&&) noexcept = default;

CentroidalStatics::Workspace& CentroidalStatics::workspaceFor(const Stance& stance,
                                                              int torque_rows) {
  if (last_ >= 0 && workspaces_[static_cast<std::size_t>(last_)]->matches(stance, torque_rows))
    return *workspaces_[static_cast<std::size_t>(last_)];
  for (std::size_t i = 0; i < workspaces_.size(); ++i)
    if (workspaces_[i]->matches(stance, torque_rows)) {
      last_ = static_cast<int>(i);
      return *workspaces_[i];
    }
  workspaces_.push_back(std::make_unique<Workspace>(stance, torque_rows, options_));
  last_ = static_cast<int>(workspaces_.size()) - 1;
  return *workspaces_.back();
}

/// Eq. 14: the cost 14a from the balance of Eq. 15, the bounds 14b and the cone rows 14c–e,
/// solved by the layout's QP; then the wrenches are checked in their cones and the residuals
/// of Eq. 15 decide stability.
const StaticsResult& CentroidalStatics::solve(const Stance& stance, const Eigen::Vector3d& com) {
  return solve(stance, com, static_cast<const JointTorques*>(nullptr));
}

const StaticsResult& CentroidalStatics::solve(const BoundStance& stance,
                                              const Eigen::Vector3d& com) {
  return solveValid(stance.stance(), com, nullptr);
}

const StaticsResult& CentroidalStatics::solve(const Stance& stance, const Eigen::Vector3d& com,
                                              const JointTorques* torques) {
  validateStance(stance);
  return solveValid(stance, com, torques);
}

const StaticsResult& CentroidalStatics::solve(const BoundStance& stance, const Eigen::Vector3d& com,
                                              const JointTorques* torques) {
  return solveValid(stance.stance(), com, torques);
}

JointTorques& CentroidalStatics::ownTorques(const RobotModel& robot) {
  if (!own_torques_ || &own_torques_->robot() != &robot)
    own_torques_ = std::make_unique<JointTorques>(robot);
  return *own_torques_;
}

const StaticsResult& CentroidalStatics::solve(const BoundStance& stance, const Eigen::Vector3d& com,
                                              const RobotModel& robot, RobotData& data,
                                              const Eigen::VectorXd& q) {
  JointTorques& t = ownTorques(robot);
  t.update(data, q, stance);
  return solveValid(stance.stance(), com, &t);
}

const StaticsResult& CentroidalStatics::solve(const Stance& stance, const Eigen::Vector3d& com,
                                              const RobotModel& robot, RobotData& data,
                                              const Eigen::VectorXd& q) {
  validateStance(stance, robot);
  JointTorques& t = ownTorques(robot);
  t.update(data, q, stance);
  return solveValid(stance, com, &t);
}

const StaticsResult& CentroidalStatics::solveValid(const Stance& stance, const Eigen::Vector3d& com,
                                                   const JointTorques* torques) {
  if (!com.allFinite()) throw Error("CentroidalStatics::solve: the CoM position is not finite");
  if (options_.torque_limits && torques == nullptr)
    throw Error(
        "CentroidalStatics::solve: torque_limits is on but no joint torques were given (use "
        "a solve() taking a JointTorques or a RobotData)");
  if (torques) {
    bool same = torques->numContacts() == stance.size();
    for (int i = 0; same && i < stance.size(); ++i)
      same = torques->wrenchSize(i) == stance.contacts[static_cast<std::size_t>(i)].wrenchSize();
    if (!same)
      throw Error(
          "CentroidalStatics::solve: the joint torques were updated for another stance "
          "(JointTorques::update with this one first)");
  }
  if (stance.size() == 0) return empty_result_;

  const int torque_rows =
      options_.torque_limits ? static_cast<int>(torques->limitedIndices().size()) : 0;
  Workspace& ws = workspaceFor(stance, torque_rows);
  StaticsResult& res = ws.result;
  const double weight = mass_ * options_.gravity;  // the unit of the QP's wrenches

  // Eq. 15 in units of the weight: G x + b with x = F/(m|g|), b = m g/(m|g|) = (0, 0, −1, 0, 0,
  // 0); force rows Σ f_i, moment rows Σ (p_i − c) × f_i + Σ τ_i (metres).
  for (int i = 0; i < stance.size(); ++i) {
    const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
    const int j = ws.col[static_cast<std::size_t>(i)];
    ws.G.block<3, 3>(0, j).setIdentity();
    ws.G.block<3, 3>(3, j) = skew(c.position - com);
    if (c.type == ContactType::Surface) ws.G.block<3, 3>(3, j + 3).setIdentity();
  }
  // Eq. 14a as ½xᵀHx + gᵀx: H = GᵀW1G + W2, g = GᵀW1b = −(row 2 of G)ᵀ (a force row, weight 1).
  ws.WG.topRows<3>() = ws.G.topRows<3>();
  ws.WG.bottomRows<3>() = options_.moment_weight * ws.G.bottomRows<3>();
  ws.H.noalias() = ws.G.transpose() * ws.WG;
  ws.H.diagonal().array() += options_.regularization;
  ws.g = -ws.G.row(2).transpose();

  // Eqs. 14c–e: each contact's cone rows, written in its frame and rotated to the world
  // (C_i·diag(R_iᵀ, R_iᵀ) acting on the world wrench).
  Eigen::Matrix<double, kSurfaceRows, 6> C;
  for (int i = 0; i < stance.size(); ++i) {
    const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
    const int r = ws.row[static_cast<std::size_t>(i)], j = ws.col[static_cast<std::size_t>(i)];
    const int rows = rowsOf(c.type);
    const Eigen::Matrix3d Rt = c.orientation.normalized().toRotationMatrix().transpose();
    localConeRows(c, C);
    ws.A.block(r, j, rows, 3).noalias() = C.topLeftCorner(rows, 3) * Rt;
    if (c.type == ContactType::Surface)
      ws.A.block(r, j + 3, rows, 3).noalias() = C.topRightCorner(rows, 3) * Rt;
    ws.lbA.segment(r, rows).setConstant(-kInf);
    ws.ubA.segment(r, rows).setZero();
    ws.lbA[r + 4] = c.min_normal_force / weight;
    ws.ubA[r + 4] = c.max_normal_force / weight;  // +inf stays +inf
  }

  // The effort limits: |τ_v| ≤ τ_max,v with τ = g − Σ J_cᵀ w_c, in units of the weight
  // (metres): (−τ_max − g)/(m|g|) ≤ −Σ J_cᵀ x_c ≤ (τ_max − g)/(m|g|).
  for (int k = 0; k < ws.torque_rows; ++k) {
    const int v = torques->limitedIndices()[static_cast<std::size_t>(k)];
    const int r = ws.torque_row + k;
    for (int i = 0; i < stance.size(); ++i) {
      const int j = ws.col[static_cast<std::size_t>(i)], size = torques->wrenchSize(i);
      ws.A.block(r, j, 1, size) = -torques->contactJacobian(i).block(0, v, size, 1).transpose();
    }
    const double g = torques->gravityTorques()[v], limit = torques->effortLimits()[v];
    ws.lbA[r] = (-limit - g) / weight;
    ws.ubA[r] = (limit - g) / weight;
  }

  const QpStatus status = ws.solver->solve(ws.H, ws.g, ws.A, ws.lbA, ws.ubA, ws.lb, ws.ub, ws.x);
  res.qp_status = status;
  res.solved = status == QpStatus::Solved;
  res.stable = false;
  res.reason.clear();
  res.torques_computed = false;
  res.worst_torque_ratio = kNaN;
  res.worst_torque_joint = -1;
  char buf[640];
  if (!res.solved) {
    res.F.setZero();
    for (auto& w : res.wrenches) w.setZero();
    res.force_residual = res.moment_residual = kNaN;
    std::snprintf(buf, sizeof buf, "statics QP not solved (%s: %s)%s", toString(options_.backend),
                  toString(status),
                  ws.torque_rows > 0 ? " with the joint effort limits as constraints" : "");
    res.reason.assign(buf);
    return res;
  }

  // Every wrench must really be in its cone. The solvers meet the rows only to their own
  // tolerance: check each wrench in its contact's frame, relative to the weight; one that is
  // off by more is a failure. Those within tolerance are clamped onto their cone (a change
  // below constraint_tolerance·m|g|), so a returned wrench satisfies wrenchSatisfiesContact
  // to rounding, and the residuals below are those of the clamped wrenches.
  res.F.noalias() = weight * ws.x;
  for (int i = 0; i < stance.size(); ++i) {
    const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
    Eigen::VectorXd& w = res.wrenches[static_cast<std::size_t>(i)];
    const int j = ws.col[static_cast<std::size_t>(i)];
    w = res.F.segment(j, c.wrenchSize());
    if (!checkWrench(c, w, options_.constraint_tolerance, weight, &ws.why)) {
      if (res.reason.empty()) {  // report the first
        std::snprintf(buf, sizeof buf, "contact %d (frame '%.100s'): %s", i, c.frame.c_str(),
                      ws.why.c_str());
        res.reason.assign(buf);
      }
    } else {
      clampIntoCone(c, w);
      res.F.segment(j, c.wrenchSize()) = w;
    }
  }

  // Residuals of the balance (Eq. 15), from the physical wrenches.
  Eigen::Vector3d force = Eigen::Vector3d(0.0, 0.0, -weight);  // m g
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < stance.size(); ++i) {
    const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& w = res.wrenches[static_cast<std::size_t>(i)];
    force += w.head<3>();
    moment += (c.position - com).cross(Eigen::Vector3d(w.head<3>()));
    if (c.type == ContactType::Surface) moment += w.tail<3>();
  }
  res.force_residual = force.norm() / weight;
  res.moment_residual = moment.norm() / weight;

  // The joint torques of these wrenches, and the worst limited joint.
  int worst_v = -1;
  if (torques) {
    torques->torques(res.wrenches, res.tau);
    res.worst_torque_ratio = torques->worstRatio(res.tau, &worst_v);
    res.worst_torque_joint = worst_v >= 0 ? torques->jointOfTangent(worst_v) : -1;
    res.torques_computed = true;
  }
  auto jointName = [&](int v) {
    return torques->robot()
        .jointNames()[static_cast<std::size_t>(torques->jointOfTangent(v))]
        .c_str();
  };
  if (!res.reason.empty()) return res;  // a wrench outside its cone

  if (res.force_residual > options_.eps_force || res.moment_residual > options_.eps_moment) {
    const int len = std::snprintf(
        buf, sizeof buf,
        "not balanced: force residual %.3g (eps %.3g), moment residual %.3g m (eps %.3g m)",
        res.force_residual, options_.eps_force, res.moment_residual, options_.eps_moment);
    // With the effort limits as rows, the joint whose limit is binding is the likely cause.
    if (ws.torque_rows > 0 && worst_v >= 0 && res.worst_torque_ratio >= 1.0 - 1e-3 && len > 0)
      std::snprintf(buf + len, sizeof buf - static_cast<std::size_t>(len),
                    " within the joint effort limits: joint '%.100s' at its limit (|tau| = %.4g "
                    "of %.4g N m)",
                    jointName(worst_v), std::abs(res.tau[worst_v]),
                    torques->effortLimits()[worst_v]);
    res.reason.assign(buf);
    return res;
  }
  if (ws.torque_rows > 0) {
    // The QP meets its rows only to its tolerance, and the cone clamping moves the wrenches
    // by up to constraint_tolerance·m|g|: each limit may be exceeded by that much.
    for (int v : torques->limitedIndices()) {
      const double limit = torques->effortLimits()[v];
      if (std::abs(res.tau[v]) <= limit + options_.constraint_tolerance * (weight + limit))
        continue;
      std::snprintf(buf, sizeof buf,
                    "joint '%.100s' torque |tau| = %.4g N m beyond its effort limit %.4g N m "
                    "(ratio %.4g)",
                    jointName(v), std::abs(res.tau[v]), limit, std::abs(res.tau[v]) / limit);
      res.reason.assign(buf);
      return res;
    }
  }
  res.stable = true;
  return res;
}

}  // namespace nspg
