#pragma once
/// \file cubic_segment.hpp
/// The interpolation between two consecutive postures (Appendix A): a third-order polynomial
/// in time with zero velocity at both ends, on the configuration manifold (the floating base
/// on SE(3) through Pinocchio's integrate/difference, continuous joints the shorter way round):
///   q(t) = q0 ⊕ s(τ) Δ,   Δ = q1 ⊖ q0,   s(τ) = 3τ² − 2τ³,   τ = t / T,
///   v(t) = ṡ(τ) Δ = 6 τ (1 − τ) / T · Δ,
/// so each tangent coordinate's speed peaks at t = T/2 with 1.5 |Δ_k| / T.

#include <Eigen/Core>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

/// The smallest T that keeps every joint within its velocity limit, 1.5 |Δ_k| / T ≤ v̄_k
/// (joints without a finite positive limit and the floating base do not bound it), times
/// `factor` (≥ 1; throws nspg::Error otherwise). 0 when q1 = q0.
double minimumCubicDuration(const RobotModel& robot, const Eigen::VectorXd& q0,
                            const Eigen::VectorXd& q1, double factor = 1.0);

class CubicSegment {
 public:
  /// Throws nspg::Error for configurations of the wrong size or not finite, or a negative or
  /// non-finite duration.
  CubicSegment(const RobotModel& robot, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
               double duration);

  double duration() const { return duration_; }
  const Eigen::VectorXd& start() const { return q0_; }
  const Eigen::VectorXd& end() const { return q1_; }
  /// Δ = q1 ⊖ q0 (size nv).
  const Eigen::VectorXd& displacement() const { return delta_; }

  /// s(τ) = 3τ² − 2τ³ at t, t clamped into [0, T] (1 for a segment of no duration): how far
  /// along Δ the segment is at t.
  double progress(double t) const;
  /// q(t), t clamped into [0, T]; no allocation once q has size nq.
  void configuration(double t, Eigen::VectorXd& q) const;
  /// v(t) in Pinocchio's tangent (the base's in its local frame); size nv.
  void velocity(double t, Eigen::VectorXd& v) const;

 private:
  const RobotModel* robot_;
  Eigen::VectorXd q0_, q1_, delta_;
  double duration_;
};

}  // namespace nspg
