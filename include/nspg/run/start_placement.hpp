#pragma once
/// \file run/start_placement.hpp
/// A run or a plan begins from its start posture placed on the first stance: q_start projected
/// onto that stance's contacts by the hierarchical IK (the contacts first, then the least change
/// from q_start, within the joint limits), then checked like any posture on it (contacts,
/// limits, collisions, statics). A start made for another floor (a sole tilted, a wheel a few
/// millimetres below the ground) is thus placed before anything else moves from it; result.json
/// keeps both the given and the placed start.

#include <Eigen/Core>

#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/generator/posture_check.hpp"
#include "nspg/io/run_result.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

/// q_start on `first` (throws nspg::Error for a configuration of the wrong size).
StartPlacement placeStart(const Robot& robot, const Environment* environment, const Stance& first,
                          const Eigen::VectorXd& q_start, const PostureCheckOptions& check = {});

}  // namespace nspg
