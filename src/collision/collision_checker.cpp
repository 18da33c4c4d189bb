// CollisionChecker: the self pass and the link × obstacle pass on the placements of a check,
// the report, and the distance queries; the parts are in the other files of src/collision.

#include "nspg/collision/collision_checker.hpp"

#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <cmath>
#include <pinocchio/algorithm/geometry.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <string>

#include "collision/bounding_volumes.hpp"
#include "collision/collision_model_impl.hpp"
#include "collision/contact_exemption.hpp"
#include "collision/environment_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/octree_traversal.hpp"
#include "collision/robot_geometry.hpp"
#include "collision/self_pairs.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"

namespace nspg {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct CollisionChecker::Impl {
  Impl(const Robot& r, const Environment& e, const CollisionOptions& o);

  const Robot& robot;
  const Environment& env;
  const CollisionModel::Impl& rm;
  const Environment::Impl& em;
  CollisionOptions options;
  RobotData data;                ///< kinematics of isFree(q) and distances
  CollisionData collision_data;  ///< geometry placements of all checks
  CollisionStats stats;
  NarrowPhase narrow;
  RobotGeometry geometry;
  SelfCollisionPairs self;
  ContactExemption exemption;

  int nlinks = 0, nobst = 0;
  std::vector<double> link_radius;
  std::vector<std::vector<int>> link_chains;
  coal::Box cell_shape;             ///< an octree cell for the boolean GJK, resized per cell
  std::vector<coal::Box> cell_box;  ///< per obstacle: a box of the cloud's cell size (Coal)

  // Report scratch.
  std::vector<char> env_pair_hit, link_hit, chain_hit;
  std::vector<LinkObstacleDistance> distances;
  std::vector<LinkLinkDistance> self_distances;
  std::vector<int> self_best;  ///< per link pair: its entry in self_distances, -1 none

  /// Links whose distances are wanted: all, or those of the last reported check.
  bool links_reported = false;  ///< link_hit holds the last check's colliding links
  const std::vector<LinkObstacleDistance>& obstacleDistances(const Stance& stance,
                                                             double max_distance,
                                                             bool colliding_only = false);
  const std::vector<LinkLinkDistance>& linkDistances(double max_distance,
                                                     bool colliding_only = false);

