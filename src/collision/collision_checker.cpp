#include "nspg/collision/collision_checker.hpp"

#include <coal/collision_func_matrix.h>
#include <coal/distance_func_matrix.h>
#include <coal/narrowphase/narrowphase.h>
#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <pinocchio/algorithm/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>

#include "collision/environment_impl.hpp"
#include "collision/gjk.hpp"
#include "nspg/error.hpp"
#include "robot/collision_detail.hpp"
#include "robot/robot_model_impl.hpp"

namespace nspg {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// An oriented box: centre, axes (columns of R), half extents.
struct Obb {
  Vec3 c = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 h = Vec3::Zero();
};

/// Do the boxes a (inflated by `margin` on every side) and b overlap? Separating-axis test
/// on the 15 candidate axes (Gottschalk's OBB test).
bool obbOverlap(const Obb& a, const Obb& b, double margin) {
  const Mat3 R = a.R.transpose() * b.R;
  const Vec3 t = a.R.transpose() * (b.c - a.c);
  const Mat3 AR = R.cwiseAbs().array() + 1e-12;
  const Vec3 ha = a.h.array() + margin;
  const Vec3& hb = b.h;
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + AR.row(i).dot(hb)) return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > hb[j] + AR.col(j).dot(ha)) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

/// Is the axis-aligned box [lo, hi] separated from box a (inflated by `margin`) along one
/// of a's axes? With the world axes (an AABB test done by the caller), the face axes of
/// the separating-axis test: cheap, and enough to prune octree nodes.
bool separatedAlongAxes(const Obb& a, const Vec3& lo, const Vec3& hi, double margin) {
  const Vec3 e = 0.5 * (hi - lo);
  const Vec3 t = a.R.transpose() * (0.5 * (lo + hi) - a.c);
  const Vec3 reach = a.R.cwiseAbs().transpose() * e;
  return ((t.cwiseAbs() - reach).array() > a.h.array() + margin).any();
}

/// Squared distance from p to the axis-aligned box [lo, hi] (0 inside).
double pointBoxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

/// Squared distance from p to the oriented box b (0 inside).
double pointObbDistance2(const Vec3& p, const Obb& b) {
  const Vec3 local = b.R.transpose() * (p - b.c);
  return (local.cwiseAbs() - b.h).cwiseMax(0.0).squaredNorm();
}

/// Squared distance between two axis-aligned boxes (0 when they overlap).
double boxBoxDistance2(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return (alo - bhi).cwiseMax(blo - ahi).cwiseMax(0.0).squaredNorm();
}

bool boxesOverlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

/// A node of a cloud's flat octree: index, depth below octomap's root, box.
struct NodeRef {
  std::uint32_t index = 0;
  int depth = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

NodeRef rootOf(const ObstacleGeometry& og) {
  return {0, og.flat.root_depth, og.flat.root_min, og.flat.root_max};
}

/// Calls f(node) for each grid node of the cloud that meets the box [lo, hi], until f
/// returns true; returns whether it did.
template <class F>
bool forGridNodes(const ObstacleGeometry& og, const Vec3& lo, const Vec3& hi, F&& f) {
  const Vec3 a = lo.cwiseMax(og.aabb_min), b = hi.cwiseMin(og.aabb_max);
  if ((a.array() > b.array()).any()) return false;
  const FlatOctree& t = og.flat;
  const int shift = FlatOctree::kDepth - t.grid_depth;
  const octomap::OcTreeKey ka = og.tree->coordToKey(a.x(), a.y(), a.z());
  const octomap::OcTreeKey kb = og.tree->coordToKey(b.x(), b.y(), b.z());
  int from[3], to[3];
  for (unsigned axis = 0; axis < 3; ++axis) {
    from[axis] = std::max((static_cast<int>(ka[axis]) >> shift) - t.grid_min[axis], 0);
    to[axis] =
        std::min((static_cast<int>(kb[axis]) >> shift) - t.grid_min[axis], t.grid_size[axis] - 1);
  }
  const double size = og.resolution * static_cast<double>(1 << shift);
  NodeRef n;
  n.depth = t.grid_depth;
  for (int z = from[2]; z <= to[2]; ++z)
    for (int y = from[1]; y <= to[1]; ++y)
      for (int x = from[0]; x <= to[0]; ++x) {
        const std::uint32_t index =
            t.grid[static_cast<std::size_t>(x + t.grid_size.x() * (y + t.grid_size.y() * z))];
        if (index == FlatOctree::kNone) continue;
        n.index = index;
        const Eigen::Vector3i p = t.grid_min + Eigen::Vector3i(x, y, z);
        n.lo = ((p.cast<double>() * static_cast<double>(1 << shift)).array() - 32768.0) *
               og.resolution;
        n.hi = n.lo.array() + size;
        if (f(n)) return true;
      }
  return false;
}

/// Shapes whose local AABB is finite and computed: GJK may start from their centres.
bool boundedShape(const coal::CollisionGeometry* g) {
  switch (g->getNodeType()) {
    case coal::GEOM_BOX:
    case coal::GEOM_SPHERE:
    case coal::GEOM_CAPSULE:
    case coal::GEOM_CONE:
    case coal::GEOM_CYLINDER:
    case coal::GEOM_CONVEX:
    case coal::GEOM_ELLIPSOID:
      return true;
    default:
      return false;
  }
}

/// Coal's narrow phase on one solver reused across queries, for the shapes gjk::Support does
/// not cover (meshes, cones, ellipsoids) and for distances. Coal 3.0.3 allocates inside
/// every such call (its COAL_ASSERT builds an exception object even when the check passes).
class NarrowPhase {
 public:
  NarrowPhase() {
    request_.enable_contact = false;
    request_.num_max_contacts = 1;
    request_.distance_upper_bound = 0;  // a boolean query: stop at a separating plane
    distance_request_.enable_nearest_points = true;
    distance_request_.enable_signed_distance = true;
  }

