#pragma once
/// \file contact_candidates.hpp
/// The frames a robot stands on: for each chain that reaches the ground in a posture (its
/// lowest point within `leg_height` of the robot's lowest point), the frame closest to where
/// its geometry touches the ground, and what kind of contact it makes there (a sole, a foot, a
/// wheel). docs/robots.md gives the rule; `nspg robot info` reports them.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nspg/collision/robot.hpp"
#include "nspg/stance/contact.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

enum class ContactCandidateKind { Sole, Foot, Wheel };

const char* toString(ContactCandidateKind kind);

struct ContactCandidate {
  std::string frame;  ///< the frame to name in a contact
  std::string link;   ///< the link whose geometry touches the ground
  int chain = -1;     ///< index in RobotModel::chains()
  ContactCandidateKind kind = ContactCandidateKind::Foot;
  /// Sole: Surface, with `half_size` the largest rectangle about the frame inside the
  /// footprint; foot and wheel: Point (a wheel upright).
  ContactType type = ContactType::Point;
  bool upright = false;
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
  /// World position of the frame (of a ball foot: the ball's lowest point, where the contact
  /// goes), and its height above the lowest point of its link's geometry (world z), in the
  /// posture analysed.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double clearance = 0.0;
  double ball_radius = 0.0;  ///< m: a ball foot's (RobotModel::ballFoot), 0 for none
  double yaw = 0.0;          ///< heading of the frame's x axis about world z, rad
  /// The centre of the footprint (on the ground, under the link) in the frame's coordinates.
  Eigen::Vector3d ground_point = Eigen::Vector3d::Zero();
};

struct ContactCandidateOptions {
  double leg_height =
      0.05;  ///< m above the robot's lowest point that a chain's lowest point may be
  double footprint_tolerance = 0.01;  ///< m above the lowest point still on the ground
  double min_sole_size = 0.02;        ///< m: a footprint this wide both ways is a sole
};

/// The candidates at posture q (world z up), one per chain that reaches the ground, in chain
/// order. Throws nspg::Error when q has the wrong size or is not finite.
std::vector<ContactCandidate> contactCandidates(const Robot& model, const Eigen::VectorXd& q,
                                                const ContactCandidateOptions& options = {});

/// The contact a candidate makes on a level floor at its position: normal +z, the frame's yaw
/// kept; `friction` μ.
Contact toContact(const ContactCandidate& candidate, double friction = 0.5);

/// The frames that put the candidates more than `max_clearance` above their link's lowest
/// point on the ground: `FRAME_ground`, parent FRAME, at the footprint's centre. 5 mm: half the
/// sink tolerance (a link already that far below its contact's plane has only the rest of it
/// left to roll or tilt) and half ε_touch.
std::vector<FrameSpec> groundFrames(const std::vector<ContactCandidate>& candidates,
                                    double max_clearance = 0.005);

/// One warning per candidate a contact at it would not work well as it is (a frame more than
/// `max_clearance` above its link's lowest point: the link sinks below the contact's plane by
/// that much from the start, or doesn't touch the contact point at all beyond ε_touch; the
/// warning gives the `frames:` entry of groundFrames), naming the frame, the link and the
/// posture; and one when there is no candidate.
std::vector<std::string> contactCandidateWarnings(const RobotModel& model,
                                                  const std::vector<ContactCandidate>& candidates,
                                                  const std::string& posture,
                                                  double max_clearance = 0.005);

struct FlatGroundStance {
  Stance stance;
  double floor_height = 0;  ///< z of the floor, world
};

/// The candidates' contacts on a level floor through the lowest of their ground points: each
/// at its own x, y and yaw, its frame at its clearance above the floor (toContact).
FlatGroundStance flatGroundStance(const std::vector<ContactCandidate>& candidates,
                                  double friction = 0.5);

}  // namespace nspg
