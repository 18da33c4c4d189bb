#pragma once
// Private: the cache entries of the collision geometry (util/file_cache.hpp): an exact hull or
// a convex decomposition, keyed by a hash of the mesh as Coal loaded it, of the options that
// made it and of the libraries' versions; hulls encoded bit for bit.

#include <coal/BVH/BVH_model.h>
#include <coal/shape/convex.h>

#include <memory>
#include <string>
#include <vector>

#include "collision/coacd.hpp"

namespace nspg {

/// The cache entry of the hull of these vertices: a hash of the vertices as Coal loaded them
/// from the mesh file (scale applied), the qhull options and Coal's version.
std::string hullEntryName(const coal::BVHModelBase& bvh);

/// Everything the hull holds, doubles as their raw bytes (reads back bit for bit).
std::string encodeHull(const coal::ConvexBase& hull);

/// The hull encodeHull wrote, or null when the bytes are not a consistent hull.
std::shared_ptr<coal::ConvexBase> decodeHull(const std::string& bytes);

/// The plain ConvexBase a cache entry would give back: cold and warm loads use the same.
std::shared_ptr<coal::ConvexBase> normalized(const coal::ConvexBase& hull, std::string* bytes);

/// The cache entry of the decomposition of this mesh (vertices and triangles) with these
/// CoACD parameters, CoACD's and Coal's versions.
std::string decompositionEntryName(const coal::BVHModelBase& bvh, const CoacdParameters& p);

/// The parts a decomposition entry holds (a count, then each part's encodeHull bytes), or none
/// when the bytes are not consistent.
std::vector<std::shared_ptr<coal::ConvexBase>> decodeParts(const std::string& bytes);

}  // namespace nspg