  /// Are a and b closer than `margin` (intersecting for 0)?
  bool collide(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
               const coal::CollisionGeometry* b, const coal::Transform3s& tb, double margin) {
    if (a->getObjectType() == coal::OT_GEOM && b->getObjectType() == coal::OT_BVH) {
      std::swap(a, b);
      return collideOrdered(a, tb, b, ta, margin);
    }
    return collideOrdered(a, ta, b, tb, margin);
  }

  /// Signed distance between a and b and the closest points (world frame).
  double distance(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                  const coal::CollisionGeometry* b, const coal::Transform3s& tb, Vec3& pa,
                  Vec3& pb) {
    const bool swap = a->getObjectType() == coal::OT_GEOM && b->getObjectType() == coal::OT_BVH;
    const coal::CollisionGeometry* x = swap ? b : a;
    const coal::CollisionGeometry* y = swap ? a : b;
    const auto f = distanceTable().distance_matrix[x->getNodeType()][y->getNodeType()];
    if (!f) throw Error("collision checker: Coal has no distance between these geometry types");
    distance_request_.gjk_initial_guess = boundedShape(a) && boundedShape(b)
                                              ? coal::GJKInitialGuess::BoundingVolumeGuess
                                              : coal::GJKInitialGuess::DefaultGuess;
    distance_solver_.set(distance_request_);
    distance_solver_.support_func_cached_guess.setZero();
    distance_result_.clear();
    const double d = f(x, swap ? tb : ta, y, swap ? ta : tb, &distance_solver_, distance_request_,
                       distance_result_);
    pa = distance_result_.nearest_points[swap ? 1 : 0];
    pb = distance_result_.nearest_points[swap ? 0 : 1];
    return d;
  }

 private:
  bool collideOrdered(const coal::CollisionGeometry* a, const coal::Transform3s& ta,
                      const coal::CollisionGeometry* b, const coal::Transform3s& tb,
                      double margin) {
    const auto f = collisionTable().collision_matrix[a->getNodeType()][b->getNodeType()];
    if (!f)
      throw Error("collision checker: Coal has no collision test between these geometry types");
    request_.security_margin = margin;
    request_.gjk_initial_guess = boundedShape(a) && boundedShape(b)
                                     ? coal::GJKInitialGuess::BoundingVolumeGuess
                                     : coal::GJKInitialGuess::DefaultGuess;
    solver_.set(request_);
    // The support hints are vertex indices of the previous pair's shapes: start afresh.
    solver_.support_func_cached_guess.setZero();
    result_.clear();
    return f(a, ta, b, tb, &solver_, request_, result_) > 0;
  }

  static const coal::CollisionFunctionMatrix& collisionTable() {
    static const coal::CollisionFunctionMatrix table;
    return table;
  }
  static const coal::DistanceFunctionMatrix& distanceTable() {
    static const coal::DistanceFunctionMatrix table;
    return table;
  }

