#pragma once
/// \file contact_projection.hpp
/// Interpolated joints alone drift the contacts (centimetres over a long segment): each sample
/// of a segment is projected onto the segment's contacts with a few steps of the hierarchical
/// IK, seeded by the interpolated q and with it as the postural reference (Eq. 13: the contacts
/// first, then the least change from the sample).

#include <Eigen/Core>
#include <memory>

#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

struct ContactProjectionOptions {
  int max_iterations = 5;  ///< IK steps per sample
  double eps_position = 1e-5;
  double eps_orientation = 1e-4;
};

class ContactProjection {
 public:
  explicit ContactProjection(const RobotModel& robot, const ContactProjectionOptions& options = {});
  ~ContactProjection();

  /// q projected onto `stance` (validated by the IK); result().q is the projected sample and
  /// result().worst_position / worst_orientation its contact residuals.
  const IKResult& project(const Stance& stance, const Eigen::VectorXd& q);
  /// The worst contact position residual of q as it is (no step), m.
  double drift(const Stance& stance, const Eigen::VectorXd& q);

 private:
  HierarchicalIK ik_;
};

}  // namespace nspg
