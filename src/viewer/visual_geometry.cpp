#include "viewer/visual_geometry.hpp"

#include <coal/BVH/BVH_model.h>
#include <coal/mesh_loader/loader.h>
#include <coal/config.hh>

#include <urdf_model/model.h>
#include <exception>
#include <filesystem>
#include <string>

#include "nspg/robot/pinocchio.hpp"
#include "util/hash.hpp"
#include "util/urdf_resources.hpp"

namespace fs = std::filesystem;

namespace nspg::viewer {
namespace {

constexpr double kPlaceholderEdge = 0.08;  // m

Eigen::Isometry3d toIsometry(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

/// The triangles of a mesh file, scale applied; throws on a file Coal can't read.
Shape loadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  // Coal's loader builds a bounding-volume tree too: axis-aligned boxes are the cheapest.
  coal::MeshLoader loader(coal::BV_AABB);
  const coal::BVHModelPtr_t bvh = loader.load(path, scale);
  if (!bvh || bvh->num_tris == 0 || !bvh->vertices || !bvh->tri_indices)
    throw std::runtime_error("no triangles");
  Shape s;
  s.type = ShapeType::Mesh;
  s.vertices.reserve(3 * bvh->num_vertices);
  for (unsigned i = 0; i < bvh->num_vertices; ++i)
    for (int a = 0; a < 3; ++a) s.vertices.push_back(static_cast<float>((*bvh->vertices)[i][a]));
  s.triangles.reserve(3 * bvh->num_tris);
  for (unsigned i = 0; i < bvh->num_tris; ++i)
    for (unsigned k = 0; k < 3; ++k)
      s.triangles.push_back(static_cast<std::uint32_t>((*bvh->tri_indices)[i][k]));
  return s;
}

/// The mesh of a file through the cache, keyed by the file's bytes and the scale; `key` gets
/// that key ("" when the file can't be read).
Shape loadMeshCached(const std::string& path, const Eigen::Vector3d& scale, const FileCache& cache,
                     std::string& key) {
  key.clear();
  if (cache.enabled()) {
    Fnv1a h;
    h.add("nspg-visual-mesh 1 coal " COAL_VERSION);
    h.add(scale.data(), 3 * sizeof(double));
    if (h.addFile(path)) key = h.hex();
  }
  const std::string entry = "visual-mesh-" + key + ".bin";
  Shape s;
  if (!key.empty())
    if (const auto bytes = cache.read(entry); bytes && decodeMesh(*bytes, s)) return s;
  s = loadMesh(path, scale);
  if (!key.empty()) cache.write(entry, encodeMesh(s));
  return s;
}

Shape primitive(ShapeType type, const Eigen::Vector3d& size) {
  Shape s;
  s.type = type;
  s.size = size;
  return s;
}

/// The shape of one <visual> (a placeholder box, with `missing` filled, for a mesh not found).
Shape visualShape(const urdf::Geometry& g, const std::string& urdf_dir,
                  const std::vector<std::string>& package_dirs, const FileCache& cache,
                  SceneGeometry& out, std::string& mesh_key, MissingMesh& missing) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g).dim;
      return primitive(ShapeType::Box, Eigen::Vector3d(b.x, b.y, b.z));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return primitive(ShapeType::Cylinder, Eigen::Vector3d(c.radius, c.radius, c.length));
    }
    case urdf::Geometry::SPHERE: {
      const double r = static_cast<const urdf::Sphere&>(g).radius;
      return primitive(ShapeType::Sphere, Eigen::Vector3d::Constant(r));
    }
    case urdf::Geometry::CAPSULE: {
      const auto& c = static_cast<const urdf::Capsule&>(g);
      return primitive(ShapeType::Capsule, Eigen::Vector3d(c.radius, c.radius, c.length));
    }
    case urdf::Geometry::MESH:
      break;
  }
  const auto& m = static_cast<const urdf::Mesh&>(g);
  out.uri = m.filename;
  const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
  std::vector<std::string> tried;
  const std::string path = resolveMeshUri(m.filename, urdf_dir, package_dirs, &tried);
  if (!path.empty()) {
    try {
      return loadMeshCached(path, scale, cache, mesh_key);
    } catch (const std::exception& e) {
      tried.push_back(path + " (unreadable: " + e.what() + ")");
    }
  }
  out.missing = true;
  missing.uri = m.filename;
  missing.tried = tried;
  return primitive(ShapeType::Box, Eigen::Vector3d::Constant(kPlaceholderEdge));
}

}  // namespace

std::string encodeMesh(const Shape& mesh) {
  PayloadWriter w;
  w.put(static_cast<std::uint64_t>(mesh.vertices.size()));
  w.putArray(mesh.vertices.data(), mesh.vertices.size());
  w.put(static_cast<std::uint64_t>(mesh.triangles.size()));
  w.putArray(mesh.triangles.data(), mesh.triangles.size());
  return w.bytes();
}

bool decodeMesh(const std::string& bytes, Shape& mesh) {
  PayloadReader in(bytes);
  std::uint64_t nv = 0, nt = 0;
  if (!in.get(nv) || nv % 3 != 0 || nv > in.remaining() / sizeof(float)) return false;
  Shape s;
  s.type = ShapeType::Mesh;
  s.vertices.resize(nv);
  in.getArray(s.vertices.data(), nv);
  if (!in.get(nt) || nt % 3 != 0 || nt > in.remaining() / sizeof(std::uint32_t)) return false;
  s.triangles.resize(nt);
  if (!in.getArray(s.triangles.data(), nt) || !in.done()) return false;
  for (const std::uint32_t i : s.triangles)
    if (i >= nv / 3) return false;
  mesh = std::move(s);
  return true;
}

std::vector<VisualGeometry> loadVisualGeometry(const RobotModel& robot,
                                               std::vector<MissingMesh>& missing,
                                               const FileCache& cache) {
  const auto urdf = readUrdf(robot.urdfPath());
  const std::string urdf_dir = fs::path(robot.urdfPath()).parent_path().string();
  std::vector<VisualGeometry> out;
  const auto& frames = pinocchioModel(robot).frames;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].type != pinocchio::BODY) continue;
    const auto link = urdf->getLink(frames[f].name);
    if (!link) continue;
    std::vector<urdf::VisualSharedPtr> visuals = link->visual_array;
    if (visuals.empty() && link->visual) visuals.push_back(link->visual);
    for (std::size_t i = 0; i < visuals.size(); ++i) {
      const auto& v = *visuals[i];
      if (!v.geometry) continue;
      VisualGeometry vg;
      vg.frame_id = static_cast<int>(f);
      vg.origin = toIsometry(v.origin);
      SceneGeometry& g = vg.geometry;
      g.name = link->name + "_" + std::to_string(i);
      g.link = link->name;
      if (v.material) {
        const auto& c = v.material->color;
        g.color = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      }
      MissingMesh miss;
      miss.link = link->name;
      g.shape =
          visualShape(*v.geometry, urdf_dir, robot.packageDirs(), cache, g, vg.mesh_key, miss);
      if (g.missing) missing.push_back(miss);
      out.push_back(std::move(vg));
    }
  }
  return out;
}

}  // namespace nspg::viewer
