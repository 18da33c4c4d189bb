#pragma once
/// \file contact.hpp
/// A contact of a stance (paper §3.1): a robot frame, its type, its desired pose in the
/// world, the friction coefficient μ and, for a surface, the half-sizes of its rectangle.
/// The contact normal is the z axis of `orientation`, pointing from the environment into
/// the robot. A point contact constrains the frame's position only (3-D force); a surface
/// contact constrains its pose (6-D wrench). An upright point contact (a wheel) also holds the
/// frame's z axis along the normal, its rotation about the normal free: CENTAURO's contact_i
/// frames have the steering axis as z and the wheel's rolling axis as y.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>

namespace nspg {

enum class ContactType { Point, Surface };

struct Contact {
  std::string frame;
  ContactType type = ContactType::Point;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< ^wR_c, z = normal
  double friction = 0.5;                                            ///< μ > 0
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();              ///< X, Y (surface only)
  /// Bounds on the normal force f_z (contact frame), N; and on |f_x|, |f_y|, |τ|.
  double min_normal_force = 0.0;
  double max_normal_force = std::numeric_limits<double>::infinity();
  /// Point contact only: hold the frame's z axis along the normal (two more IK rows).
  bool upright = false;

  /// ^wR_c.
  Eigen::Matrix3d rotation() const { return orientation.toRotationMatrix(); }
  /// 3 for a point contact, 6 for a surface contact.
  int wrenchSize() const { return type == ContactType::Point ? 3 : 6; }
};

const char* toString(ContactType type);

}  // namespace nspg
