#include "nspg/collision/robot.hpp"

namespace nspg {

Robot::Robot(const RobotSource& source, const CollisionModelOptions& options)
    : RobotModel(source), collision_(*this, options) {
  warnings_ = RobotModel::warnings();
  warnings_.insert(warnings_.end(), collision_.warnings().begin(), collision_.warnings().end());
}

}  // namespace nspg