  void checkConfiguration(const Eigen::VectorXd& q) const;
  void placeGeometries(const pinocchio::Data& kinematics);
  /// The same from a RobotData, checked to be this robot's.
  void placeGeometries(const RobotData& data);
  bool check(const Stance& stance, CollisionReport* report);
  bool environmentCollides(int g, int o);
  bool cellCollides(int g, const NodeRef& leaf, double margin, coal::Box& box);
};

CollisionChecker::Impl::Impl(const Robot& r, const Environment& e, const CollisionOptions& o)
    : robot(r),
      env(e),
      rm(CollisionModelAccess::impl(r.collision())),
      em(EnvironmentAccess::impl(e)),
      options(o),
      data(r),
      collision_data(r.collision()),
      geometry(rm),
      self(geometry, rm.geom_pairs, static_cast<int>(rm.pairs.size())),
      exemption(em, geometry, narrow, o, stats) {
  if (!std::isfinite(o.touch_tolerance) || o.touch_tolerance <= 0)
    throw Error("collision options: touch_tolerance " + std::to_string(o.touch_tolerance) +
                " must be positive");
  if (!std::isfinite(o.support_band) || o.support_band <= 0)
    throw Error("collision options: support_band " + std::to_string(o.support_band) +
                " must be positive");
  if (!std::isfinite(o.sink_tolerance) || o.sink_tolerance < 0)
    throw Error("collision options: sink_tolerance " + std::to_string(o.sink_tolerance) +
                " must be >= 0");
  if (!std::isfinite(o.security_margin))
    throw Error("collision options: security_margin must be finite");
  nlinks = static_cast<int>(rm.collision_links.size());
  nobst = e.size();
  // Link bounding radius (the exemption radius): a sphere holding the model's bounding
  // spheres of the link's geometries (RobotModel: half diagonal of each local AABB).
  link_radius.assign(static_cast<std::size_t>(nlinks), 0.0);
  for (int l = 0; l < nlinks; ++l) {
    const auto& gs = geometry.linkGeometries(l);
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
  cell_box.resize(static_cast<std::size_t>(nobst));
  for (int k = 0; k < nobst; ++k) {
    const auto& og = em.geometry[static_cast<std::size_t>(k)];
    if (og.tree) {
      cell_box[static_cast<std::size_t>(k)].halfSide.setConstant(og.resolution / 2);
      cell_box[static_cast<std::size_t>(k)].computeLocalAABB();
    }
  }
  env_pair_hit.assign(static_cast<std::size_t>(nlinks * std::max(nobst, 1)), 0);
  link_hit.assign(static_cast<std::size_t>(nlinks), 0);
  chain_hit.assign(chains.size(), 0);
  // The distance queries' results, at their most: no allocation in the damper's IK steps.
  self_distances.reserve(rm.pairs.size());
  self_best.assign(rm.pairs.size(), -1);
  distances.reserve(static_cast<std::size_t>(nlinks * nobst));
}

void CollisionChecker::Impl::checkConfiguration(const Eigen::VectorXd& q) const {
  if (q.size() != rm.model().nq)
    throw Error("collision checker: q has " + std::to_string(q.size()) + " entries, robot '" +
                robot.name() + "' has nq = " + std::to_string(rm.model().nq));
  if (!q.allFinite()) throw Error("collision checker: q has a non-finite entry");
}

void CollisionChecker::Impl::placeGeometries(const RobotData& data) {
  if (pinocchioData(data).oMi.size() != static_cast<std::size_t>(rm.model().njoints))
    throw Error("collision checker: the robot data does not belong to robot '" + robot.name() +
                "'");
  placeGeometries(pinocchioData(data));
}

void CollisionChecker::Impl::placeGeometries(const pinocchio::Data& kinematics) {
  auto& gd = CollisionModelAccess::impl(collision_data).geom_data;
  pinocchio::updateGeometryPlacements(rm.model(), kinematics, rm.geom, gd);
  geometry.place(gd);
}

/// Does the geometry come within `margin` of the octree cell `leaf` (not exempt)?
bool CollisionChecker::Impl::cellCollides(int g, const NodeRef& leaf, double margin,
                                          coal::Box& box) {
  const GeometryWorld& w = geometry.world(g);
  const PreparedGeometry& b = geometry.prepared(g);
  const Vec3 centre = 0.5 * (leaf.lo + leaf.hi);
  const Vec3 half = 0.5 * (leaf.hi - leaf.lo);
  ++stats.environment_narrow;
  if (b.convex) {
    cell_shape.halfSide = half;
    coal::Transform3s tc = coal::Transform3s::Identity();
    tc.setTranslation(centre);
    return narrow.within(*b.convex, w.tf, cell_shape, tc, margin, w.sphere - centre);
  }
  box.halfSide = half;
  coal::Transform3s tc = coal::Transform3s::Identity();
  tc.setTranslation(centre);
  return narrow.collide(b.geometry, w.tf, &box, tc, margin);
}

bool CollisionChecker::Impl::environmentCollides(int g, int o) {
  const PreparedGeometry& b = geometry.prepared(g);
  const GeometryWorld& w = geometry.world(g);
  const int link = geometry.link(g);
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
      if (!b.convex) break;
      ++stats.environment_narrow;
      // The geometry's lowest point along the normal, exactly.
      if (og.normal.dot(narrow.support(*b.convex, w.tf, -og.normal)) - og.offset > m) return false;
      return !exemption.pairExempt(link, o);
    }
    case ObstacleType::Box:
    case ObstacleType::Mesh: {
      const Obb ob{og.obb_center, og.obb_axes, og.obb_half};
      if (pointObbDistance2(w.sphere, ob) > r * r) return false;
      if (!obbOverlap(w.obb, ob, m)) return false;
      if (em.obstacles[static_cast<std::size_t>(o)].type == ObstacleType::Mesh || !b.convex) break;
      ++stats.environment_narrow;
      if (!narrow.within(*b.convex, w.tf, static_cast<const coal::ShapeBase&>(*og.geometry),
                         og.placement, m, w.sphere - og.obb_center))
        return false;
      return !exemption.pairExempt(link, o);
    }
    case ObstacleType::PointCloud: {
      if (pointBoxDistance2(w.sphere, og.aabb_min, og.aabb_max) > r * r) return false;
      exemption.prepareRegions();
      coal::Box& box = cell_box[static_cast<std::size_t>(o)];
      const Vec3 lo = w.aabb_min.array() - m, hi = w.aabb_max.array() + m;
      const auto enter = [&](const NodeRef& node) {
        ++stats.octree_nodes;
        return boxesOverlap(node.lo, node.hi, lo, hi) &&
               !separatedAlongAxes(w.obb, node.lo, node.hi, m) &&
               !(exemption.hasRegions() && exemption.nodeExempt(node.lo, node.hi, og.resolution));
      };
      const auto leaf = [&](const NodeRef& node) {
        const Obb cell{0.5 * (node.lo + node.hi), Mat3::Identity(), 0.5 * (node.hi - node.lo)};
        return obbOverlap(w.obb, cell, m) && !exemption.cellExempt(node.lo, node.hi) &&
               cellCollides(g, node, m, box);
      };
      if (forGridNodes(og, lo, hi, [&](const NodeRef& node) {
            return anyLeaf(og, node, w.sphere, r, enter, leaf);
          }))
        return true;
      return exemption.hasRegions() && exemption.sinksIntoCloud(g, o);
    }
  }
  ++stats.environment_narrow;
  if (!narrow.collide(b.geometry, w.tf, og.geometry.get(), og.placement, m)) return false;
  return !exemption.pairExempt(link, o);
}

