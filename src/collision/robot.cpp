#include "nspg/collision/robot.hpp"

#include "collision/ball_feet.hpp"

namespace nspg {

Robot::Robot(const RobotSource& source, const CollisionModelOptions& options)
    : RobotModel(source), collision_(*this, options) {
  setBallFeet(findBallFeet(*this));
  warnings_ = RobotModel::warnings();
  warnings_.insert(warnings_.end(), collision_.warnings().begin(), collision_.warnings().end());
}

}  // namespace nspg
