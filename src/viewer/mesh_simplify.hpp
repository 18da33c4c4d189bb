#pragma once
// Private: reducing a triangle mesh for display.

#include <cstddef>

#include "nspg/viewer/scene_export.hpp"

namespace nspg::viewer {

/// Vertex clustering on a grid of edge `cell`: the vertices of each cell merge into their
/// mean; the triangles that collapse, and repeated ones, are dropped.
Shape clusterVertices(const Shape& mesh, double cell);

/// The mesh with at most `max_triangles` triangles: the finest clustering grid (a bisection
/// on the edge, in log scale) that fits; the mesh itself when it already fits.
Shape simplifyMesh(const Shape& mesh, std::size_t max_triangles);

}  // namespace nspg::viewer
