#pragma once
/// \file ik/contact_task.hpp
/// ContactTask (paper Eqs. 8–9): drives a robot frame onto its contact pose.
///
/// Surface contact (6 rows): e = [p_d − p ; log(R_d Rᵀ)], J = ^wJ_f (world-aligned, at the
/// frame origin, linear rows first). Point contact (3 rows): e = p_d − p, J = the linear rows
/// of ^wJ_f; the frame's orientation is free. The IK asks J Δq = λ_c e of one step Δq:
/// position errors in metres, orientation errors in radians.

#include <Eigen/Core>

#include "nspg/contact.hpp"
#include "nspg/kinematics.hpp"

namespace nspg {

class ContactTask {
 public:
  ContactTask(const RobotModel& model, const Contact& contact);

  /// Takes a new target pose (same frame and type).
  void setTarget(const Contact& contact);

  int rows() const { return rows_; }
  int frameId() const { return frame_; }

  /// Error e and Jacobian J (rows() x nv) at the kinematics last computed in `data`
  /// (computeFrameJacobians or computeKinematics).
  void compute(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> e,
               Eigen::Ref<Eigen::MatrixXd> J);

  /// ‖p_d − p‖ (m) and, for a surface, the angle of R_d Rᵀ (rad; 0 for a point contact).
  void residual(const RobotModel& model, const RobotData& data, double* position,
                double* orientation) const;

 private:
  int frame_;
  int rows_;
  Eigen::Vector3d p_d_;
  Eigen::Matrix3d R_d_;
  Matrix6Xd J6_;
};

}  // namespace nspg