  coal::CollisionRequest request_;
  coal::CollisionResult result_;
  coal::GJKSolver solver_;
  coal::DistanceRequest distance_request_;
  coal::DistanceResult distance_result_;
  coal::GJKSolver distance_solver_;
};

/// A robot geometry's bounds in its own frame.
struct GeometryBounds {
  const coal::CollisionGeometry* geometry = nullptr;
  int link = -1;
  Vec3 box_center = Vec3::Zero();  ///< local AABB
  Vec3 box_half = Vec3::Zero();
  Vec3 sphere_center = Vec3::Zero();  ///< bounding sphere (through the farthest point)
  double sphere_radius = 0;
  gjk::Support support;  ///< Kind::None: a shape left to Coal's narrow phase
};

/// A robot geometry's placement and bounds in the world at the current q.
struct GeometryWorld {
  coal::Transform3s tf;
  gjk::Placed placed;
  Obb obb;
  Vec3 sphere = Vec3::Zero();
  Vec3 aabb_min = Vec3::Zero(), aabb_max = Vec3::Zero();
};

/// The exact convex hull (qhull "Qt") of a hull's vertices: the same convex set, with a
/// vertex graph on which hill climbing finds the support point. The model's hulls are exact
/// already (src/robot), so this is a safeguard: hulls built with pre-merged facets ("Qt
/// C-0.001") have graphs with local maxima, where hill climbing (Coal's support function
/// too) misses the true support by centimetres in some directions. Null for small hulls and
/// when qhull fails: every vertex is then scanned.
std::shared_ptr<coal::ConvexBase> exactHull(const coal::ConvexBase& c) {
  if (c.num_points <= coal::ConvexBase::num_vertices_large_convex_threshold) return nullptr;
  auto points = std::make_shared<std::vector<coal::Vec3s>>(c.points->begin(),
                                                           c.points->begin() + c.num_points);
  try {
    std::shared_ptr<coal::ConvexBase> hull(
        coal::ConvexBase::convexHull(points, c.num_points, false, "Qt"));
    hull->computeLocalAABB();
    return hull;
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// exactHull of a model geometry, built once and shared by every checker while the model
/// lives (qhull costs ~0.2 ms a hull; posture checks build a checker each).
std::shared_ptr<coal::ConvexBase> sharedExactHull(
    const std::shared_ptr<coal::CollisionGeometry>& geometry) {
  const auto* convex = dynamic_cast<const coal::ConvexBase*>(geometry.get());
  if (!convex) return nullptr;
  struct Entry {
    std::weak_ptr<coal::CollisionGeometry> source;
    std::shared_ptr<coal::ConvexBase> hull;
  };
  static std::mutex mutex;
  static std::map<const coal::CollisionGeometry*, Entry> cache;
  std::lock_guard<std::mutex> lock(mutex);
  const auto it = cache.find(geometry.get());
  if (it != cache.end() && it->second.source.lock() == geometry) return it->second.hull;
  for (auto e = cache.begin(); e != cache.end();)
    e = e->second.source.expired() ? cache.erase(e) : std::next(e);
  auto hull = exactHull(*convex);
  cache[geometry.get()] = {geometry, hull};
  return hull;
}

/// The bounding sphere of geometry g in its frame: centred on its local AABB, through its
/// farthest point.
void boundingSphere(const coal::CollisionGeometry& g, Vec3& center, double& radius) {
  center = g.aabb_local.center();
  radius = g.aabb_radius;
  switch (g.getNodeType()) {
    case coal::GEOM_CONVEX: {
      const auto& c = static_cast<const coal::ConvexBase&>(g);
      double r2 = 0;
      for (unsigned i = 0; i < c.num_points; ++i)
        r2 = std::max(r2, ((*c.points)[i] - center).squaredNorm());
      radius = std::sqrt(r2);
      break;
    }
    case coal::GEOM_CYLINDER: {
      const auto& c = static_cast<const coal::Cylinder&>(g);
      radius = std::hypot(c.radius, c.halfLength);
      break;
    }
    case coal::GEOM_BOX:
      radius = static_cast<const coal::Box&>(g).halfSide.norm();
      break;
    case coal::GEOM_SPHERE:
      radius = static_cast<const coal::Sphere&>(g).radius;
      break;
    case coal::GEOM_CAPSULE: {
      const auto& c = static_cast<const coal::Capsule&>(g);
      radius = c.radius + c.halfLength;
      break;
    }
    default:
      break;
  }
  radius = std::min(radius, g.aabb_radius);
}

}  // namespace

struct CollisionChecker::Impl {
  Impl(const RobotModel& r, const Environment& e, const CollisionOptions& o);

  const RobotModel& robot;
  const Environment& env;
  const RobotModel::Impl& rm;
  const Environment::Impl& em;
  CollisionOptions options;
  RobotData data;
  NarrowPhase narrow;
  CollisionStats stats;

  int nlinks = 0, nobst = 0;
  std::vector<GeometryBounds> geoms;
  std::vector<std::shared_ptr<coal::ConvexBase>> hulls;  ///< exact hulls of the model's hulls
  std::vector<GeometryWorld> world;
  std::vector<Vec3> centres;  ///< world bounding-sphere centres (world[g].sphere, packed)
  /// The model's self pairs with the sum of their bounding radii.
  struct SelfPair {
    int first, second, link_pair;
    double radii;
  };
  std::vector<SelfPair> self_pairs;
  std::vector<std::vector<int>> link_geoms;
  std::vector<double> link_radius;
  std::vector<std::vector<int>> link_chains;
  coal::Sphere touch_sphere;
  gjk::Support point_support;                  ///< a point (contact points in touch tests)
  gjk::Support cell_support;                   ///< an octree cell, resized per cell
  std::vector<gjk::Support> obstacle_support;  ///< per obstacle (boxes)
  std::vector<coal::Box> cell_box;             ///< per obstacle: a box of the cloud's cell size

  // Per-stance cache, keyed by the contact positions.
  bool stance_known = false;
  std::vector<Vec3> contacts;
  std::vector<Vec3> contact_normals;   ///< z axes of the contact frames
  std::vector<char> obstacle_touches;  ///< [obstacle * nc + contact]
  // Per-call scratch.
  std::vector<signed char> link_touches;  ///< [link * nc + contact]: -1 not yet computed
  std::vector<int> balls;                 ///< exemption balls of the current cloud test
  double ball_radius = 0;

  // Report scratch.
  std::vector<char> link_pair_hit, env_pair_hit, link_hit, chain_hit;
  std::vector<LinkObstacleDistance> distances;

  int nc() const { return static_cast<int>(contacts.size()); }
  void checkConfiguration(const Eigen::VectorXd& q) const;
  void updateStance(const Stance& stance);
  void placeGeometries(const RobotData& kinematics);
  bool obstacleTouches(int o, const Vec3& p);
  bool cloudTouches(const ObstacleGeometry& og, const NodeRef& node, const Vec3& p,
                    double eps2) const;
  bool linkTouches(int link, int c);
  bool pairExempt(int link, int o);
  void collectBalls(int link, int o);
  bool insideBall(const Vec3& lo, const Vec3& hi) const;
  bool cellExempt(const ObstacleGeometry& og, const CloudCell& cell, const Vec3& lo,
                  const Vec3& hi) const;
  bool selfCollides(int a, int b);
  bool environmentCollides(int g, int o);
  bool cloudCollides(int g, const ObstacleGeometry& og, coal::Box& box, const NodeRef& node,
                     double margin);
  void cloudDistance(int g, const ObstacleGeometry& og, coal::Box& box, const NodeRef& node,
                     double& best, Vec3& pa, Vec3& pb, bool& found);
};

CollisionChecker::Impl::Impl(const RobotModel& r, const Environment& e, const CollisionOptions& o)
    : robot(r),
      env(e),
      rm(r.impl()),
      em(e.impl()),
      options(o),
      data(r),
      touch_sphere(o.touch_tolerance) {
  if (!std::isfinite(o.touch_tolerance) || o.touch_tolerance <= 0)
    throw Error("collision options: touch_tolerance " + std::to_string(o.touch_tolerance) +
                " must be positive");
  if (!std::isfinite(o.security_margin))
    throw Error("collision options: security_margin must be finite");
  touch_sphere.computeLocalAABB();
  nlinks = static_cast<int>(rm.collision_links.size());
  nobst = e.size();
  const std::size_t ng = rm.geom.ngeoms;
  geoms.resize(ng);
  hulls.resize(ng);
  world.resize(ng);
  link_geoms.resize(static_cast<std::size_t>(nlinks));
  for (std::size_t g = 0; g < ng; ++g) {
    const auto& go = rm.geom.geometryObjects[g];
    auto& b = geoms[g];
    b.geometry = go.geometry.get();
    hulls[g] = sharedExactHull(go.geometry);
    if (hulls[g]) b.geometry = hulls[g].get();
    b.link = rm.geom_link[g];
    b.box_center = b.geometry->aabb_local.center();
    b.box_half = (b.geometry->aabb_local.max_ - b.geometry->aabb_local.min_) / 2;
    boundingSphere(*b.geometry, b.sphere_center, b.sphere_radius);
    b.support.set(*b.geometry, hulls[g] != nullptr);
    link_geoms[static_cast<std::size_t>(b.link)].push_back(static_cast<int>(g));
  }
  // Link bounding radius (the exemption radius): a sphere holding the model's bounding
  // spheres of the link's geometries (RobotModel: half diagonal of each local AABB).
  link_radius.assign(static_cast<std::size_t>(nlinks), 0.0);
  for (int l = 0; l < nlinks; ++l) {
    const auto& gs = link_geoms[static_cast<std::size_t>(l)];
    Vec3 centre = Vec3::Zero();
    std::vector<Vec3> cs;
    for (int g : gs) {
      const auto& M = rm.geom.geometryObjects[static_cast<std::size_t>(g)].placement;
      cs.push_back(M.act(rm.geom_center[static_cast<std::size_t>(g)]));
      centre += cs.back();
    }
    if (!gs.empty()) centre /= static_cast<double>(gs.size());
    for (std::size_t k = 0; k < gs.size(); ++k)
      link_radius[static_cast<std::size_t>(l)] =
          std::max(link_radius[static_cast<std::size_t>(l)],
                   (cs[k] - centre).norm() + rm.geom_radius[static_cast<std::size_t>(gs[k])]);
  }
  link_chains.resize(static_cast<std::size_t>(nlinks));
  const auto& chains = r.chains();
  for (int l = 0; l < nlinks; ++l)
    for (std::size_t c = 0; c < chains.size(); ++c)
      if (std::find(chains[c].links.begin(), chains[c].links.end(),
                    rm.collision_links[static_cast<std::size_t>(l)]) != chains[c].links.end())
        link_chains[static_cast<std::size_t>(l)].push_back(static_cast<int>(c));
  point_support.setPoint();
  obstacle_support.resize(static_cast<std::size_t>(nobst));
  for (int k = 0; k < nobst; ++k)
    if (e.obstacles()[static_cast<std::size_t>(k)].type == ObstacleType::Box)
      obstacle_support[static_cast<std::size_t>(k)].setBox(
          em.geometry[static_cast<std::size_t>(k)].obb_half);
  cell_box.resize(static_cast<std::size_t>(nobst));
  for (int k = 0; k < nobst; ++k) {
    const auto& og = em.geometry[static_cast<std::size_t>(k)];
    if (og.tree) {
      cell_box[static_cast<std::size_t>(k)].halfSide.setConstant(og.resolution / 2);
      cell_box[static_cast<std::size_t>(k)].computeLocalAABB();
    }
  }
  for (const auto& gp : rm.geom_pairs)
    self_pairs.push_back({gp.first, gp.second, gp.link_pair,
                          geoms[static_cast<std::size_t>(gp.first)].sphere_radius +
                              geoms[static_cast<std::size_t>(gp.second)].sphere_radius});
  centres.resize(ng);
  link_pair_hit.assign(rm.pairs.size(), 0);
  env_pair_hit.assign(static_cast<std::size_t>(nlinks * std::max(nobst, 1)), 0);
  link_hit.assign(static_cast<std::size_t>(nlinks), 0);
  chain_hit.assign(chains.size(), 0);
}

void CollisionChecker::Impl::checkConfiguration(const Eigen::VectorXd& q) const {
  if (q.size() != rm.model.nq)
    throw Error("collision checker: q has " + std::to_string(q.size()) + " entries, robot '" +
                rm.name + "' has nq = " + std::to_string(rm.model.nq));
  if (!q.allFinite()) throw Error("collision checker: q has a non-finite entry");
}

void CollisionChecker::Impl::placeGeometries(const RobotData& kinematics) {
  auto& d = data.impl();
  pinocchio::updateGeometryPlacements(rm.model, kinematics.impl().data, rm.geom, d.geom_data);
  for (std::size_t g = 0; g < geoms.size(); ++g) {
    const auto& M = d.geom_data.oMg[g];
    const auto& b = geoms[g];
    auto& w = world[g];
    w.tf = coal::Transform3s(M.rotation(), M.translation());
    w.placed = {&b.support, M.rotation(), M.translation()};
    w.obb.R = M.rotation();
    w.obb.c = M.act(b.box_center);
    w.obb.h = b.box_half;
    w.sphere = M.act(b.sphere_center);
    centres[g] = w.sphere;
    const Vec3 e = w.obb.R.cwiseAbs() * b.box_half;
    w.aabb_min = w.obb.c - e;
    w.aabb_max = w.obb.c + e;
  }
}

bool CollisionChecker::Impl::cloudTouches(const ObstacleGeometry& og, const NodeRef& node,
                                          const Vec3& p, double eps2) const {
  if (pointBoxDistance2(p, node.lo, node.hi) > eps2) return false;
  if (node.depth == FlatOctree::kDepth) return true;
  const FlatOctreeNode& n = og.flat.nodes[node.index];
  NodeRef c;
  c.depth = node.depth + 1;
  c.index = n.first;
  for (unsigned i = 0; i < 8; ++i) {
    if (!(n.mask >> i & 1u)) continue;
    octreeChildBox(node.lo, node.hi, i, c.lo, c.hi);
    if (cloudTouches(og, c, p, eps2)) return true;
    ++c.index;
  }
  return false;
}

/// Is the obstacle within ε_touch of p (p inside the solid counts)?
bool CollisionChecker::Impl::obstacleTouches(int o, const Vec3& p) {
  const auto& og = em.geometry[static_cast<std::size_t>(o)];
  const double eps = options.touch_tolerance;
  switch (em.obstacles[static_cast<std::size_t>(o)].type) {
    case ObstacleType::HalfSpace:
      return og.normal.dot(p) - og.offset <= eps;
    case ObstacleType::Box:
      return pointObbDistance2(p, Obb{og.obb_center, og.obb_axes, og.obb_half}) <= eps * eps;
    case ObstacleType::Mesh: {
      if (pointBoxDistance2(p, og.aabb_min, og.aabb_max) > eps * eps) return false;
      coal::Transform3s tp = coal::Transform3s::Identity();
      tp.setTranslation(p);
      return narrow.collide(&touch_sphere, tp, og.geometry.get(), og.placement, 0);
    }
    case ObstacleType::PointCloud:
      return cloudTouches(og, rootOf(og), p, eps * eps);
  }
  return false;
}

void CollisionChecker::Impl::updateStance(const Stance& stance) {
  const int n = stance.size();
  bool same = stance_known && n == nc();
  for (int c = 0; same && c < n; ++c)
    same = contacts[static_cast<std::size_t>(c)] ==
               stance.contacts[static_cast<std::size_t>(c)].position &&
           contact_normals[static_cast<std::size_t>(c)] ==
               stance.contacts[static_cast<std::size_t>(c)].rotation().col(2);
  if (!same) {
    ++stats.stance_updates;
    contacts.resize(static_cast<std::size_t>(n));
    contact_normals.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const Vec3& p = stance.contacts[static_cast<std::size_t>(c)].position;
      if (!p.allFinite())
        throw Error("collision checker: contact " + std::to_string(c) + " (frame '" +
                    stance.contacts[static_cast<std::size_t>(c)].frame +
                    "') has a non-finite position");
      contacts[static_cast<std::size_t>(c)] = p;
      contact_normals[static_cast<std::size_t>(c)] =
          stance.contacts[static_cast<std::size_t>(c)].rotation().col(2);
    }
    obstacle_touches.assign(static_cast<std::size_t>(nobst * n), 0);
    for (int o = 0; o < nobst; ++o)
      for (int c = 0; c < n; ++c)
        obstacle_touches[static_cast<std::size_t>(o * n + c)] =
            obstacleTouches(o, contacts[static_cast<std::size_t>(c)]);
    link_touches.resize(static_cast<std::size_t>(nlinks * n));
    balls.reserve(static_cast<std::size_t>(n));
    stance_known = true;
  }
  std::fill(link_touches.begin(), link_touches.end(), static_cast<signed char>(-1));
}

/// Is the link within ε_touch of contact c's point (computed once per call)?
bool CollisionChecker::Impl::linkTouches(int link, int c) {
  signed char& memo = link_touches[static_cast<std::size_t>(link * nc() + c)];
  if (memo >= 0) return memo;
  const Vec3& p = contacts[static_cast<std::size_t>(c)];
  const double eps = options.touch_tolerance;
  memo = 0;
  for (int g : link_geoms[static_cast<std::size_t>(link)]) {
    const auto& b = geoms[static_cast<std::size_t>(g)];
    const auto& w = world[static_cast<std::size_t>(g)];
    if ((p - w.sphere).norm() > b.sphere_radius + eps) continue;
    if (pointObbDistance2(p, w.obb) > eps * eps) continue;
    ++stats.touch_tests;
    bool touches;
    if (b.support.kind() != gjk::Support::Kind::None) {
      touches = gjk::within(w.placed, {&point_support, Mat3::Identity(), p}, eps, w.sphere - p);
    } else {
      coal::Transform3s tp = coal::Transform3s::Identity();
      tp.setTranslation(p);
      touches = narrow.collide(&touch_sphere, tp, b.geometry, w.tf, 0);
    }
    if (touches) {
      memo = 1;
      break;
    }
  }
  return memo;
}

bool CollisionChecker::Impl::pairExempt(int link, int o) {
  const int n = nc();
  for (int c = 0; c < n; ++c)
    if (obstacle_touches[static_cast<std::size_t>(o * n + c)] && linkTouches(link, c)) return true;
  return false;
}

/// The contacts whose points both the link and cloud o touch: the exemption balls.
void CollisionChecker::Impl::collectBalls(int link, int o) {
  balls.clear();
  const int n = nc();
  for (int c = 0; c < n; ++c) {
    if (!obstacle_touches[static_cast<std::size_t>(o * n + c)]) continue;
    // A link farther than its diameter from p_c cannot touch it: skip the exact test.
    if (linkTouches(link, c)) balls.push_back(c);
  }
  // Ball radius: the link's reach from p_c along the contact's surface — the tangential
  // distance to its bounding sphere's centre plus that sphere's radius (a sole's frame off
  // the foot's centre still covers the toe; a wheel's, above its contact, gives its radius
  // alone) — plus a cell diagonal (a cell the link reaches may stick out of its sphere).
  const auto& gs = link_geoms[static_cast<std::size_t>(link)];
  Vec3 centre = Vec3::Zero();
  for (int g : gs) centre += world[static_cast<std::size_t>(g)].sphere;
  centre /= static_cast<double>(std::max<std::size_t>(gs.size(), 1));
  double radius = 0;
  for (int g : gs)
    radius = std::max(radius, (world[static_cast<std::size_t>(g)].sphere - centre).norm() +
                                  geoms[static_cast<std::size_t>(g)].sphere_radius);
  const double cell = std::sqrt(3.0) * em.obstacles[static_cast<std::size_t>(o)].resolution;
  ball_radius = 0;
  for (int c : balls) {
    const Vec3 d = centre - contacts[static_cast<std::size_t>(c)];
    const Vec3& n = contact_normals[static_cast<std::size_t>(c)];
    ball_radius = std::max(ball_radius, (d - n.dot(d) * n).norm() + radius + cell);
  }
}

/// Does the box [lo, hi] lie inside one of the exemption balls (all its points exempt)?
bool CollisionChecker::Impl::insideBall(const Vec3& lo, const Vec3& hi) const {
  const double r2 = ball_radius * ball_radius;
  for (int c : balls) {
    const Vec3& p = contacts[static_cast<std::size_t>(c)];
    if ((p - lo).cwiseAbs().cwiseMax((hi - p).cwiseAbs()).squaredNorm() <= r2) return true;
  }
  return false;
}

/// Are all of the cell's points within the exemption radius of one of the balls' centres?
bool CollisionChecker::Impl::cellExempt(const ObstacleGeometry& og, const CloudCell& cell,
                                        const Vec3& lo, const Vec3& hi) const {
  if (balls.empty()) return false;
  if (insideBall(lo, hi)) return true;
  const double r2 = ball_radius * ball_radius;
  bool straddles = false;
  for (int c : balls)
    straddles = straddles || pointBoxDistance2(contacts[static_cast<std::size_t>(c)], lo, hi) <= r2;
  if (!straddles) return false;
  for (std::uint32_t k = cell.begin; k < cell.end; ++k) {
    bool inside = false;
    for (int c : balls)
      if ((og.points[k] - contacts[static_cast<std::size_t>(c)]).squaredNorm() <= r2) {
        inside = true;
        break;
      }
    if (!inside) return false;
  }
  return true;
}

bool CollisionChecker::Impl::selfCollides(int a, int b) {
  const auto& wa = world[static_cast<std::size_t>(a)];
  const auto& wb = world[static_cast<std::size_t>(b)];
  const double m = options.security_margin;
  if (!obbOverlap(wa.obb, wb.obb, m)) return false;
  ++stats.self_narrow;
  const auto& ga = geoms[static_cast<std::size_t>(a)];
  const auto& gb = geoms[static_cast<std::size_t>(b)];
  if (ga.support.kind() != gjk::Support::Kind::None &&
      gb.support.kind() != gjk::Support::Kind::None)
    return gjk::within(wa.placed, wb.placed, m, wa.sphere - wb.sphere);
  return narrow.collide(ga.geometry, wa.tf, gb.geometry, wb.tf, m);
}

bool CollisionChecker::Impl::cloudCollides(int g, const ObstacleGeometry& og, coal::Box& box,
                                           const NodeRef& node, double margin) {
  ++stats.octree_nodes;
  const auto& w = world[static_cast<std::size_t>(g)];
  const Vec3 wlo = w.aabb_min.array() - margin, whi = w.aabb_max.array() + margin;
  if (!boxesOverlap(node.lo, node.hi, wlo, whi) ||
      separatedAlongAxes(w.obb, node.lo, node.hi, margin))
    return false;
  if (!balls.empty() && insideBall(node.lo, node.hi)) return false;
  const FlatOctreeNode& n = og.flat.nodes[node.index];
  if (node.depth == FlatOctree::kDepth) {
    const Vec3 centre = 0.5 * (node.lo + node.hi);
    const Vec3 half = 0.5 * (node.hi - node.lo);
    if (!obbOverlap(w.obb, Obb{centre, Mat3::Identity(), half}, margin)) return false;
    if (cellExempt(og, og.cells[n.first], node.lo, node.hi)) return false;
    ++stats.environment_narrow;
    const auto& b = geoms[static_cast<std::size_t>(g)];
    if (b.support.kind() != gjk::Support::Kind::None) {
      cell_support.setBox(half);
      return gjk::within(w.placed, {&cell_support, Mat3::Identity(), centre}, margin,
                         w.sphere - centre);
    }
    box.halfSide = half;
    coal::Transform3s tc = coal::Transform3s::Identity();
    tc.setTranslation(centre);
    return narrow.collide(b.geometry, w.tf, &box, tc, margin);
  }
  const double r = geoms[static_cast<std::size_t>(g)].sphere_radius + margin;
  NodeRef c;
  c.depth = node.depth + 1;
  c.index = n.first;
  for (unsigned i = 0; i < 8; ++i) {
    if (!(n.mask >> i & 1u)) continue;
    octreeChildBox(node.lo, node.hi, i, c.lo, c.hi);
    if (pointBoxDistance2(w.sphere, c.lo, c.hi) <= r * r && cloudCollides(g, og, box, c, margin))
      return true;
    ++c.index;
  }
  return false;
}

bool CollisionChecker::Impl::environmentCollides(int g, int o) {
  const auto& b = geoms[static_cast<std::size_t>(g)];
  const auto& w = world[static_cast<std::size_t>(g)];
  const auto& og = em.geometry[static_cast<std::size_t>(o)];
  const double m = options.security_margin;
  const double r = b.sphere_radius + m;
  switch (em.obstacles[static_cast<std::size_t>(o)].type) {
    case ObstacleType::HalfSpace: {
      if (og.normal.dot(w.sphere) - og.offset > r) return false;
      // Lowest point of the link's box along the normal.
      const double low =
          og.normal.dot(w.obb.c) - (w.obb.R.transpose() * og.normal).cwiseAbs().dot(w.obb.h);
      if (low - og.offset > m) return false;
      if (b.support.kind() == gjk::Support::Kind::None) break;
      ++stats.environment_narrow;
      // The geometry's lowest point along the normal, exactly.
      if (og.normal.dot(w.placed(-og.normal)) - og.offset > m) return false;
      return !pairExempt(b.link, o);
    }
    case ObstacleType::Box:
    case ObstacleType::Mesh: {
      const Obb ob{og.obb_center, og.obb_axes, og.obb_half};
      if (pointObbDistance2(w.sphere, ob) > r * r) return false;
      if (!obbOverlap(w.obb, ob, m)) return false;
      if (em.obstacles[static_cast<std::size_t>(o)].type == ObstacleType::Mesh ||
          b.support.kind() == gjk::Support::Kind::None)
        break;
      ++stats.environment_narrow;
      const gjk::Placed other{&obstacle_support[static_cast<std::size_t>(o)], og.obb_axes,
                              og.obb_center};
      if (!gjk::within(w.placed, other, m, w.sphere - og.obb_center)) return false;
      return !pairExempt(b.link, o);
    }
    case ObstacleType::PointCloud: {
      if (pointBoxDistance2(w.sphere, og.aabb_min, og.aabb_max) > r * r) return false;
      collectBalls(b.link, o);
      coal::Box& box = cell_box[static_cast<std::size_t>(o)];
      return forGridNodes(og, w.aabb_min.array() - m, w.aabb_max.array() + m,
                          [&](const NodeRef& node) { return cloudCollides(g, og, box, node, m); });
    }
  }
  ++stats.environment_narrow;
  if (!narrow.collide(b.geometry, w.tf, og.geometry.get(), og.placement, m)) return false;
  return !pairExempt(b.link, o);
}

void CollisionChecker::Impl::cloudDistance(int g, const ObstacleGeometry& og, coal::Box& box,
                                           const NodeRef& node, double& best, Vec3& pa, Vec3& pb,
                                           bool& found) {
  const auto& w = world[static_cast<std::size_t>(g)];
  const FlatOctreeNode& n = og.flat.nodes[node.index];
  if (node.depth == FlatOctree::kDepth) {
    if (cellExempt(og, og.cells[n.first], node.lo, node.hi)) return;
    box.halfSide = 0.5 * (node.hi - node.lo);
    coal::Transform3s tc = coal::Transform3s::Identity();
    tc.setTranslation(0.5 * (node.lo + node.hi));
    Vec3 a, c;
    const double d =
        narrow.distance(geoms[static_cast<std::size_t>(g)].geometry, w.tf, &box, tc, a, c);
    if (d < best) best = d, pa = a, pb = c, found = true;
    return;
  }
  // Children nearest first (by a lower bound on their distance); the rest pruned at `best`.
  const double r = geoms[static_cast<std::size_t>(g)].sphere_radius;
  std::pair<double, NodeRef> order[8];
  int count = 0;
  NodeRef c;
  c.depth = node.depth + 1;
  c.index = n.first;
  for (unsigned i = 0; i < 8; ++i) {
    if (!(n.mask >> i & 1u)) continue;
    octreeChildBox(node.lo, node.hi, i, c.lo, c.hi);
    const double lb = std::max(std::sqrt(pointBoxDistance2(w.sphere, c.lo, c.hi)) - r,
                               std::sqrt(boxBoxDistance2(c.lo, c.hi, w.aabb_min, w.aabb_max)));
    order[count++] = {lb, c};
    ++c.index;
  }
  for (int k = 1; k < count; ++k)  // insertion sort of at most 8
    for (int j = k; j > 0 && order[j].first < order[j - 1].first; --j)
      std::swap(order[j], order[j - 1]);
  for (int k = 0; k < count; ++k) {
    if (order[k].first >= best) break;
    cloudDistance(g, og, box, order[k].second, best, pa, pb, found);
  }
}

CollisionChecker::CollisionChecker(const RobotModel& robot, const Environment& environment,
                                   const CollisionOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, options)) {}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isFree(const Eigen::VectorXd& q, const Stance& stance,
                              CollisionReport* report) {
  Impl& s = *impl_;
  s.checkConfiguration(q);
  pinocchio::forwardKinematics(s.rm.model, s.data.impl().data, q);
  return isFree(s.data, stance, report);
}

