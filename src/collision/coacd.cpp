// CoACD through its C API, loaded with dlopen from the wheel in .venv.

#include "collision/coacd.hpp"

#include <dlfcn.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <stdexcept>

#ifndef NSPG_COACD_LIBRARY
#define NSPG_COACD_LIBRARY ""
#endif
#ifndef NSPG_COACD_VERSION
#define NSPG_COACD_VERSION "unknown"
#endif

namespace nspg {
namespace {

// The C ABI of lib_coacd.so 1.0.14 (public/coacd.h of CoACD, as its ctypes wrapper declares
// it): plain structs, the mesh passed by pointer, the array returned and freed by value.
extern "C" {
struct CoacdMesh {
  double* vertices_ptr;
  std::uint64_t vertices_count;
  int* triangles_ptr;
  std::uint64_t triangles_count;
};
struct CoacdMeshArray {
  CoacdMesh* meshes_ptr;
  std::uint64_t meshes_count;
};
using CoacdRun = CoacdMeshArray (*)(const CoacdMesh* input, double threshold, int max_convex_hull,
                                    int preprocess_mode, int preprocess_resolution,
                                    int sample_resolution, int mcts_nodes, int mcts_iteration,
                                    int mcts_max_depth, bool pca, bool merge, bool decimate,
                                    int max_ch_vertex, bool extrude, double extrude_margin,
                                    int apx_mode, unsigned seed, bool real_metric);
using CoacdFree = void (*)(CoacdMeshArray);
using CoacdSetLogLevel = void (*)(const char*);
}

struct Library {
  CoacdRun run = nullptr;
  CoacdFree free = nullptr;
  std::string error;
};

/// The library, loaded once per process (never unloaded: its OpenMP threads outlive calls).
const Library& library() {
  static const Library lib = [] {
    Library l;
    const std::string path = coacdLibraryPath();
    if (path.empty()) {
      l.error = "no CoACD library was found at build time (pip package coacd)";
      return l;
    }
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      l.error = "cannot load " + path + ": " + (e ? e : "unknown error");
      return l;
    }
    l.run = reinterpret_cast<CoacdRun>(dlsym(h, "CoACD_run"));
    l.free = reinterpret_cast<CoacdFree>(dlsym(h, "CoACD_freeMeshArray"));
    const auto level = reinterpret_cast<CoacdSetLogLevel>(dlsym(h, "CoACD_setLogLevel"));
    if (!l.run || !l.free) {
      l.error = path + " lacks CoACD_run or CoACD_freeMeshArray";
      l.run = nullptr;
      return l;
    }
    if (level) level("error");
    return l;
  }();
  return lib;
}

}  // namespace

const char* coacdVersion() { return NSPG_COACD_VERSION; }

std::string coacdLibraryPath() {
  if (const char* p = std::getenv("NSPG_COACD_LIBRARY"); p && *p) return p;
  return NSPG_COACD_LIBRARY;
}

bool coacdAvailable(std::string* why) {
  const Library& l = library();
  if (why) *why = l.error;
  return l.run != nullptr;
}

std::vector<std::vector<Eigen::Vector3d>> coacdDecompose(
    const std::vector<Eigen::Vector3d>& vertices, const std::vector<Eigen::Vector3i>& triangles,
    const CoacdParameters& p) {
  const Library& l = library();
  if (!l.run) throw std::runtime_error(l.error);
  std::vector<double> v;
  v.reserve(3 * vertices.size());
  for (const auto& x : vertices) v.insert(v.end(), {x.x(), x.y(), x.z()});
  std::vector<int> t;
  t.reserve(3 * triangles.size());
  for (const auto& x : triangles) t.insert(t.end(), {x.x(), x.y(), x.z()});
  CoacdMesh in{v.data(), vertices.size(), t.data(), triangles.size()};
  // CoACD keeps global state (its logger, its random engine): one call at a time.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  const int preprocess_auto = 0, apx_convex_hull = 0;
  const CoacdMeshArray out =
      l.run(&in, p.threshold, p.max_convex_hulls, preprocess_auto, p.preprocess_resolution,
            p.resolution, p.mcts_nodes, p.mcts_iterations, p.mcts_max_depth, false, p.merge, false,
            p.max_hull_vertices, false, 0.01, apx_convex_hull, p.seed, false);
  std::vector<std::vector<Eigen::Vector3d>> parts;
  for (std::uint64_t i = 0; i < out.meshes_count; ++i) {
    const CoacdMesh& m = out.meshes_ptr[i];
    std::vector<Eigen::Vector3d> part;
    for (std::uint64_t k = 0; k < m.vertices_count; ++k)
      part.emplace_back(m.vertices_ptr[3 * k], m.vertices_ptr[3 * k + 1],
                        m.vertices_ptr[3 * k + 2]);
    parts.push_back(std::move(part));
  }
  l.free(out);
  if (parts.empty()) throw std::runtime_error("CoACD returned no part");
  return parts;
}

}  // namespace nspg
