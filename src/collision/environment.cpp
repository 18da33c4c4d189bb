#include "nspg/collision/environment.hpp"

#include <coal/BVH/BVH_model.h>
#include <coal/mesh_loader/loader.h>
#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "collision/environment_impl.hpp"
#include "collision/mesh_analysis.hpp"
#include "nspg/core/error.hpp"
#include "util/numeric.hpp"

namespace nspg {
namespace {

std::string describe(const Obstacle& o) { return describeObstacle(o); }

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

coal::Transform3s toCoal(const Eigen::Isometry3d& T) {
  return coal::Transform3s(T.linear(), T.translation());
}

void checkPose(const Obstacle& o) {
  const Eigen::Matrix3d R = o.pose.linear();
  if (!R.allFinite() || !o.pose.translation().allFinite())
    throw Error(describe(o) + ": pose has a non-finite entry");
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0)
    throw Error(describe(o) + ": pose rotation is not a rotation matrix");
}

void checkFile(const Obstacle& o) {
  if (o.file.empty()) throw Error(describe(o) + ": no file given");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.file, ec))
    throw Error(describe(o) + ": file '" + o.file + "' not found");
}

/// World AABB of a box of half extents h placed at (R, c).
void placedBox(const Eigen::Matrix3d& R, const Eigen::Vector3d& c, const Eigen::Vector3d& h,
               ObstacleGeometry& g) {
  const Eigen::Vector3d e = R.cwiseAbs() * h;
  g.aabb_min = c - e;
  g.aabb_max = c + e;
  g.obb_center = c;
  g.obb_axes = R;
  g.obb_half = h;
}

void buildBox(const Obstacle& o, ObstacleGeometry& g) {
  if (!o.size.allFinite() || (o.size.array() <= 0).any())
    throw Error(describe(o) + ": size " + vec(o.size) + " must be positive (full edge lengths, m)");
  auto box = std::make_shared<coal::Box>(o.size);
  box->computeLocalAABB();
  g.geometry = box;
  g.placement = toCoal(o.pose);
  placedBox(o.pose.linear(), o.pose.translation(), o.size / 2, g);
}

void buildHalfSpace(const Obstacle& o, ObstacleGeometry& g) {
  g.normal = o.pose.linear().col(2);
  g.offset = g.normal.dot(o.pose.translation());
  auto hs = std::make_shared<coal::Halfspace>(g.normal, g.offset);
  hs->computeLocalAABB();
  g.geometry = hs;
  g.placement = coal::Transform3s::Identity();
  g.aabb_min.setConstant(-kInf);
  g.aabb_max.setConstant(kInf);
}

/// The message of a Coal exception without its source location and hint lines.
std::string coalMessage(std::string what) {
  const auto at = what.find("message: ");
  if (at != std::string::npos) what = what.substr(at + 9);
  const auto hint = what.find("Hint:");
  if (hint != std::string::npos) what.resize(hint);
  while (!what.empty() && std::isspace(static_cast<unsigned char>(what.back()))) what.pop_back();
  for (char& c : what)
    if (c == '\n') c = ' ';
  return what;
}

void buildMesh(const Obstacle& o, ObstacleGeometry& g) {
  checkFile(o);
  if (!o.scale.allFinite() || (o.scale.array() <= 0).any())
    throw Error(describe(o) + ": scale " + vec(o.scale) + " must be positive");
  coal::BVHModelPtr_t mesh;
  try {
    coal::MeshLoader loader(coal::BV_OBBRSS);
    mesh = loader.load(o.file, o.scale);
  } catch (const std::exception& e) {
    throw Error(o.file + ": cannot read the mesh of " + describe(o) + ": " + coalMessage(e.what()));
  }
  if (!mesh || mesh->num_tris == 0)
    throw Error(o.file + ": the mesh of " + describe(o) + " has no triangles");
  mesh->computeLocalAABB();
  g.geometry = mesh;
  g.placement = toCoal(o.pose);
  const auto& box = mesh->aabb_local;
  placedBox(o.pose.linear(), o.pose * Eigen::Vector3d(box.center()), (box.max_ - box.min_) / 2, g);
}

