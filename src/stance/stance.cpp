#include "nspg/stance/stance.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "nspg/robot/robot_model.hpp"

namespace nspg {

const char* toString(ContactType type) {
  switch (type) {
    case ContactType::Point:
      return "point";
    case ContactType::Surface:
      return "surface";
  }
  return "unknown";
}

int Stance::wrenchSize() const {
  int size = 0;
  for (const Contact& c : contacts) size += c.wrenchSize();
  return size;
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

[[noreturn]] void fail(int index, const Contact& c, const std::string& what) {
  throw Error("stance: contact " + std::to_string(index) + " (frame '" + c.frame + "'): " + what);
}

/// The checks that need no robot (validateStance's contract, see stance.hpp).
void checkContact(const Stance& stance, int i) {
  const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
  if (c.frame.empty()) fail(i, c, "frame: the frame name is empty");
  if (c.type != ContactType::Point && c.type != ContactType::Surface)
    fail(i, c, "type: not a point or a surface contact");
  if (!c.position.allFinite())
    fail(i, c,
         "position: must be finite, got (" + num(c.position.x()) + ", " + num(c.position.y()) +
             ", " + num(c.position.z()) + ")");
  const double qn = c.orientation.coeffs().norm();
  if (!(std::abs(qn - 1.0) <= 1e-6))
    fail(i, c,
         "orientation: the quaternion (x y z w) must have unit norm (within 1e-6), got norm " +
             num(qn));
  if (!(c.friction > 0.0) || !std::isfinite(c.friction))
    fail(i, c, "friction: μ must be a finite number > 0, got " + num(c.friction));
  if (!(c.half_size.x() >= 0.0) || !(c.half_size.y() >= 0.0) || !c.half_size.allFinite())
    fail(i, c,
         "half_size: must be finite and >= 0, got (" + num(c.half_size.x()) + ", " +
             num(c.half_size.y()) + ")");
  if (c.type == ContactType::Surface && (c.half_size.x() <= 0.0 || c.half_size.y() <= 0.0))
    fail(i, c,
         "half_size: a surface contact needs positive half-sizes (X, Y), got (" +
             num(c.half_size.x()) + ", " + num(c.half_size.y()) + ")");
  if (c.upright && c.type != ContactType::Point)
    fail(i, c,
         "upright: only a point contact can be upright (a surface contact holds its whole "
         "orientation)");
  if (!(c.min_normal_force >= 0.0) || !std::isfinite(c.min_normal_force))
    fail(i, c, "min_normal_force: must be finite and >= 0 N, got " + num(c.min_normal_force));
  if (std::isnan(c.max_normal_force))
    fail(i, c, "max_normal_force: must be a number (+inf for no bound), got NaN");
  if (c.min_normal_force > c.max_normal_force)
    fail(i, c,
         "min_normal_force (" + num(c.min_normal_force) + " N) exceeds max_normal_force (" +
             num(c.max_normal_force) + " N)");
  for (int j = 0; j < i; ++j)
    if (stance.contacts[static_cast<std::size_t>(j)].frame == c.frame)
      fail(i, c, "frame: already used by contact " + std::to_string(j));
}

}  // namespace

void validateStance(const Stance& stance) {
  for (int i = 0; i < stance.size(); ++i) checkContact(stance, i);
}

void validateStance(const Stance& stance, const RobotModel& robot) {
  for (int i = 0; i < stance.size(); ++i) {
    checkContact(stance, i);
    const Contact& c = stance.contacts[static_cast<std::size_t>(i)];
    if (!robot.hasFrame(c.frame)) {
      std::string detail = "robot '" + robot.name() + "' has no such frame";
      try {
        robot.frameId(c.frame);  // throws with the closest frame names
      } catch (const Error& e) {
        detail = e.what();
      }
      fail(i, c, "frame: unknown frame: " + detail);
    }
  }
}

std::string contactFrameWarning(const RobotModel& robot, const std::string& frame) {
  if (!robot.hasFrame(frame)) return "";
  const auto& model = pinocchioModel(robot);
  const auto joint = model.frames[static_cast<std::size_t>(robot.frameId(frame))].parentJoint;
  for (const auto& link : robot.linksWithCollisionElements())
    if (model.existFrame(link, pinocchio::BODY) &&
        static_cast<pinocchio::JointIndex>(jointOfLink(model, link)) == joint)
      return "";
  return "no link moving with it has collision geometry (joint '" + model.names[joint] +
         "'): the checks can't see what touches this contact";
}

std::vector<std::string> stanceWarnings(const Stance& stance, const RobotModel& robot) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < stance.contacts.size(); ++k) {
    const std::string& frame = stance.contacts[k].frame;
    const std::string w = contactFrameWarning(robot, frame);
    if (!w.empty())
      out.push_back("contact " + std::to_string(k) + " (frame '" + frame + "'): " + w);
  }
  return out;
}

const BallFoot* contactBall(const RobotModel& robot, int frame_id, const Contact& contact) {
  if (contact.type != ContactType::Point || contact.upright) return nullptr;
  return robot.ballFoot(frame_id);
}

}  // namespace nspg
