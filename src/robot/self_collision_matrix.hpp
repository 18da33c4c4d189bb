#pragma once
// Private: the self-collision pairs of a robot (all link pairs minus adjacent links minus
// the SRDF's disabled pairs, or, when the SRDF disables none, minus MoveIt's "default" and
// "always" pairs, computed once and cached by a hash of the model files).

#include <string>
#include <vector>

#include "robot/robot_model_impl.hpp"
#include "robot/srdf.hpp"

namespace nspg {

void buildSelfCollisionPairs(RobotModel::Impl& robot, const SrdfDocument& srdf,
                             const std::vector<std::string>& model_files,
                             const SelfCollisionMatrixOptions& options);

/// The geometry pairs of robot.pairs on robot.geom (after the geometry is final).
void buildGeometryPairs(RobotModel::Impl& robot);

/// The cache directory in use for `options` (may not exist yet).
std::string selfCollisionCacheDir(const SelfCollisionMatrixOptions& options);

}  // namespace nspg