octomap::OcTreeKey keyOfCode(std::uint64_t code) {
  octomap::OcTreeKey k(0, 0, 0);
  for (int j = 0; j < 16; ++j)
    for (int a = 0; a < 3; ++a)
      k[static_cast<unsigned>(a)] = static_cast<octomap::key_type>(
          k[static_cast<unsigned>(a)] | ((code >> (3 * j + a)) & 1u) << j);
  return k;
}

/// Child index (0-7) at depth d below octomap's root of a cell's Morton code.
unsigned childAt(std::uint64_t code, int d) {
  return static_cast<unsigned>((code >> (3 * (FlatOctree::kDepth - 1 - d))) & 7u);
}

/// Fills node `n` (at depth d) for the cells [b, e), which share the code prefix of depth d.
void flattenNode(ObstacleGeometry& g, std::uint32_t n, std::size_t b, std::size_t e, int d) {
  FlatOctree& f = g.flat;
  if (d == f.grid_depth) {
    const octomap::OcTreeKey k = keyOfCode(g.cells[b].code);
    const int shift = FlatOctree::kDepth - d;
    Eigen::Vector3i at;
    for (int a = 0; a < 3; ++a)
      at[a] = (static_cast<int>(k[static_cast<unsigned>(a)]) >> shift) - f.grid_min[a];
    f.grid[static_cast<std::size_t>(at.x() +
                                    f.grid_size.x() * (at.y() + f.grid_size.y() * at.z()))] = n;
  }
  if (d == FlatOctree::kDepth) {
    f.nodes[n].first = static_cast<std::uint32_t>(b);
    f.nodes[n].mask = 0;
    return;
  }
  std::size_t bounds[9];
  std::uint8_t mask = 0;
  std::size_t at = b;
  for (unsigned i = 0; i < 8; ++i) {
    bounds[i] = at;
    while (at < e && childAt(g.cells[at].code, d) == i) ++at;
    if (at > bounds[i]) mask = static_cast<std::uint8_t>(mask | 1u << i);
  }
  bounds[8] = at;
  const auto first = static_cast<std::uint32_t>(f.nodes.size());
  f.nodes[n].first = first;
  f.nodes[n].mask = mask;
  f.nodes.resize(f.nodes.size() + static_cast<std::size_t>(__builtin_popcount(mask)));
  std::uint32_t child = first;
  for (unsigned i = 0; i < 8; ++i)
    if (bounds[i + 1] > bounds[i]) flattenNode(g, child++, bounds[i], bounds[i + 1], d + 1);
}

/// The flat octree of g's cells (sorted by code), rooted at their deepest common node.
void flatten(ObstacleGeometry& g) {
  FlatOctree& f = g.flat;
  const std::uint64_t a = g.cells.front().code, z = g.cells.back().code;
  int d = 0;
  while (d < FlatOctree::kDepth && childAt(a, d) == childAt(z, d)) ++d;
  f.root_depth = d;
  const octomap::OcTreeKey k = keyOfCode(a);
  const int shift = FlatOctree::kDepth - d;
  const double size = g.resolution * static_cast<double>(1u << shift);
  for (int axis = 0; axis < 3; ++axis) {
    const unsigned base = (static_cast<unsigned>(k[static_cast<unsigned>(axis)]) >> shift) << shift;
    f.root_min[axis] = (static_cast<double>(base) - 32768.0) * g.resolution;
    f.root_max[axis] = f.root_min[axis] + size;
  }
  // Grid nodes about 0.25 m wide (never above the root), at most ~4M grid entries.
  f.grid_depth =
      std::max(d, FlatOctree::kDepth -
                      static_cast<int>(std::ceil(std::log2(std::max(1.0, 0.25 / g.resolution)))));
  for (;; --f.grid_depth) {
    const int s = FlatOctree::kDepth - f.grid_depth;
    Eigen::Vector3i lo = Eigen::Vector3i::Constant(1 << 17), hi = -lo;
    for (int a = 0; a < 3; ++a) {
      lo[a] = static_cast<int>(std::floor(g.aabb_min[a] / g.resolution + 32768.0 + 0.5)) >> s;
      hi[a] = static_cast<int>(std::floor(g.aabb_max[a] / g.resolution + 32768.0 - 0.5)) >> s;
    }
    f.grid_min = lo;
    f.grid_size = hi - lo + Eigen::Vector3i::Ones();
    if (f.grid_depth == d || f.grid_size.cast<double>().prod() <= 4e6) break;
  }
  f.grid.assign(static_cast<std::size_t>(f.grid_size.prod()), FlatOctree::kNone);
  f.nodes.assign(1, FlatOctreeNode());
  f.nodes.reserve(2 * g.cells.size());
  flattenNode(g, 0, 0, g.cells.size(), d);
}