bool CollisionChecker::Impl::check(const Stance& stance, CollisionReport* report) {
  ++stats.checks;
  if (report) {
    report->free = true;
    report->pairs.clear();
    report->chains.clear();
    report->base_colliding = false;
    std::fill(env_pair_hit.begin(), env_pair_hit.end(), 0);
    std::fill(link_hit.begin(), link_hit.end(), 0);
  }
  links_reported = report != nullptr;
  exemption.beginCheck(stance);
  bool free = true;
  if (options.check_self) {
    const auto mode = !report              ? SelfCollisionPairs::Mode::FirstHit
                      : report->with_pairs ? SelfCollisionPairs::Mode::AllPairs
                                           : SelfCollisionPairs::Mode::CollidingLinks;
    if (self.collide(narrow, options.security_margin, mode, stats.self_narrow)) {
      if (!report) return false;
      free = false;
      const auto& hits = self.hits();
      for (std::size_t lp = 0; lp < hits.size(); ++lp) {
        if (!hits[lp]) continue;
        if (report->with_pairs)
          report->pairs.push_back({rm.pairs[lp].first, rm.pairs[lp].second, true});
        link_hit[static_cast<std::size_t>(self.firstLink(static_cast<int>(lp)))] = 1;
        link_hit[static_cast<std::size_t>(self.secondLink(static_cast<int>(lp)))] = 1;
      }
    }
  }
  if (options.check_environment) {
    const bool links_only = report && !report->with_pairs;
    for (int g = 0; g < geometry.size(); ++g) {
      const int link = geometry.link(g);
      if (links_only && link_hit[static_cast<std::size_t>(link)]) continue;
      for (int o = 0; o < nobst; ++o) {
        char& hit = env_pair_hit[static_cast<std::size_t>(link * nobst + o)];
        if (report && hit) continue;
        if (!environmentCollides(g, o)) continue;
        if (!report) return false;
        free = false;
        hit = 1;
        link_hit[static_cast<std::size_t>(link)] = 1;
        if (links_only) break;
        report->pairs.push_back({rm.collision_links[static_cast<std::size_t>(link)],
                                 em.obstacles[static_cast<std::size_t>(o)].name, false});
      }
    }
  }
  if (report) {
    report->free = free;
    std::fill(chain_hit.begin(), chain_hit.end(), 0);
    for (int l = 0; l < nlinks; ++l) {
      if (!link_hit[static_cast<std::size_t>(l)]) continue;
      const auto& cs = link_chains[static_cast<std::size_t>(l)];
      if (cs.empty()) report->base_colliding = true;
      for (int c : cs) chain_hit[static_cast<std::size_t>(c)] = 1;
    }
    for (std::size_t c = 0; c < chain_hit.size(); ++c)
      if (chain_hit[c]) report->chains.push_back(static_cast<int>(c));
  }
  return free;
}

