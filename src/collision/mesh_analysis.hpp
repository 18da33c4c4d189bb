#pragma once
// Private: what the geometry rule measures of a collision mesh: its exact convex hull, its
// volume when it is closed, whether it is flat; its vertices and triangles as Eigen vectors.

#include <coal/BVH/BVH_model.h>
#include <coal/shape/convex.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace nspg {

/// The exact hull (qhull "Qt", else "Qx") of points; its volume when "Qt" triangulated it.
/// Throws std::exception with qhull's message.
std::shared_ptr<coal::ConvexBase> exactHull(std::shared_ptr<std::vector<coal::Vec3s>> points,
                                            double* volume);

/// Closed: every edge (vertices welded by position) is shared by exactly two triangles.
/// Then the volume by the divergence theorem; NaN otherwise.
double closedMeshVolume(const coal::BVHModelBase& bvh);

/// All vertices on one plane (or line): no solid, no hull.
bool isFlat(const coal::BVHModelBase& bvh);

/// The mesh's vertices, and its triangles as three vertex indices each (empty when absent).
std::vector<Eigen::Vector3d> meshVertices(const coal::BVHModelBase& bvh);
std::vector<Eigen::Vector3i> meshTriangles(const coal::BVHModelBase& bvh);

}  // namespace nspg
