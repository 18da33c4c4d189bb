#pragma once
// Private: the geometry placements of the robot's collision geometries.

#include <Eigen/Core>
#include <pinocchio/multibody/data.hpp>

#include "collision/collision_model_impl.hpp"

namespace nspg {

/// Geometry placements at q (forward kinematics included).
void updateGeometryPlacements(const CollisionModel::Impl& collision, pinocchio::Data& data,
                              pinocchio::GeometryData& geometry, const Eigen::VectorXd& q);

}  // namespace nspg