CollisionChecker::CollisionChecker(const Robot& robot, const Environment& environment,
                                   const CollisionOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, options)) {}

CollisionChecker::~CollisionChecker() = default;

bool CollisionChecker::isFree(const Eigen::VectorXd& q, const Stance& stance,
                              CollisionReport* report) {
  Impl& s = *impl_;
  s.checkConfiguration(q);
  pinocchio::forwardKinematics(s.rm.model(), pinocchioData(s.data), q);
  return isFree(s.data, stance, report);
}

bool CollisionChecker::isFree(const RobotData& data, const Stance& stance,
                              CollisionReport* report) {
  Impl& s = *impl_;
  s.placeGeometries(data);
  return s.check(stance, report);
}

const std::vector<LinkObstacleDistance>& CollisionChecker::distances(const Eigen::VectorXd& q,
                                                                     const Stance& stance,
                                                                     double max_distance) {
  Impl& s = *impl_;
  s.checkConfiguration(q);
  pinocchio::forwardKinematics(s.rm.model(), pinocchioData(s.data), q);
  return distances(s.data, stance, max_distance);
}

const std::vector<LinkObstacleDistance>& CollisionChecker::distances(const RobotData& data,
                                                                     const Stance& stance,
                                                                     double max_distance) {
  Impl& s = *impl_;
  if (!(max_distance > 0)) throw Error("collision checker: max_distance must be positive");
  s.placeGeometries(data);
  return s.obstacleDistances(stance, max_distance);
}

const std::vector<LinkLinkDistance>& CollisionChecker::selfDistances(const RobotData& data,
                                                                     double max_distance) {
  Impl& s = *impl_;
  if (!(max_distance > 0)) throw Error("collision checker: max_distance must be positive");
  s.placeGeometries(data);
  return s.linkDistances(max_distance);
}

const std::vector<LinkObstacleDistance>& CollisionChecker::collidingDistances(const Stance& stance,
                                                                              double max_distance) {
  Impl& s = *impl_;
  if (!(max_distance > 0)) throw Error("collision checker: max_distance must be positive");
  return s.obstacleDistances(stance, max_distance, s.links_reported);
}

const std::vector<LinkLinkDistance>& CollisionChecker::collidingSelfDistances(double max_distance) {
  Impl& s = *impl_;
  if (!(max_distance > 0)) throw Error("collision checker: max_distance must be positive");
  return s.linkDistances(max_distance, s.links_reported);
}

