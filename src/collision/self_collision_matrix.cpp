#include "collision/self_collision_matrix.hpp"

#include <map>
#include <random>
#include <set>
#include <sstream>

#include "collision/collision_detail.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "collision/self_pairs.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "util/file_cache.hpp"
#include "util/hash.hpp"

namespace nspg {
namespace {

// Version 3: the rules are decided on the URDF's meshes (version 2: on their hulls).
constexpr const char* kCacheHeader = "nspg-self-collision-matrix 3 (meshes)";

std::string cacheKey(const std::vector<std::string>& files, const SelfCollisionMatrixOptions& o) {
  Fnv1a h;
  h.add(kCacheHeader);
  for (const auto& f : files) {
    h.add(f);
    h.addFile(f);
  }
  std::ostringstream params;
  params << o.samples << " " << o.always_fraction << " " << o.seed;
  h.add(params.str());
  return h.hex();
}

using PairReasons = std::map<std::pair<int, int>, std::string>;

/// The pairs of a cache entry, false when it names links this robot doesn't have.
bool parseCache(const std::string& text, const CollisionModel::Impl& r, PairReasons& out) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kCacheHeader) return false;
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < r.collision_links.size(); ++i)
    index[r.collision_links[i]] = static_cast<int>(i);
  PairReasons read;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string a, b, reason;
    if (!std::getline(ls, a, '\t') || !std::getline(ls, b, '\t') || !std::getline(ls, reason))
      return false;
    if (!index.count(a) || !index.count(b)) return false;
    read[{index[a], index[b]}] = reason;
  }
  out = std::move(read);
  return true;
}

std::string formatCache(const CollisionModel::Impl& r, const PairReasons& pairs) {
  std::ostringstream out;
  out << kCacheHeader << "\n";
  for (const auto& [p, reason] : pairs)
    out << r.collision_links[p.first] << "\t" << r.collision_links[p.second] << "\t" << reason
        << "\n";
  return out.str();
}

/// Geometry pairs of the link pairs `links`, each with its index in `links`.
std::vector<GeometryPair> geometryPairs(const RobotGeometry& geometry,
                                        const std::vector<std::pair<int, int>>& links) {
  std::vector<GeometryPair> out;
  for (std::size_t k = 0; k < links.size(); ++k)
    for (int ga : geometry.linkGeometries(links[k].first))
      for (int gb : geometry.linkGeometries(links[k].second))
        out.push_back({ga, gb, static_cast<int>(k)});
  return out;
}

/// MoveIt's "default" rule (in collision at the reference posture) and "always" rule (in
/// collision in at least `always_fraction` of random configurations), tested as the
/// collision checker tests self pairs, on the URDF's meshes (`mesh_view`): a pair whose hulls
/// overlap where its meshes don't stays checked.
PairReasons computeDisabled(const RobotModel& robot, const CollisionModel::Impl& mesh_view,
                            const std::vector<std::pair<int, int>>& cand,
                            const Eigen::VectorXd& reference, const SelfCollisionMatrixOptions& o) {
  const CollisionModel::Impl& r = mesh_view;
  RobotData kinematics(robot);
  pinocchio::Data& data = pinocchioData(kinematics);
  pinocchio::GeometryData geometry_data(r.geom);
  RobotGeometry geometry(r);
  NarrowPhase narrow;
  std::size_t tests = 0;
  PairReasons out;
  updateGeometryPlacements(r, data, geometry_data, reference);
  geometry.place(geometry_data);
  SelfCollisionPairs all(geometry, geometryPairs(geometry, cand), static_cast<int>(cand.size()));
  all.collide(narrow, 0, SelfCollisionPairs::Mode::AllPairs, tests);
  std::vector<std::pair<int, int>> rest;
  for (std::size_t k = 0; k < cand.size(); ++k) {
    if (all.hits()[k])
      out[cand[k]] = "default";
    else
      rest.push_back(cand[k]);
  }
  SelfCollisionPairs others(geometry, geometryPairs(geometry, rest), static_cast<int>(rest.size()));
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int> hits(rest.size(), 0);
  const int nq = r.model().nq;
  Eigen::VectorXd uq(nq), q(nq);
  for (int s = 0; s < o.samples; ++s) {
    for (int i = 0; i < nq; ++i) uq[i] = u(rng);
    detail::fillRandomJointsFromUniform(robot, uq.data(), q);
    updateGeometryPlacements(r, data, geometry_data, q);
    geometry.place(geometry_data);
    others.collide(narrow, 0, SelfCollisionPairs::Mode::AllPairs, tests);
    for (std::size_t k = 0; k < rest.size(); ++k) hits[k] += others.hits()[k];
  }
  for (std::size_t k = 0; k < rest.size(); ++k)
    if (o.samples > 0 && hits[k] >= o.always_fraction * o.samples) out[rest[k]] = "always";
  return out;
}

}  // namespace

