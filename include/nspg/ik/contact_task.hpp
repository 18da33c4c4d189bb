#pragma once
/// \file ik/contact_task.hpp
/// ContactTask (paper Eqs. 8–9): drives a robot frame onto its contact pose.
///
/// Surface contact (6 rows): e = [p_d − p ; log(R_d Rᵀ)], J = ^wJ_f (world-aligned, at the
/// frame origin, linear rows first). Point contact (3 rows): e = p_d − p, J = the linear rows
/// of ^wJ_f; the frame's orientation is free. Upright point contact (5 rows, a wheel): also
/// e = −[n·x ; n·y] with x, y the frame's axes and n the contact normal (zero when the frame's
/// z axis is along n), J = [(x × n)ᵀ ; (y × n)ᵀ] J_ω (J_ω: the angular rows of ^wJ_f), the
/// exact derivative; the rotation about the normal stays free. The IK asks J Δq = λ_c e of one
/// step Δq: position errors in metres, orientation errors in radians.
///
/// A point contact on a ball foot (RobotModel::ballFoot; not upright) drives the ball's centre
/// x = T c instead of the frame's origin, to one radius above the contact point along its
/// normal: e = p_d + r n − x, J = J_v − [R c]× J_ω. The ball turns about its fixed centre
/// between postures (docs/robots.md, "Ball feet").

#include <Eigen/Core>

#include "nspg/robot/kinematics.hpp"
#include "nspg/stance/contact.hpp"

namespace nspg {

class ContactTask {
 public:
  ContactTask(const RobotModel& model, const Contact& contact);

  /// The rows of a contact's task: 3 (point), 5 (upright point), 6 (surface).
  static int rowsOf(const Contact& contact);

  /// Takes a new target pose (same frame, type and rows).
  void setTarget(const Contact& contact);

  int rows() const { return rows_; }
  int frameId() const { return frame_; }
  /// The ball foot this point contact drives, null for a frame's origin.
  const BallFoot* ball() const { return ball_; }

  /// Error e and Jacobian J (rows() x nv) at the kinematics last computed in `data`
  /// (computeFrameJacobians or computeKinematics).
  void compute(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> e,
               Eigen::Ref<Eigen::MatrixXd> J);

  /// Upright contact: the angle between the frame's z axis and the normal at the last
  /// compute(), rad (0 for other contacts).
  double tilt() const { return tilt_; }

  /// ‖p_d − p‖ (m) and, for a surface, the angle of R_d Rᵀ; for an upright point contact, the
  /// angle between the frame's z axis and the normal (rad; 0 for a point contact).
  void residual(const RobotModel& model, const RobotData& data, double* position,
                double* orientation) const;

 private:
  int frame_;
  int rows_;
  const BallFoot* ball_ = nullptr;
  Eigen::Vector3d p_d_;
  Eigen::Matrix3d R_d_;
  Matrix6Xd J6_;
  double tilt_ = 0;
};

/// Where a contact's frame touches at the kinematics in `data`: the frame's origin, or for a
/// point contact on a ball foot the ball's lowest point along the contact's normal,
/// x − r n. The point a held contact's drift is measured from.
Eigen::Vector3d contactPoint(const RobotModel& model, const RobotData& data, int frame,
                             const Contact& contact);

}  // namespace nspg