const std::vector<LinkLinkDistance>& CollisionChecker::Impl::linkDistances(double max_distance,
                                                                           bool colliding_only) {
  Impl& s = *this;
  s.self_distances.clear();
  s.self_best.assign(s.rm.pairs.size(), -1);
  for (const auto& gp : s.rm.geom_pairs) {
    if (colliding_only && !(s.link_hit[static_cast<std::size_t>(s.geometry.link(gp.first))] &&
                            s.link_hit[static_cast<std::size_t>(s.geometry.link(gp.second))]))
      continue;
    const GeometryWorld& wa = s.geometry.world(gp.first);
    const GeometryWorld& wb = s.geometry.world(gp.second);
    const PreparedGeometry& a = s.geometry.prepared(gp.first);
    const PreparedGeometry& b = s.geometry.prepared(gp.second);
    if ((wa.sphere - wb.sphere).norm() - a.sphere_radius - b.sphere_radius >= max_distance)
      continue;
    Vec3 pa, pb;
    const double d = s.narrow.distance(a.geometry, wa.tf, b.geometry, wb.tf, pa, pb);
    if (d >= max_distance) continue;
    int& k = s.self_best[static_cast<std::size_t>(gp.link_pair)];
    if (k >= 0 && s.self_distances[static_cast<std::size_t>(k)].distance <= d) continue;
    if (k < 0) {
      k = static_cast<int>(s.self_distances.size());
      s.self_distances.emplace_back();
    }
    LinkLinkDistance& e = s.self_distances[static_cast<std::size_t>(k)];
    e.first = s.geometry.link(gp.first);
    e.second = s.geometry.link(gp.second);
    e.distance = d;
    e.on_first = pa;
    e.on_second = pb;
  }
  return s.self_distances;
}

const std::vector<LinkObstacleDistance>& CollisionChecker::Impl::obstacleDistances(
    const Stance& stance, double max_distance, bool colliding_only) {
  Impl& s = *this;
  s.exemption.beginCheck(stance);
  s.distances.clear();
  for (int l = 0; l < s.nlinks; ++l) {
    if (colliding_only && !s.link_hit[static_cast<std::size_t>(l)]) continue;
    for (int o = 0; o < s.nobst; ++o) {
      const auto& og = s.em.geometry[static_cast<std::size_t>(o)];
      const bool cloud =
          s.em.obstacles[static_cast<std::size_t>(o)].type == ObstacleType::PointCloud;
      if (cloud)
        s.exemption.prepareRegions();
      else if (s.exemption.pairExempt(l, o))
        continue;
      LinkObstacleDistance best;
      best.distance = max_distance;
      bool found = false;
      for (int g : s.geometry.linkGeometries(l)) {
        const PreparedGeometry& b = s.geometry.prepared(g);
        const GeometryWorld& w = s.geometry.world(g);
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
          // The nearest occupied cell that is not exempt, each a box of the cloud's cell size.
          double d = best.distance;
          bool f = false;
          coal::Box& box = s.cell_box[static_cast<std::size_t>(o)];
          nearestLeaves(og, rootOf(og), w.sphere, b.sphere_radius, w.aabb_min, w.aabb_max, d,
                        [&](const NodeRef& leaf) {
                          if (s.exemption.cellExempt(leaf.lo, leaf.hi)) return;
                          box.halfSide = 0.5 * (leaf.hi - leaf.lo);
                          coal::Transform3s tc = coal::Transform3s::Identity();
                          tc.setTranslation(0.5 * (leaf.lo + leaf.hi));
                          Vec3 a, c;
                          const double dc = s.narrow.distance(b.geometry, w.tf, &box, tc, a, c);
                          if (dc < d) d = dc, pa = a, pb = c, f = true;
                        });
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
const Robot& CollisionChecker::robot() const { return impl_->robot; }
const Environment& CollisionChecker::environment() const { return impl_->env; }

int CollisionChecker::chainOfLink(int link) const {
  if (link < 0 || link >= impl_->nlinks)
    throw Error("collision checker: link index " + std::to_string(link) + " out of range [0, " +
                std::to_string(impl_->nlinks) + ")");
  const auto& cs = impl_->link_chains[static_cast<std::size_t>(link)];
  return cs.empty() ? -1 : cs.front();
}

Eigen::AlignedBox3d CollisionChecker::linkBounds(const RobotData& data, int link) {
  Impl& s = *impl_;
  if (link < 0 || link >= s.nlinks)
    throw Error("collision checker: link index " + std::to_string(link) + " out of range [0, " +
                std::to_string(s.nlinks) + ")");
  s.placeGeometries(data);
  Eigen::AlignedBox3d box;
  for (int g : s.geometry.linkGeometries(link)) {
    box.extend(s.geometry.world(g).aabb_min);
    box.extend(s.geometry.world(g).aabb_max);
  }
  return box;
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