void buildPointCloud(const Obstacle& o, ObstacleGeometry& g) {
  if (!std::isfinite(o.resolution) || o.resolution <= 0)
    throw Error(describe(o) + ": resolution " + std::to_string(o.resolution) +
                " must be positive (octree leaf size, m)");
  if (o.points.empty())
    throw Error(describe(o) + ": no points" +
                (o.file.empty() ? std::string()
                                : " (its file '" + o.file +
                                      "' is read by nspg::withPointCloud, io/point_cloud.hpp)"));
  std::vector<Eigen::Vector3d> pts = o.points;
  for (auto& p : pts) {
    if (!p.allFinite()) throw Error(describe(o) + ": a point is not finite");
    p = o.pose * p;
  }

  auto tree = std::make_shared<octomap::OcTree>(o.resolution);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> coded(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    octomap::OcTreeKey k;
    if (!tree->coordToKeyChecked(pts[i].x(), pts[i].y(), pts[i].z(), k))
      throw Error(o.file + ": point " + std::to_string(i) + " " + vec(pts[i]) +
                  " is outside the octree's range at resolution " + std::to_string(o.resolution));
    coded[i] = {mortonCode(k), static_cast<std::uint32_t>(i)};
  }
  std::sort(coded.begin(), coded.end());
  g.points.resize(pts.size());
  for (std::size_t i = 0; i < coded.size(); ++i) {
    g.points[i] = pts[coded[i].second];
    if (i == 0 || coded[i].first != coded[i - 1].first)
      g.cells.push_back({coded[i].first, static_cast<std::uint32_t>(i), 0});
    g.cells.back().end = static_cast<std::uint32_t>(i + 1);
  }
  // Lazy updates leave every leaf at full depth (no pruning), so each leaf is one cell.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
  for (const auto& c : g.cells) {
    const octomap::OcTreeKey k = keyOfCode(c.code);
    tree->updateNode(k, true, true);
    for (int a = 0; a < 3; ++a) {
      const double cmin =
          (static_cast<double>(k[static_cast<unsigned>(a)]) - 32768.0) * o.resolution;
      lo[a] = std::min(lo[a], cmin);
      hi[a] = std::max(hi[a], cmin + o.resolution);
    }
  }
  tree->updateInnerOccupancy();
  g.aabb_min = lo;
  g.aabb_max = hi;
  g.resolution = o.resolution;
  g.file_points = pts.size();
  g.tree = tree;
  auto octree = std::make_shared<coal::OcTree>(g.tree);
  octree->computeLocalAABB();
  g.geometry = octree;
  g.placement = coal::Transform3s::Identity();
  flatten(g);
}

}  // namespace