bool CollisionChecker::isFree(const RobotData& kinematics, const Stance& stance,
                              CollisionReport* report) {
  Impl& s = *impl_;
  ++s.stats.checks;
  if (report) {
    report->free = true;
    report->pairs.clear();
    report->chains.clear();
    report->base_colliding = false;
    std::fill(s.link_pair_hit.begin(), s.link_pair_hit.end(), 0);
    std::fill(s.env_pair_hit.begin(), s.env_pair_hit.end(), 0);
    std::fill(s.link_hit.begin(), s.link_hit.end(), 0);
  }
  s.updateStance(stance);
  s.placeGeometries(kinematics);
  bool free = true;
  if (s.options.check_self) {
    const double m = s.options.security_margin;
    for (const auto& gp : s.self_pairs) {
      // Bounding spheres inline (most pairs stop here), then the box test and GJK.
      const double r = gp.radii + m;
      if ((s.centres[static_cast<std::size_t>(gp.first)] -
           s.centres[static_cast<std::size_t>(gp.second)])
              .squaredNorm() > r * r)
        continue;
      if (report && s.link_pair_hit[static_cast<std::size_t>(gp.link_pair)]) continue;
      if (!s.selfCollides(gp.first, gp.second)) continue;
      if (!report) return false;
      free = false;
      s.link_pair_hit[static_cast<std::size_t>(gp.link_pair)] = 1;
      const auto& lp = s.rm.pairs[static_cast<std::size_t>(gp.link_pair)];
      report->pairs.push_back({lp.first, lp.second, true});
      s.link_hit[static_cast<std::size_t>(s.rm.geom_link[static_cast<std::size_t>(gp.first)])] = 1;
      s.link_hit[static_cast<std::size_t>(s.rm.geom_link[static_cast<std::size_t>(gp.second)])] = 1;
    }
  }
  if (s.options.check_environment) {
    for (int g = 0; g < static_cast<int>(s.geoms.size()); ++g) {
      const int link = s.geoms[static_cast<std::size_t>(g)].link;
      for (int o = 0; o < s.nobst; ++o) {
        char& hit = s.env_pair_hit[static_cast<std::size_t>(link * s.nobst + o)];
        if (report && hit) continue;
        if (!s.environmentCollides(g, o)) continue;
        if (!report) return false;
        free = false;
        hit = 1;
        s.link_hit[static_cast<std::size_t>(link)] = 1;
        report->pairs.push_back({s.rm.collision_links[static_cast<std::size_t>(link)],
                                 s.em.obstacles[static_cast<std::size_t>(o)].name, false});
      }
    }
  }
  if (report) {
    report->free = free;
    std::fill(s.chain_hit.begin(), s.chain_hit.end(), 0);
    for (int l = 0; l < s.nlinks; ++l) {
      if (!s.link_hit[static_cast<std::size_t>(l)]) continue;
      const auto& cs = s.link_chains[static_cast<std::size_t>(l)];
      if (cs.empty()) report->base_colliding = true;
      for (int c : cs) s.chain_hit[static_cast<std::size_t>(c)] = 1;
    }
    for (std::size_t c = 0; c < s.chain_hit.size(); ++c)
      if (s.chain_hit[c]) report->chains.push_back(static_cast<int>(c));
  }
  return free;
}

