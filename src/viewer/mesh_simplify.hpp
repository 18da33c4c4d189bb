#pragma once
// Private: reducing a triangle mesh for display (meshoptimizer).

#include <cstddef>

#include "nspg/viewer/scene_export.hpp"

namespace nspg::viewer {

/// The mesh with at most `max_triangles` triangles, the mesh itself when it already fits.
/// Coincident vertices are welded, then meshoptimizer's edge-collapse simplifier
/// (meshopt_simplify, which keeps the topology) reduces it; where that stops short of the
/// budget (borders, non-manifold parts), its grid-clustering simplifier
/// (meshopt_simplifySloppy) goes on from there. Unused vertices are dropped. Deterministic.
Shape simplifyMesh(const Shape& mesh, std::size_t max_triangles);

}  // namespace nspg::viewer
