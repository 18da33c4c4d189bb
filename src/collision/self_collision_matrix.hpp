#pragma once
// Private: the self-collision pairs of a robot (all link pairs minus adjacent links minus
// the SRDF's disabled pairs, or, when the SRDF disables none, minus MoveIt's "default" and
// "always" pairs, computed once and cached by a hash of the model files).

#include <string>
#include <vector>

#include "collision/collision_model_impl.hpp"

namespace nspg {

/// robot.pairs and robot.disabled of `robot`'s collision links (collision.collision_links);
/// the matrix's cache is keyed by a hash of robot.modelFiles().
void buildSelfCollisionPairs(const RobotModel& robot, CollisionModel::Impl& collision,
                             const SelfCollisionMatrixOptions& options);

/// The geometry pairs of robot.pairs on robot.geom (after the geometry is final).
void buildGeometryPairs(CollisionModel::Impl& robot);

/// The cache directory in use for `options` (may not exist yet).
std::string selfCollisionCacheDir(const SelfCollisionMatrixOptions& options);

}  // namespace nspg