std::string selfCollisionCacheDir(const SelfCollisionMatrixOptions& o) {
  return o.cache_dir.empty() ? defaultCacheDir() : o.cache_dir;
}

void buildSelfCollisionPairs(const RobotModel& robot, CollisionModel::Impl& r,
                             const SelfCollisionMatrixOptions& o) {
  const auto& srdf_disabled = robot.srdfDisabledCollisions();
  const int nl = static_cast<int>(r.collision_links.size());
  std::map<std::string, int> index;
  for (int i = 0; i < nl; ++i) index[r.collision_links[i]] = i;

  PairReasons disabled;
  std::vector<std::pair<int, int>> candidates;
  for (int a = 0; a < nl; ++a)
    for (int b = a + 1; b < nl; ++b) {
      if (adjacentLinks(r, a, b))
        disabled[{a, b}] = "adjacent";
      else
        candidates.emplace_back(a, b);
    }

  if (!srdf_disabled.empty()) {
    r.disabled_source = "srdf";
    for (const auto& d : srdf_disabled) {
      const auto ia = index.find(d.links.first), ib = index.find(d.links.second);
      if (ia == index.end() || ib == index.end()) continue;  // a link without geometry
      const auto key = std::minmax(ia->second, ib->second);
      if (key.first == key.second) continue;
      if (!disabled.count(key)) disabled[key] = d.reason;
    }
  } else {
    const FileCache cache(o.use_cache ? selfCollisionCacheDir(o) : std::string());
    const std::string entry = "self-collision-" + cacheKey(robot.modelFiles(), o) + ".tsv";
    PairReasons computed;
    const auto text = cache.read(entry);
    if (text && parseCache(*text, r, computed)) {
      r.disabled_source = "cache";
    } else {
      const Eigen::VectorXd reference = r.postures.empty()
                                            ? Eigen::VectorXd(pinocchio::neutral(r.model()))
                                            : r.postures.front().q;
      computed = computeDisabled(robot, meshView(r), candidates, reference, o);
      r.disabled_source = "computed";
      cache.write(entry, formatCache(r, computed));
    }
    for (const auto& [p, reason] : computed) disabled[p] = reason;
  }

  for (const auto& [p, reason] : disabled)
    r.disabled.push_back({{r.collision_links[p.first], r.collision_links[p.second]}, reason});
  for (const auto& p : candidates)
    if (!disabled.count(p))
      r.pairs.push_back({r.collision_links[p.first], r.collision_links[p.second]});
}

void buildGeometryPairs(CollisionModel::Impl& r) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < r.collision_links.size(); ++i)
    index[r.collision_links[i]] = static_cast<int>(i);
  r.geom_pairs.clear();
  for (std::size_t k = 0; k < r.pairs.size(); ++k) {
    const int la = index[r.pairs[k].first], lb = index[r.pairs[k].second];
    for (std::size_t ga = 0; ga < r.geom_link.size(); ++ga)
      for (std::size_t gb = 0; gb < r.geom_link.size(); ++gb)
        if (r.geom_link[ga] == la && r.geom_link[gb] == lb)
          r.geom_pairs.push_back({static_cast<int>(ga), static_cast<int>(gb), static_cast<int>(k)});
  }
}

}  // namespace nspg
