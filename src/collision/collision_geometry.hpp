#pragma once
// Private: the checks' collision geometry of each URDF collision element — a primitive as it
// is; a mesh by its exact convex hull, by a convex decomposition (CoACD) where the hull is not
// faithful, or as the mesh itself — chosen by the rule of docs/robots.md or a per-link
// override, hulls and decompositions cached in the cache folder.

#include <coal/BVH/BVH_model.h>
#include <coal/shape/convex.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "collision/collision_model_impl.hpp"
#include "util/file_cache.hpp"

namespace nspg {

/// One collision element's analysis and what it became.
struct CollisionElement {
  std::shared_ptr<coal::BVHModelBase> mesh;  ///< null: a primitive
  std::shared_ptr<coal::ConvexBase> hull;
  std::vector<std::shared_ptr<coal::ConvexBase>> parts;  ///< the decomposition, when made
  bool overridden = false;
};

/// Keeps the URDF's elements in robot.mesh_geom, analyses each mesh (hull, volumes, flatness)
/// and applies the volume rule and the overrides: robot.geom holds the result, one object
/// per element, or per part of a decomposition. Needs robot.collision_links (computeLinks).
std::vector<CollisionElement> chooseCollisionGeometry(
    CollisionModel::Impl& robot, const std::map<std::string, CollisionGeometryKind>& overrides,
    double max_hull_volume_ratio, const FileCache& cache);

/// The reference-posture rule: an element kept as a hull whose hull collides, at a reference
/// posture, with the geometry of a link it is checked against where their meshes don't, is
/// decomposed (unless overridden). Then records every collision at the reference postures
/// (robot.posture_collisions) and warns about the checked ones. Needs robot.pairs.
void applyReferencePostureRule(CollisionModel::Impl& robot, std::vector<CollisionElement>& elements,
                               const FileCache& cache);

/// collision_links, link_joint, mesh_geom_link from robot.mesh_geom.
void computeCollisionLinks(CollisionModel::Impl& robot);

/// geom_link, geom_center, geom_radius from robot.geom and geom_source.
void computeGeometryBounds(CollisionModel::Impl& robot);

}  // namespace nspg