const CloudCell* ObstacleGeometry::cellAt(const Eigen::Vector3d& p) const {
  if (!tree) return nullptr;
  const std::uint64_t code = mortonCode(tree->coordToKey(p.x(), p.y(), p.z()));
  const auto it = std::lower_bound(cells.begin(), cells.end(), code,
                                   [](const CloudCell& c, std::uint64_t k) { return c.code < k; });
  return it != cells.end() && it->code == code ? &*it : nullptr;
}

std::string describeObstacle(const Obstacle& o) {
  return std::string(toString(o.type)) + " obstacle '" + o.name + "'";
}

const char* toString(ObstacleType type) {
  switch (type) {
    case ObstacleType::Box:
      return "box";
    case ObstacleType::HalfSpace:
      return "halfspace";
    case ObstacleType::Mesh:
      return "mesh";
    case ObstacleType::PointCloud:
      return "point_cloud";
  }
  return "unknown";
}

ObstacleType obstacleTypeFromString(const std::string& name) {
  for (ObstacleType t :
       {ObstacleType::Box, ObstacleType::HalfSpace, ObstacleType::Mesh, ObstacleType::PointCloud})
    if (name == toString(t)) return t;
  throw Error("'" + name + "' is not an obstacle type (box, halfspace, mesh, point_cloud)");
}

Environment::Environment() : impl_(std::make_unique<Impl>()) {}
Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

void Environment::add(const Obstacle& obstacle) {
  if (obstacle.name.empty())
    throw Error(std::string(toString(obstacle.type)) + " obstacle: the name is empty");
  for (const auto& o : impl_->obstacles)
    if (o.name == obstacle.name)
      throw Error(describe(obstacle) + ": an obstacle with this name already exists");
  checkPose(obstacle);
  ObstacleGeometry g;
  switch (obstacle.type) {
    case ObstacleType::Box:
      buildBox(obstacle, g);
      break;
    case ObstacleType::HalfSpace:
      buildHalfSpace(obstacle, g);
      break;
    case ObstacleType::Mesh:
      buildMesh(obstacle, g);
      break;
    case ObstacleType::PointCloud:
      buildPointCloud(obstacle, g);
      break;
    default:
      throw Error("obstacle '" + obstacle.name + "': unknown type");
  }
  impl_->obstacles.push_back(obstacle);
  impl_->obstacles.back().points.clear();  // the geometry holds them, in the world frame
  impl_->obstacles.back().points.shrink_to_fit();
  impl_->geometry.push_back(std::move(g));
}

const std::vector<Obstacle>& Environment::obstacles() const { return impl_->obstacles; }

int Environment::size() const { return static_cast<int>(impl_->obstacles.size()); }

namespace {
void checkObstacleIndex(const Environment& env, int obstacle) {
  if (obstacle < 0 || obstacle >= env.size())
    throw Error("environment: obstacle index " + std::to_string(obstacle) + " out of range [0, " +
                std::to_string(env.size()) + ")");
}
}  // namespace

std::size_t Environment::numPoints(int obstacle) const {
  checkObstacleIndex(*this, obstacle);
  return impl_->geometry[static_cast<std::size_t>(obstacle)].file_points;
}

void Environment::meshTriangles(int obstacle, std::vector<Eigen::Vector3d>& vertices,
                                std::vector<Eigen::Vector3i>& triangles) const {
  checkObstacleIndex(*this, obstacle);
  vertices.clear();
  triangles.clear();
  const auto* m = dynamic_cast<const coal::BVHModelBase*>(
      impl_->geometry[static_cast<std::size_t>(obstacle)].geometry.get());
  if (!m || impl_->obstacles[static_cast<std::size_t>(obstacle)].type != ObstacleType::Mesh) return;
  vertices = meshVertices(*m);
  triangles = nspg::meshTriangles(*m);
}

const std::vector<Eigen::Vector3d>& Environment::cloudPoints(int obstacle) const {
  checkObstacleIndex(*this, obstacle);
  return impl_->geometry[static_cast<std::size_t>(obstacle)].points;
}

}  // namespace nspg
