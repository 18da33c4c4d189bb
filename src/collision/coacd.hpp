#pragma once
// Private: CoACD (approximate convex decomposition, Wei et al. 2022), the C library of the
// pinned PyPI wheel `coacd`, loaded at run time. The wheel ships `lib_coacd.so` with a C API
// but no header: the few declarations nspg needs are in coacd.cpp, from the ABI its Python
// wrapper (coacd/__init__.py) passes through ctypes.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace nspg {

/// CoACD's parameters: its Python wrapper's defaults, except the search's effort, lowered for
/// load time (the wrapper's: preprocess_resolution 50, resolution 2000, mcts_nodes 20,
/// mcts_iterations 150; 37 s against 9 s on Solo 12's base, 2738 vertices, 7 against 11 parts).
struct CoacdParameters {
  double threshold = 0.05;  ///< concavity threshold (fraction of the mesh's bounding box)
  int max_convex_hulls = -1;
  int preprocess_resolution = 30;
  int resolution = 1000;
  int mcts_nodes = 10;
  int mcts_iterations = 60;
  int mcts_max_depth = 3;
  bool merge = true;
  int max_hull_vertices = 256;
  unsigned seed = 0;
};

/// The library's version (the wheel's, recorded at build time) and its file.
const char* coacdVersion();
std::string coacdLibraryPath();

/// Is the library loadable? When not, `why` says why.
bool coacdAvailable(std::string* why);

/// The convex parts of a triangle mesh: each part's vertices. Throws std::runtime_error when
/// the library can't be loaded or returns nothing.
std::vector<std::vector<Eigen::Vector3d>> coacdDecompose(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles,
    const CoacdParameters& parameters);

}  // namespace nspg
