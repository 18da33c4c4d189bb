#pragma once
/// \file stance.hpp
/// A stance σ = {c_1 ... c_k}: the set of active contacts (paper §3.1).

#include <string>
#include <vector>

#include "nspg/stance/contact.hpp"

namespace nspg {

class RobotModel;

struct Stance {
  std::vector<Contact> contacts;

  int size() const { return static_cast<int>(contacts.size()); }
  /// Sum of the contacts' wrench sizes (3 per point, 6 per surface).
  int wrenchSize() const;
};

/// Checks a stance against a robot: every frame exists, μ > 0, unit quaternion, finite
/// numbers, non-negative half-sizes (positive for a surface), consistent force bounds, no
/// frame twice. Throws nspg::Error naming the contact (index and frame) and the field.
void validateStance(const Stance& stance, const RobotModel& robot);

/// The same checks without a robot (frames are not checked).
void validateStance(const Stance& stance);

/// What is valid but can't work as meant: a contact whose frame moves with no collision
/// geometry (no link on its joint has any), so the contact exemption has no link to exempt
/// and its foot's contact with the ground goes unchecked. One line per such frame, naming it.
std::vector<std::string> stanceWarnings(const Stance& stance, const RobotModel& robot);

/// The same for one frame: why a contact at it can't work as meant, or empty.
std::string contactFrameWarning(const RobotModel& robot, const std::string& frame);

/// The ball foot a contact on frame `frame_id` drives (RobotModel::ballFoot), null for none: a
/// point contact's, never a wheel's (upright) or a surface's (docs/robots.md, "Ball feet").
const BallFoot* contactBall(const RobotModel& robot, int frame_id, const Contact& contact);

}  // namespace nspg
