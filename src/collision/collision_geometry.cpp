// The checks' collision geometry per URDF collision element: primitive, exact convex hull,
// convex decomposition (CoACD) or the mesh itself; the rule that chooses; their cache entries.

#include "collision/collision_geometry.hpp"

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

#include "collision/coacd.hpp"
#include "collision/hull_cache.hpp"
#include "collision/mesh_analysis.hpp"
#include "nspg/core/error.hpp"
#include "util/hash.hpp"
#include "util/numeric.hpp"

namespace nspg {
namespace {

CoacdParameters decompositionParameters() {
  CoacdParameters p;
  p.max_convex_hulls = 16;  // at most 16 parts: the checker tests each against its pairs
  return p;
}

using Element = CollisionElement;

const std::string& linkOf(const CollisionModel::Impl& r, const pinocchio::GeometryObject& go) {
  return r.model().frames[go.parentFrame].name;
}

std::string fmt(double x, int precision = 3) {
  std::ostringstream o;
  o.precision(precision);
  o << x;
  return o.str();
}

/// The decomposition of element i (cached): true when made, else a warning says why.
bool decompose(CollisionModel::Impl& r, int i, Element& e, const FileCache& cache) {
  const auto& go = r.mesh_geom.geometryObjects[static_cast<std::size_t>(i)];
  const CoacdParameters params = decompositionParameters();
  const std::string entry = cache.enabled() ? decompositionEntryName(*e.mesh, params) : "";
  if (const auto bytes = cache.enabled() ? cache.read(entry) : std::nullopt) {
    e.parts = decodeParts(*bytes);
    if (!e.parts.empty()) return true;
  }
  std::string failure;
  try {
    const auto parts = coacdDecompose(meshVertices(*e.mesh), meshTriangles(*e.mesh), params);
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
void rebuildGeometry(CollisionModel::Impl& r, const std::vector<Element>& elements) {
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
std::vector<coal::Transform3s> placements(const CollisionModel::Impl& r, pinocchio::Data& data,
                                          const pinocchio::GeometryModel& gm,
                                          const Eigen::VectorXd& q) {
  pinocchio::forwardKinematics(r.model(), data, q);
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

std::vector<ReferencePosture> referencePostures(const CollisionModel::Impl& r) {
  if (!r.postures.empty()) return r.postures;
  return {{"neutral", pinocchio::neutral(r.model())}};
}

}  // namespace

void computeCollisionLinks(CollisionModel::Impl& r) {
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

void computeGeometryBounds(CollisionModel::Impl& r) {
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
    CollisionModel::Impl& r, const std::map<std::string, CollisionGeometryKind>& overrides,
    double max_ratio, const FileCache& cache) {
  for (const auto& [link, kind] : overrides) {
    if (!r.model().existFrame(link, pinocchio::BODY))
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

void applyReferencePostureRule(CollisionModel::Impl& r, std::vector<CollisionElement>& elements,
                               const FileCache& cache) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < r.collision_links.size(); ++i)
    index[r.collision_links[i]] = static_cast<int>(i);
  const auto postures = referencePostures(r);
  pinocchio::Data data(r.model());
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
