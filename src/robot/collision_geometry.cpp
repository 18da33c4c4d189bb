// The checks' collision geometry per URDF collision element: primitive, exact convex hull,
// convex decomposition (CoACD) or the mesh itself; the rule that chooses; their cache entries.

#include "robot/collision_geometry.hpp"

#include <coal/BVH/BVH_model.h>
#include <coal/collision.h>
#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <coal/config.hh>
#include <cstdint>
#include <limits>
#include <map>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <set>
#include <sstream>

#include "nspg/error.hpp"
#include "robot/coacd.hpp"
#include "util/hash.hpp"

namespace nspg {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

/// The exact hull (qhull "Qt", else "Qx") of points; its volume when "Qt" triangulated it.
/// Throws std::exception with qhull's message.
std::shared_ptr<coal::ConvexBase> exactHull(std::shared_ptr<std::vector<coal::Vec3s>> points,
                                            double* volume) {
  // Exact hulls: qhull "Qt" (triangulated); a hull with a vertex of more than the 255
  // neighbours Coal can store is retried with "Qx" (exact pre-merges, merged facets).
  // Merged approximations ("C-0.001") were measured 4 mm inside the exact hull and broke
  // Coal's support hill-climbing: speed comes from the checker's broad phase instead.
  std::string failure;
  const auto n = static_cast<unsigned>(points->size());
  try {
    std::shared_ptr<coal::ConvexBase> hull(coal::ConvexBase::convexHull(points, n, true, "Qt"));
    if (const auto* tri = dynamic_cast<const coal::Convex<coal::Triangle>*>(hull.get()))
      *volume = std::abs(tri->computeVolume());
    return hull;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  *volume = kNaN;
  try {
    return std::shared_ptr<coal::ConvexBase>(coal::ConvexBase::convexHull(points, n, false, "Qx"));
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const auto at = failure.find("message: ");
  throw std::runtime_error(at == std::string::npos ? failure : failure.substr(at + 9));
}

/// Closed: every edge (vertices welded by position) is shared by exactly two triangles.
/// Then the volume by the divergence theorem; NaN otherwise.
double closedMeshVolume(const coal::BVHModelBase& bvh) {
  if (!bvh.tri_indices || bvh.num_tris == 0) return kNaN;
  const auto& v = *bvh.vertices;
  std::vector<unsigned> order(bvh.num_vertices);
  for (unsigned i = 0; i < bvh.num_vertices; ++i) order[i] = i;
  const auto less = [&](unsigned a, unsigned b) {
    return std::lexicographical_compare(v[a].data(), v[a].data() + 3, v[b].data(), v[b].data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<unsigned> id(bvh.num_vertices);
  for (std::size_t k = 0, next = 0; k < order.size(); ++k) {
    if (k > 0 && v[order[k]] != v[order[k - 1]]) ++next;
    id[order[k]] = static_cast<unsigned>(next);
  }
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * std::size_t{bvh.num_tris});
  double six_v = 0;
  for (unsigned t = 0; t < bvh.num_tris; ++t) {
    const auto& tri = (*bvh.tri_indices)[t];
    six_v += v[tri[0]].dot(v[tri[1]].cross(v[tri[2]]));
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t a = id[tri[k]], b = id[tri[(k + 1) % 3]];
      if (a != b) edges.push_back(std::min(a, b) << 32 | std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size();) {
    std::size_t n = 1;
    while (k + n < edges.size() && edges[k + n] == edges[k]) ++n;
    if (n != 2) return kNaN;
    k += n;
  }
  return std::abs(six_v) / 6;
}

/// All vertices on one plane (or line): no solid, no hull.
bool isFlat(const coal::BVHModelBase& bvh) {
  if (bvh.num_vertices < 4) return true;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (unsigned i = 0; i < bvh.num_vertices; ++i) mean += (*bvh.vertices)[i];
  mean /= bvh.num_vertices;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (unsigned i = 0; i < bvh.num_vertices; ++i) {
    const Eigen::Vector3d d = (*bvh.vertices)[i] - mean;
    cov += d * d.transpose();
  }
  // Eigenvalues ascending: the spread across the thinnest direction against the widest.
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvalues();
  return !(e[0] > 1e-18 * e[2]);
}

CoacdParameters decompositionParameters() {
  CoacdParameters p;
  p.max_convex_hulls = 16;  // at most 16 parts: the checker tests each against its pairs
  return p;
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

using Element = CollisionElement;

const std::string& linkOf(const RobotModel::Impl& r, const pinocchio::GeometryObject& go) {
  return r.model.frames[go.parentFrame].name;
}

std::string fmt(double x, int precision = 3) {
  std::ostringstream o;
  o.precision(precision);
  o << x;
  return o.str();
}

/// The decomposition of element i (cached): true when made, else a warning says why.
bool decompose(RobotModel::Impl& r, int i, Element& e, const FileCache& cache) {
  const auto& go = r.mesh_geom.geometryObjects[static_cast<std::size_t>(i)];
  const CoacdParameters params = decompositionParameters();
  const std::string entry = cache.enabled() ? decompositionEntryName(*e.mesh, params) : "";
  if (const auto bytes = cache.enabled() ? cache.read(entry) : std::nullopt) {
    e.parts = decodeParts(*bytes);
    if (!e.parts.empty()) return true;
  }
  std::string failure;
  try {
    std::vector<Eigen::Vector3d> vertices(e.mesh->vertices->begin(),
                                          e.mesh->vertices->begin() + e.mesh->num_vertices);
    std::vector<Eigen::Vector3i> triangles;
    for (unsigned t = 0; t < e.mesh->num_tris; ++t) {
      const auto& tri = (*e.mesh->tri_indices)[t];
      triangles.emplace_back(static_cast<int>(tri[0]), static_cast<int>(tri[1]),
                             static_cast<int>(tri[2]));
    }
    const auto parts = coacdDecompose(vertices, triangles, params);
    PayloadWriter w;
    w.put(static_cast<std::uint32_t>(parts.size()));
    std::vector<std::shared_ptr<coal::ConvexBase>> hulls;
    for (const auto& p : parts) {
      if (p.size() < 4) continue;
      auto points = std::make_shared<std::vector<coal::Vec3s>>(p.begin(), p.end());
      double volume = 0;
      std::string bytes;
      auto hull = normalized(*exactHull(points, &volume), &bytes);
      if (!hull) continue;
      hulls.push_back(hull);
      w.put(static_cast<std::uint64_t>(bytes.size()));
      w.putArray(bytes.data(), bytes.size());
    }
    if (hulls.size() != parts.size() || hulls.empty())
      throw std::runtime_error("a part of CoACD's result has no convex hull");
    e.parts = std::move(hulls);
    if (cache.enabled()) cache.write(entry, w.bytes());
    return true;
  } catch (const std::exception& ex) {
    failure = ex.what();
  }
  r.warnings.push_back(r.urdf + ": link '" + linkOf(r, go) + "': collision mesh '" + go.meshPath +
                       "' could not be decomposed (" + failure + "): its convex hull is used");
  e.parts.clear();
  return false;
}

/// robot.geom from the elements: one object per element, per part of a decomposition.
void rebuildGeometry(RobotModel::Impl& r, const std::vector<Element>& elements) {
  pinocchio::GeometryModel geom;
  r.geom_source.clear();
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto& go = r.mesh_geom.geometryObjects[i];
    const auto& info = r.geometry_info[i];
    const Element& e = elements[i];
    auto add = [&](std::shared_ptr<coal::CollisionGeometry> g, const std::string& name) {
      pinocchio::GeometryObject o = go;
      o.name = name;
      o.geometry = std::move(g);
      geom.addGeometryObject(o);
      r.geom_source.push_back(static_cast<int>(i));
    };
    switch (info.kind) {
      case CollisionGeometryKind::Primitive:
        add(go.geometry, go.name);
        break;
      case CollisionGeometryKind::Mesh:
        add(go.geometry, go.name);
        break;
      case CollisionGeometryKind::Hull:
        add(e.hull, go.name);
        break;
      case CollisionGeometryKind::Decomposition:
        for (std::size_t k = 0; k < e.parts.size(); ++k)
          add(e.parts[k], go.name + "_part" + std::to_string(k));
        break;
    }
  }
  r.geom = std::move(geom);
  computeGeometryBounds(r);
}

/// World placements of every object of gm at q.
std::vector<coal::Transform3s> placements(const RobotModel::Impl& r, pinocchio::Data& data,
                                          const pinocchio::GeometryModel& gm,
                                          const Eigen::VectorXd& q) {
  pinocchio::forwardKinematics(r.model, data, q);
  std::vector<coal::Transform3s> out;
  for (const auto& go : gm.geometryObjects) {
    const pinocchio::SE3 M = data.oMi[go.parentJoint] * go.placement;
    out.emplace_back(M.rotation(), M.translation());
  }
  return out;
}

bool collide(const pinocchio::GeometryObject& a, const coal::Transform3s& ta,
             const pinocchio::GeometryObject& b, const coal::Transform3s& tb) {
  const Eigen::Vector3d ca = ta.transform(a.geometry->aabb_center);
  const Eigen::Vector3d cb = tb.transform(b.geometry->aabb_center);
  if ((ca - cb).norm() > a.geometry->aabb_radius + b.geometry->aabb_radius) return false;
  coal::CollisionRequest request;
  coal::CollisionResult result;
  return coal::collide(a.geometry.get(), ta, b.geometry.get(), tb, request, result) > 0;
}

/// Do the objects of gm of link la and of lb collide (any pair)?
bool linksCollide(const pinocchio::GeometryModel& gm, const std::vector<int>& link_of,
                  const std::vector<coal::Transform3s>& tf, int la, int lb,
                  std::vector<std::pair<int, int>>* which = nullptr) {
  bool any = false;
  for (std::size_t i = 0; i < gm.geometryObjects.size(); ++i) {
    if (link_of[i] != la) continue;
    for (std::size_t j = 0; j < gm.geometryObjects.size(); ++j) {
      if (link_of[j] != lb) continue;
      if (!collide(gm.geometryObjects[i], tf[i], gm.geometryObjects[j], tf[j])) continue;
      if (!which) return true;
      which->emplace_back(static_cast<int>(i), static_cast<int>(j));
      any = true;
    }
  }
  return any;
}

std::vector<ReferencePosture> referencePostures(const RobotModel::Impl& r) {
  if (!r.postures.empty()) return r.postures;
  return {{"neutral", pinocchio::neutral(r.model)}};
}

}  // namespace

const char* toString(CollisionGeometryKind kind) {
  switch (kind) {
    case CollisionGeometryKind::Primitive:
      return "primitive";
    case CollisionGeometryKind::Hull:
      return "hull";
    case CollisionGeometryKind::Decomposition:
      return "decomposition";
    case CollisionGeometryKind::Mesh:
      return "mesh";
  }
  return "?";
}

CollisionGeometryKind collisionGeometryKindFromString(const std::string& s) {
  if (s == "hull") return CollisionGeometryKind::Hull;
  if (s == "decomposition") return CollisionGeometryKind::Decomposition;
  if (s == "mesh") return CollisionGeometryKind::Mesh;
  throw Error("unknown collision geometry '" + s + "' (expected hull, decomposition or mesh)");
}

void computeCollisionLinks(RobotModel::Impl& r) {
  std::map<std::string, int> index;
  r.collision_links.clear();
  r.link_joint.clear();
  r.mesh_geom_link.clear();
  for (auto& go : r.mesh_geom.geometryObjects) {
    const std::string& link = linkOf(r, go);
    auto it = index.find(link);
    if (it == index.end()) {
      it = index.emplace(link, static_cast<int>(r.collision_links.size())).first;
      r.collision_links.push_back(link);
      r.link_joint.push_back(static_cast<int>(go.parentJoint));
    }
    r.mesh_geom_link.push_back(it->second);
    go.geometry->computeLocalAABB();
  }
}

void computeGeometryBounds(RobotModel::Impl& r) {
  r.geom_link.clear();
  r.geom_center.clear();
  r.geom_radius.clear();
  for (std::size_t g = 0; g < r.geom.geometryObjects.size(); ++g) {
    auto& go = r.geom.geometryObjects[g];
    r.geom_link.push_back(r.mesh_geom_link[static_cast<std::size_t>(r.geom_source[g])]);
    go.geometry->computeLocalAABB();
    r.geom_center.push_back(go.geometry->aabb_center);
    r.geom_radius.push_back(go.geometry->aabb_radius);
  }
}

std::vector<CollisionElement> chooseCollisionGeometry(
    RobotModel::Impl& r, const std::map<std::string, CollisionGeometryKind>& overrides,
    double max_ratio, const FileCache& cache) {
  for (const auto& [link, kind] : overrides) {
    if (!r.model.existFrame(link, pinocchio::BODY))
      throw Error(r.urdf + ": collision override: '" + link + "' is not a link of the URDF");
    if (kind == CollisionGeometryKind::Primitive)
      throw Error(r.urdf + ": collision override of link '" + link +
                  "': expected hull, decomposition or mesh");
  }
  r.mesh_geom = r.geom;
  computeCollisionLinks(r);
  std::vector<Element> elements(r.mesh_geom.geometryObjects.size());
  r.geometry_info.assign(elements.size(), CollisionGeometryInfo{});
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto& go = r.mesh_geom.geometryObjects[i];
    Element& e = elements[i];
    CollisionGeometryInfo& info = r.geometry_info[i];
    info.link = linkOf(r, go);
    e.mesh = std::dynamic_pointer_cast<coal::BVHModelBase>(go.geometry);
    if (!e.mesh) {
      info.kind = CollisionGeometryKind::Primitive;
      info.reason = "a primitive shape, convex as it is";
      if (overrides.count(info.link))
        r.warnings.push_back(r.urdf + ": link '" + info.link + "': collision override '" +
                             toString(overrides.at(info.link)) + "' ignored for a primitive shape");
      continue;
    }
    info.mesh = go.meshPath;
    if (e.mesh->num_vertices == 0 || !e.mesh->vertices)
      throw Error(r.urdf + ": collision mesh '" + go.meshPath + "' of link '" + info.link +
                  "' has no vertices");
    info.mesh_volume = closedMeshVolume(*e.mesh);
    const auto ov = overrides.find(info.link);
    e.overridden = ov != overrides.end();
    if (isFlat(*e.mesh)) {
      info.kind = CollisionGeometryKind::Mesh;
      info.reason = "a flat (degenerate) mesh: no solid, kept as a triangle mesh";
      r.warnings.push_back(r.urdf + ": link '" + info.link + "': collision mesh '" + go.meshPath +
                           "' is flat (all its vertices on one plane): it has no convex hull and "
                           "is checked as a triangle mesh");
      continue;
    }
    // The hull, from the cache when it holds the hull of the same vertices.
    const std::string entry = cache.enabled() ? hullEntryName(*e.mesh) : std::string();
    if (const auto bytes = cache.enabled() ? cache.read(entry) : std::nullopt) {
      PayloadReader in(*bytes);
      std::uint64_t size = 0;
      double volume = kNaN;
      if (in.get(volume) && in.get(size) && size == in.remaining()) {
        e.hull = decodeHull(bytes->substr(bytes->size() - size));
        info.hull_volume = volume;
      }
    }
    if (!e.hull) {
      std::string hull_bytes;
      try {
        auto points = std::make_shared<std::vector<coal::Vec3s>>(
            e.mesh->vertices->begin(), e.mesh->vertices->begin() + e.mesh->num_vertices);
        e.hull = normalized(*exactHull(points, &info.hull_volume), &hull_bytes);
      } catch (const std::exception& ex) {
        throw Error(r.urdf + ": convex hull of collision mesh '" + go.meshPath + "' of link '" +
                    info.link + "' failed: " + ex.what());
      }
      if (!e.hull)
        throw Error(r.urdf + ": convex hull of collision mesh '" + go.meshPath + "' failed");
      PayloadWriter w;
      w.put(info.hull_volume);
      w.put(static_cast<std::uint64_t>(hull_bytes.size()));
      w.putArray(hull_bytes.data(), hull_bytes.size());
      if (cache.enabled()) cache.write(entry, w.bytes());
    }
    const double ratio = info.hull_volume / info.mesh_volume;
    if (e.overridden) {
      info.kind = ov->second;
      info.reason =
          std::string("override (collision: ") + info.link + ": " + toString(ov->second) + ")";
    } else if (ratio > max_ratio) {
      info.kind = CollisionGeometryKind::Decomposition;
      info.reason = "its hull has " + fmt(ratio) + "x the mesh's volume (> " + fmt(max_ratio) + ")";
    } else {
      info.kind = CollisionGeometryKind::Hull;
      info.reason =
          std::isnan(ratio)
              ? std::string(std::isnan(info.mesh_volume) ? "mesh not closed"
                                                         : "hull volume unknown") +
                    ": volume rule not applicable; hull"
              : "its hull has " + fmt(ratio) + "x the mesh's volume (<= " + fmt(max_ratio) + ")";
    }
    if (info.kind == CollisionGeometryKind::Decomposition &&
        !decompose(r, static_cast<int>(i), e, cache)) {
      info.kind = CollisionGeometryKind::Hull;
      info.reason += "; decomposition failed, hull";
    }
    info.parts =
        info.kind == CollisionGeometryKind::Decomposition ? static_cast<int>(e.parts.size()) : 1;
  }
  rebuildGeometry(r, elements);
  return elements;
}

void applyReferencePostureRule(RobotModel::Impl& r, std::vector<CollisionElement>& elements,
                               const FileCache& cache) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < r.collision_links.size(); ++i)
    index[r.collision_links[i]] = static_cast<int>(i);
  const auto postures = referencePostures(r);
  pinocchio::Data data(r.model);
  // 1. Hulls colliding where the meshes don't, in checked pairs: decompose them; a
  // decomposition (made by the rule) that still does: the mesh itself. At most two rounds.
  for (int round = 0; round < 2; ++round) {
    std::map<int, std::string> blamed_why;
    for (const auto& p : postures) {
      const auto tf_geom = placements(r, data, r.geom, p.q);
      const auto tf_mesh = placements(r, data, r.mesh_geom, p.q);
      for (const auto& pair : r.pairs) {
        const int la = index[pair.first], lb = index[pair.second];
        std::vector<std::pair<int, int>> hits;
        if (!linksCollide(r.geom, r.geom_link, tf_geom, la, lb, &hits)) continue;
        for (const auto& [g, h] : hits) {
          const auto gs = static_cast<std::size_t>(g), hs = static_cast<std::size_t>(h);
          const int i = r.geom_source[gs], j = r.geom_source[hs];
          const auto& mi = r.mesh_geom.geometryObjects[static_cast<std::size_t>(i)];
          const auto& mj = r.mesh_geom.geometryObjects[static_cast<std::size_t>(j)];
          const auto& ti = tf_mesh[static_cast<std::size_t>(i)];
          const auto& tj = tf_mesh[static_cast<std::size_t>(j)];
          if (collide(mi, ti, mj, tj)) continue;
          // Blame the shape that reaches into the other link's mesh; both when only the
          // two shapes overlap.
          const bool i_reaches = collide(r.geom.geometryObjects[gs], tf_geom[gs], mj, tj);
          const bool j_reaches = collide(mi, ti, r.geom.geometryObjects[hs], tf_geom[hs]);
          const bool both = !i_reaches && !j_reaches;
          const std::pair<int, std::string> blamed[] = {{i_reaches || both ? i : -1, pair.second},
                                                        {j_reaches || both ? j : -1, pair.first}};
          for (const auto& [k, other] : blamed) {
            if (k < 0 || elements[static_cast<std::size_t>(k)].overridden) continue;
            const auto kind = r.geometry_info[static_cast<std::size_t>(k)].kind;
            if (kind != CollisionGeometryKind::Hull && kind != CollisionGeometryKind::Decomposition)
              continue;
            blamed_why.emplace(
                k, std::string(kind == CollisionGeometryKind::Hull ? "its hull"
                                                                   : "its decomposition still") +
                       " collides with link '" + other + "' at reference posture '" + p.name +
                       "' where the meshes don't");
          }
        }
      }
    }
    bool changed = false;
    for (const auto& [k, why] : blamed_why) {
      auto& info = r.geometry_info[static_cast<std::size_t>(k)];
      auto& e = elements[static_cast<std::size_t>(k)];
      if (info.kind == CollisionGeometryKind::Hull) {
        if (!decompose(r, k, e, cache)) continue;
        info.kind = CollisionGeometryKind::Decomposition;
        info.parts = static_cast<int>(e.parts.size());
        info.reason = why;
      } else {
        info.kind = CollisionGeometryKind::Mesh;
        info.parts = 1;
        info.reason = why + ": checked as the mesh";
      }
      changed = true;
    }
    if (!changed) break;
    rebuildGeometry(r, elements);
  }

  // 2. What still collides at the reference postures, and its resolution.
  std::map<std::pair<std::string, std::string>, std::string> disabled;
  for (const auto& d : r.disabled) disabled[{d.links.first, d.links.second}] = d.reason;
  const int nl = static_cast<int>(r.collision_links.size());
  for (const auto& p : postures) {
    const auto tf_geom = placements(r, data, r.geom, p.q);
    const auto tf_mesh = placements(r, data, r.mesh_geom, p.q);
    for (int la = 0; la < nl; ++la)
      for (int lb = la + 1; lb < nl; ++lb) {
        if (adjacentLinks(r, la, lb)) continue;
        if (!linksCollide(r.geom, r.geom_link, tf_geom, la, lb)) continue;
        PostureCollision c;
        c.posture = p.name;
        c.links = {r.collision_links[static_cast<std::size_t>(la)],
                   r.collision_links[static_cast<std::size_t>(lb)]};
        c.meshes_collide = linksCollide(r.mesh_geom, r.mesh_geom_link, tf_mesh, la, lb);
        const auto d = disabled.find({c.links.first, c.links.second});
        c.checked = d == disabled.end();
        if (!c.checked) {
          c.resolution = "resolved: the pair is disabled (" + d->second + ")";
        } else if (c.meshes_collide) {
          c.resolution =
              "the meshes collide: if the posture is meant so, disable the pair in the "
              "SRDF (<disable_collisions link1=\"" +
              c.links.first + "\" link2=\"" + c.links.second + "\" reason=\"Default\"/>)";
        } else {
          c.resolution = "the meshes don't collide: override the geometry, e.g. collision: {" +
                         c.links.first + ": mesh, " + c.links.second + ": mesh}";
        }
        if (c.checked)
          r.warnings.push_back("reference posture '" + p.name + "' is in self-collision: links '" +
                               c.links.first + "' and '" + c.links.second + "' collide; " +
                               c.resolution);
        r.posture_collisions.push_back(std::move(c));
      }
  }
}

}  // namespace nspg