const std::vector<LinkObstacleDistance>& CollisionChecker::distances(const Eigen::VectorXd& q,
                                                                     const Stance& stance,
                                                                     double max_distance) {
  Impl& s = *impl_;
  s.checkConfiguration(q);
  if (!(max_distance > 0)) throw Error("collision checker: max_distance must be positive");
  s.updateStance(stance);
  pinocchio::forwardKinematics(s.rm.model, s.data.impl().data, q);
  s.placeGeometries(s.data);
  s.distances.clear();
  for (int l = 0; l < s.nlinks; ++l) {
    for (int o = 0; o < s.nobst; ++o) {
      const auto& og = s.em.geometry[static_cast<std::size_t>(o)];
      const bool cloud =
          s.em.obstacles[static_cast<std::size_t>(o)].type == ObstacleType::PointCloud;
      if (cloud)
        s.collectBalls(l, o);
      else if (s.pairExempt(l, o))
        continue;
      LinkObstacleDistance best;
      best.distance = max_distance;
      bool found = false;
      for (int g : s.link_geoms[static_cast<std::size_t>(l)]) {
        const auto& b = s.geoms[static_cast<std::size_t>(g)];
        const auto& w = s.world[static_cast<std::size_t>(g)];
        // Lower bound from the bounding sphere against the obstacle's bounds.
        double lb = 0;
        switch (s.em.obstacles[static_cast<std::size_t>(o)].type) {
          case ObstacleType::HalfSpace:
            lb = og.normal.dot(w.sphere) - og.offset - b.sphere_radius;
            break;
          case ObstacleType::Box:
          case ObstacleType::Mesh:
            lb = std::sqrt(
                     pointObbDistance2(w.sphere, Obb{og.obb_center, og.obb_axes, og.obb_half})) -
                 b.sphere_radius;
            break;
          case ObstacleType::PointCloud:
            lb = std::sqrt(pointBoxDistance2(w.sphere, og.aabb_min, og.aabb_max)) - b.sphere_radius;
            break;
        }
        if (lb >= best.distance) continue;
        Vec3 pa, pb;
        if (cloud) {
          double d = best.distance;
          bool f = false;
          s.cloudDistance(g, og, s.cell_box[static_cast<std::size_t>(o)], rootOf(og), d, pa, pb, f);
          if (!f) continue;
          best.distance = d;
        } else {
          const double d =
              s.narrow.distance(b.geometry, w.tf, og.geometry.get(), og.placement, pa, pb);
          if (d >= best.distance) continue;
          best.distance = d;
        }
        best.on_link = pa;
        best.on_obstacle = pb;
        found = true;
      }
      if (!found) continue;
      best.link = l;
      best.obstacle = o;
      s.distances.push_back(best);
    }
  }
  return s.distances;
}

const CollisionOptions& CollisionChecker::options() const { return impl_->options; }
const RobotModel& CollisionChecker::robot() const { return impl_->robot; }
const Environment& CollisionChecker::environment() const { return impl_->env; }

int CollisionChecker::chainOfLink(int link) const {
  if (link < 0 || link >= impl_->nlinks)
    throw Error("collision checker: link index " + std::to_string(link) + " out of range [0, " +
                std::to_string(impl_->nlinks) + ")");
  const auto& cs = impl_->link_chains[static_cast<std::size_t>(link)];
  return cs.empty() ? -1 : cs.front();
}

double CollisionChecker::linkBoundingRadius(int link) const {
  if (link < 0 || link >= impl_->nlinks)
    throw Error("collision checker: link index " + std::to_string(link) + " out of range [0, " +
                std::to_string(impl_->nlinks) + ")");
  return impl_->link_radius[static_cast<std::size_t>(link)];
}

const CollisionStats& CollisionChecker::stats() const { return impl_->stats; }
void CollisionChecker::resetStats() { impl_->stats = CollisionStats(); }

}  // namespace nspg
