#include "collision/hull_cache.hpp"

#include <coal/config.hh>
#include <cstdint>
#include <sstream>

#include "util/file_cache.hpp"
#include "util/hash.hpp"

namespace nspg {
namespace {

/// Coal's convex hull with its protected members reachable, to rebuild one from the cache.
struct HullAccess : coal::ConvexBase {
  using coal::ConvexBase::nneighbors_;
};

constexpr const char* kHullOptions[] = {"Qt", "Qx"};

void addVertices(Fnv1a& h, const coal::BVHModelBase& bvh) {
  const unsigned n = bvh.num_vertices;
  h.add(&n, sizeof n);
  h.add(bvh.vertices->data(), n * sizeof(coal::Vec3s));
}

}  // namespace

/// The cache entry of the hull of these vertices: a hash of the vertices as Coal loaded them
/// from the mesh file (scale applied), the qhull options and Coal's version.
std::string hullEntryName(const coal::BVHModelBase& bvh) {
  Fnv1a h;
  h.add("nspg-convex-hull 2 (volume) coal " COAL_VERSION);
  for (const char* o : kHullOptions) h.add(std::string(" ") + o);
  addVertices(h, bvh);
  return "hull-" + h.hex() + ".bin";
}

/// Everything the hull holds, doubles as their raw bytes (reads back bit for bit).
std::string encodeHull(const coal::ConvexBase& hull) {
  PayloadWriter w;
  w.put(hull.num_points);
  w.putArray(hull.points->data()->data(), 3 * std::size_t{hull.num_points});
  w.put(hull.num_normals_and_offsets);
  if (hull.num_normals_and_offsets > 0) {
    w.putArray(hull.normals->data()->data(), 3 * std::size_t{hull.num_normals_and_offsets});
    w.putArray(hull.offsets->data(), hull.num_normals_and_offsets);
  }
  const std::uint8_t has_neighbors = hull.neighbors != nullptr;
  w.put(has_neighbors);
  for (unsigned i = 0; has_neighbors && i < hull.num_points; ++i) {
    const auto& nb = (*hull.neighbors)[i];
    w.put(nb.count());
    for (int k = 0; k < nb.count(); ++k) w.put(nb[k]);
  }
  w.putArray(hull.center.data(), 3);
  w.put(hull.getSweptSphereRadius());
  const auto warm = static_cast<std::uint32_t>(hull.support_warm_starts.points.size());
  w.put(warm);
  for (const auto& p : hull.support_warm_starts.points) w.putArray(p.data(), 3);
  w.putArray(hull.support_warm_starts.indices.data(), warm);
  return w.bytes();
}

/// The hull encodeHull wrote, or null when the bytes are not a consistent hull.
std::shared_ptr<coal::ConvexBase> decodeHull(const std::string& bytes) {
  PayloadReader in(bytes);
  HullAccess h;
  unsigned n = 0, nn = 0;
  // 24 bytes per point: a count larger than the payload is corrupt, not an allocation.
  if (!in.get(n) || n < 4 || n > in.remaining() / 24) return nullptr;
  h.num_points = n;
  h.points = std::make_shared<std::vector<coal::Vec3s>>(n);
  in.getArray(h.points->data()->data(), 3 * std::size_t{n});
  if (!in.get(nn) || nn > in.remaining() / 32) return nullptr;
  h.num_normals_and_offsets = nn;
  if (nn > 0) {
    h.normals = std::make_shared<std::vector<coal::Vec3s>>(nn);
    h.offsets = std::make_shared<std::vector<double>>(nn);
    in.getArray(h.normals->data()->data(), 3 * std::size_t{nn});
    in.getArray(h.offsets->data(), nn);
  }
  std::uint8_t has_neighbors = 0;
  in.get(has_neighbors);
  if (has_neighbors) {
    std::vector<unsigned char> counts(n);
    std::vector<unsigned> flat;
    for (unsigned i = 0; i < n; ++i) {
      in.get(counts[i]);
      for (int k = 0; k < counts[i]; ++k) {
        unsigned j = n;
        if (!in.get(j) || j >= n) return nullptr;
        flat.push_back(j);
      }
    }
    h.nneighbors_ = std::make_shared<std::vector<unsigned>>(std::move(flat));
    h.neighbors = std::make_shared<std::vector<coal::ConvexBase::Neighbors>>(n);
    unsigned* next = h.nneighbors_->data();
    for (unsigned i = 0; i < n; ++i) {
      (*h.neighbors)[i].count_ = counts[i];
      (*h.neighbors)[i].n_ = next;
      next += counts[i];
    }
  }
  double radius = 0;
  std::uint32_t warm = 0;
  in.getArray(h.center.data(), 3);
  in.get(radius);
  if (!in.get(warm) || warm > in.remaining() / 28) return nullptr;
  h.setSweptSphereRadius(radius);
  h.support_warm_starts.points.resize(warm);
  h.support_warm_starts.indices.resize(warm);
  for (auto& p : h.support_warm_starts.points) in.getArray(p.data(), 3);
  in.getArray(h.support_warm_starts.indices.data(), warm);
  if (!in.done()) return nullptr;
  for (const int i : h.support_warm_starts.indices)
    if (i < 0 || static_cast<unsigned>(i) >= n) return nullptr;
  // A plain ConvexBase, as Coal's convexHull() returns (its copy constructor keeps all).
  return std::shared_ptr<coal::ConvexBase>(h.clone());
}

/// The plain ConvexBase a cache entry would give back: cold and warm loads use the same.
std::shared_ptr<coal::ConvexBase> normalized(const coal::ConvexBase& hull, std::string* bytes) {
  *bytes = encodeHull(hull);
  return decodeHull(*bytes);
}

std::string decompositionEntryName(const coal::BVHModelBase& bvh, const CoacdParameters& p) {
  Fnv1a h;
  std::ostringstream params;
  params.precision(17);
  params << "nspg-convex-decomposition 1 coacd " << coacdVersion() << " coal " COAL_VERSION << " "
         << p.threshold << " " << p.max_convex_hulls << " " << p.preprocess_resolution << " "
         << p.resolution << " " << p.mcts_nodes << " " << p.mcts_iterations << " "
         << p.mcts_max_depth << " " << p.merge << " " << p.max_hull_vertices << " " << p.seed;
  h.add(params.str());
  addVertices(h, bvh);
  const unsigned nt = bvh.num_tris;
  h.add(&nt, sizeof nt);
  if (nt > 0) h.add(bvh.tri_indices->data(), nt * sizeof(coal::Triangle));
  return "decomposition-" + h.hex() + ".bin";
}

std::vector<std::shared_ptr<coal::ConvexBase>> decodeParts(const std::string& bytes) {
  PayloadReader in(bytes);
  std::uint32_t n = 0;
  std::vector<std::shared_ptr<coal::ConvexBase>> parts;
  if (!in.get(n) || n == 0 || n > 4096) return {};
  for (std::uint32_t i = 0; i < n; ++i) {
    std::uint64_t size = 0;
    if (!in.get(size) || size > in.remaining()) return {};
    std::string part(size, '\0');
    in.getArray(part.data(), size);
    auto hull = decodeHull(part);
    if (!hull) return {};
    parts.push_back(std::move(hull));
  }
  if (!in.done()) return {};
  return parts;
}

}  // namespace nspg
