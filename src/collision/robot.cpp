#include "nspg/collision/robot.hpp"

#include "collision/ball_feet.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

Robot::Robot(const RobotSource& source, const CollisionModelOptions& options)
    : RobotModel(source), collision_(*this, options) {
  PlacedGeometry placed(*this, defaultPosture());  // both analyses at one placement
  setBallFeet(findBallFeet(*this, placed));
  frame_depth_ = frameDepths(*this, placed);
  // the candidates again, their ball feet known: the warnings robot info gives
  for (const auto& c : contactCandidates(*this, defaultPosture()))
    for (const auto& w : contactCandidateWarnings(*this, {c}, defaultPostureName()))
      foot_warnings_[c.frame] = w;
  warnings_ = RobotModel::warnings();
  warnings_.insert(warnings_.end(), collision_.warnings().begin(), collision_.warnings().end());
}

std::string Robot::contactWarning(const Contact& contact) const {
  const std::string w = contactFrameWarning(*this, contact.frame);
  if (!w.empty() || contact.type != ContactType::Point || contact.upright) return w;
  const auto it = foot_warnings_.find(contact.frame);
  return it == foot_warnings_.end() ? "" : it->second;
}

}  // namespace nspg
