// The collision checker on CENTAURO: the contact exemption (wheels on a floor, a wall through
// a contact point), colliding pairs and chains, point clouds against the equivalent boxes,
// distances, options, the per-stance cache, and no allocation in isFree.

#include <coal/distance.h>
#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "alloc_counter.hpp"
#include "collision/collision_detail.hpp"
#include "collision/collision_model_impl.hpp"
#include "collision/environment_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/collision/self_collision.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using test::box;
using test::budget;
using test::floorPlane;

/// The exact hull of a hull's vertices, qhull "Qt", or "Qx" when a vertex has more than the
/// 255 neighbours Coal can store (CENTAURO's pelvis).
coal::ConvexBase* exactHullOf(std::shared_ptr<std::vector<coal::Vec3s>> pts, unsigned n) {
  try {
    return coal::ConvexBase::convexHull(pts, n, false, "Qt");
  } catch (const std::exception&) {
    return coal::ConvexBase::convexHull(pts, n, false, "Qx");
  }
}

using Vec3 = Eigen::Vector3d;

const Robot& robot() { return test::centauro(); }

/// homing_balanced stood on a floor at z = 0. homing_balanced itself is not level (with the
/// base at 0.780628 m its front contact frames are 4.8 and 5.6 mm below z = 0, its rear ones
/// 11.6 mm, and wheel_1 is tilted): the IK puts every wheel upright (its lowest point at its
/// contact frame) with its contact 1 mm under the floor, so that the wheels collide with the
/// floor without their contacts and are well within the sink tolerance (1 cm) with them.
Eigen::VectorXd balanced() {
  static const Eigen::VectorXd q = [] {
    Eigen::VectorXd q0 = robot().referencePosture("homing_balanced");
    q0[2] = 0.780628;
    RobotData d(robot());
    forwardKinematics(robot(), d, q0);
    Stance s;
    for (int i = 1; i <= 4; ++i) {
      Contact c;
      c.frame = "contact_" + std::to_string(i);
      c.position = framePlacement(robot(), d, robot().frameId(c.frame)).translation();
      c.position.z() = -0.001;
      c.upright = true;
      s.contacts.push_back(c);
    }
    HierarchicalIK ik(robot());
    const IKResult& r = ik.solve(s, q0, q0);
    if (!r.contacts_met) throw std::runtime_error("balanced(): " + r.message);
    return r.q;
  }();
  return q;
}

void setJoint(Eigen::VectorXd& q, const std::string& joint, double value) {
  q[robot().jointIdxQ()[robot().jointIndex(joint)]] = value;
}

Vec3 framePosition(const Eigen::VectorXd& q, const std::string& frame) {
  RobotData d(robot());
  forwardKinematics(robot(), d, q);
  return framePlacement(robot(), d, robot().frameId(frame)).translation();
}

/// The four wheel point contacts at their frames' positions, lifted to height z.
Stance wheelStance(const Eigen::VectorXd& q, double z = 0) {
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = framePosition(q, c.frame);
    c.position.z() = z;
    s.contacts.push_back(c);
  }
  return s;
}

/// A point cloud: the points of `text` (x y z lines) in a file of `dir`.
Obstacle cloud(const test::TempDir& dir, const std::string& name, const std::string& text,
               double resolution) {
  Obstacle o;
  o.name = name;
  o.type = ObstacleType::PointCloud;
  o.file = dir.write(name + ".xyz", text);
  o.resolution = resolution;
  return withPointCloud(o);
}

/// Points of the rectangle {y = 0, x in [x0, x1], z in [z0, z1]} every `step` m (rows of
/// x, offset by half a step from the edges), optionally with Gaussian noise along y.
std::string planeY(double x0, double x1, double z0, double z1, double step, double noise = 0,
                   unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  std::ostringstream out;
  for (double x = x0 + step / 2; x < x1; x += step)
    for (double z = z0 + step / 2; z < z1; z += step)
      out << x << " " << (noise > 0 ? n(rng) : 0.0) << " " << z << "\n";
  return out.str();
}

std::string planeZ(double x0, double x1, double y0, double y1, double step) {
  std::ostringstream out;
  for (double x = x0 + step / 2; x < x1; x += step)
    for (double y = y0 + step / 2; y < y1; y += step) out << x << " " << y << " 0\n";
  return out.str();
}

bool hasPair(const CollisionReport& r, const std::string& a, const std::string& b) {
  return std::any_of(r.pairs.begin(), r.pairs.end(), [&](const CollidingPair& p) {
    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
  });
}

std::set<std::string> linksHitting(const CollisionReport& r, const std::string& obstacle) {
  std::set<std::string> out;
  for (const auto& p : r.pairs)
    if (!p.self && p.second == obstacle) out.insert(p.first);
  return out;
}

std::string describe(const CollisionReport& r) {
  std::string s;
  for (const auto& p : r.pairs) s += " (" + p.first + ", " + p.second + ")";
  return s.empty() ? " none" : s;
}

int chainIndex(const std::string& name) {
  const auto& cs = robot().chains();
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (cs[i].name == name) return static_cast<int>(i);
  return -1;
}

bool hasChain(const CollisionReport& r, const std::string& name) {
  return std::find(r.chains.begin(), r.chains.end(), chainIndex(name)) != r.chains.end();
}

int linkIndex(const std::string& link) {
  const auto& ls = robot().collision().links();
  return static_cast<int>(std::find(ls.begin(), ls.end(), link) - ls.begin());
}

/// World vertices of a link's convex hulls at q (ground truth for box tests).
std::vector<Vec3> hullVertices(const Eigen::VectorXd& q, const std::string& link) {
  const auto& r = CollisionModelAccess::impl(robot().collision());
  RobotData d(robot());
  pinocchio::GeometryData gd(r.geom);
  updateGeometryPlacements(r, pinocchioData(d), gd, q);
  std::vector<Vec3> out;
  for (std::size_t g = 0; g < r.geom.ngeoms; ++g) {
    if (r.collision_links[static_cast<std::size_t>(r.geom_link[g])] != link) continue;
    const auto* c = dynamic_cast<const coal::ConvexBase*>(r.geom.geometryObjects[g].geometry.get());
    if (!c) continue;
    for (unsigned i = 0; i < c->num_points; ++i) out.push_back(gd.oMg[g].act((*c->points)[i]));
  }
  return out;
}

bool insideBox(const Vec3& p, const Obstacle& b) {
  const Vec3 l = b.pose.inverse() * p;
  return (l.cwiseAbs().array() < b.size.array() / 2).all();
}

/// The world AABB of a link's geometry meets the (axis-aligned) box b: a necessary
/// condition for a collision.
bool aabbMeetsBox(const Eigen::VectorXd& q, const std::string& link, const Obstacle& b) {
  const auto& r = CollisionModelAccess::impl(robot().collision());
  RobotData d(robot());
  pinocchio::GeometryData gd(r.geom);
  updateGeometryPlacements(r, pinocchioData(d), gd, q);
  for (std::size_t g = 0; g < r.geom.ngeoms; ++g) {
    if (r.collision_links[static_cast<std::size_t>(r.geom_link[g])] != link) continue;
    const auto& M = gd.oMg[g];
    const auto& go = *r.geom.geometryObjects[g].geometry;
    Vec3 lo, hi;
    if (const auto* c = dynamic_cast<const coal::ConvexBase*>(&go)) {
      lo.setConstant(1e9), hi.setConstant(-1e9);
      for (unsigned i = 0; i < c->num_points; ++i) {
        const Vec3 p = M.act((*c->points)[i]);
        lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      }
    } else if (const auto* cyl = dynamic_cast<const coal::Cylinder*>(&go)) {
      const Vec3 a = M.rotation().col(2);
      const Vec3 e =
          (cyl->radius * (1 - a.array().square()).sqrt() + cyl->halfLength * a.array().abs());
      lo = M.translation() - e, hi = M.translation() + e;
    } else {
      const Vec3 e = M.rotation().cwiseAbs() * (go.aabb_local.max_ - go.aabb_local.min_) / 2;
      lo = M.act(go.aabb_local.center()) - e, hi = M.act(go.aabb_local.center()) + e;
    }
    const Vec3 blo = b.pose.translation() - b.size / 2, bhi = b.pose.translation() + b.size / 2;
    if ((lo.array() <= bhi.array()).all() && (blo.array() <= hi.array()).all()) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// Contact exemption

TEST(CollisionChecker, WheelsOnTheFloorWithTheirContactsAreFree) {
  Environment env;
  env.add(floorPlane());
  CollisionChecker checker(robot(), env);
  const Eigen::VectorXd q = balanced();
  // Ground truth: each wheel rim is 1 mm into the floor (its contact frame at z = -1 mm).
  for (int i = 1; i <= 4; ++i)
    EXPECT_NEAR(framePosition(q, "contact_" + std::to_string(i)).z(), -0.001, 1e-5);
  CollisionReport report;
  EXPECT_TRUE(checker.isFree(q, wheelStance(q), &report)) << describe(report);
  EXPECT_TRUE(report.free);
  EXPECT_TRUE(report.pairs.empty());
  EXPECT_TRUE(report.chains.empty());
  EXPECT_FALSE(report.base_colliding);
  EXPECT_TRUE(checker.isFree(q, wheelStance(q)));
}

TEST(CollisionChecker, WheelsOnTheFloorWithoutContactsCollide) {
  Environment env;
  env.add(floorPlane());
  CollisionChecker checker(robot(), env);
  const Eigen::VectorXd q = balanced();
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  EXPECT_FALSE(report.free);
  EXPECT_EQ(linksHitting(report, "floor"),
            (std::set<std::string>{"wheel_1", "wheel_2", "wheel_3", "wheel_4"}))
      << describe(report);
  for (const auto& p : report.pairs) EXPECT_FALSE(p.self);
  for (const char* c : {"front_left_leg", "front_right_leg", "rear_left_leg", "rear_right_leg"})
    EXPECT_TRUE(hasChain(report, c)) << c;
  EXPECT_EQ(report.chains.size(), 4u);
  EXPECT_FALSE(report.base_colliding);
  EXPECT_FALSE(checker.isFree(q, Stance{}));
  // Only two contacts: the other two wheels collide.
  Stance two = wheelStance(q);
  two.contacts.erase(two.contacts.begin() + 1, two.contacts.begin() + 3);  // keep 1 and 4
  EXPECT_FALSE(checker.isFree(q, two, &report));
  EXPECT_EQ(linksHitting(report, "floor"), (std::set<std::string>{"wheel_2", "wheel_3"}));
}

TEST(CollisionChecker, TheFloorMustTouchTheContactPoint) {
  Environment env;
  env.add(floorPlane());
  CollisionChecker checker(robot(), env);  // ε_touch = 1 cm
  const Eigen::VectorXd q = balanced();
  // Contact points 2 cm above the floor: the floor does not touch them, the wheels collide.
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, wheelStance(q, 0.02), &report));
  EXPECT_EQ(linksHitting(report, "floor").size(), 4u) << describe(report);
  // 3 mm above: within ε_touch of both the floor and the wheel rims (1 mm below z = 0; the
  // rims reach 4 mm below the contacts' plane, within the sink tolerance).
  EXPECT_TRUE(checker.isFree(q, wheelStance(q, 0.003), &report)) << describe(report);
  CollisionOptions tight;
  tight.touch_tolerance = 0.002;
  CollisionChecker strict(robot(), env, tight);
  EXPECT_FALSE(strict.isFree(q, wheelStance(q, 0.003)));
}

TEST(CollisionChecker, AnAnkleHittingAWallThroughAContactIsStillCaught) {
  const Eigen::VectorXd q = balanced();
  const Vec3 c1 = framePosition(q, "contact_1");
  // A wall whose inner face passes through contact_1: it touches the contact point, and the
  // wheel (exempt with it) but also the ankle above (not exempt: it does not touch c_1).
  const Obstacle wall = box("wall", {c1.x(), c1.y() + 0.1, 0.25}, {0.6, 0.2, 0.5});
  const auto ankle = hullVertices(q, "ankle2_1");
  ASSERT_TRUE(
      std::any_of(ankle.begin(), ankle.end(), [&](const Vec3& p) { return insideBox(p, wall); }));
  Environment env;
  env.add(floorPlane());
  env.add(wall);
  CollisionChecker checker(robot(), env);
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, wheelStance(q), &report));
  EXPECT_TRUE(hasPair(report, "ankle2_1", "wall")) << describe(report);
  EXPECT_FALSE(hasPair(report, "wheel_1", "wall")) << describe(report);
  EXPECT_FALSE(hasPair(report, "wheel_1", "floor"));
  EXPECT_TRUE(hasChain(report, "front_left_leg"));
  // Without the contact the wheel collides with both.
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  EXPECT_TRUE(hasPair(report, "wheel_1", "wall"));
  EXPECT_TRUE(hasPair(report, "wheel_1", "floor"));
}

TEST(CollisionChecker, PointCloudFloorUnderTheWheelsIsExempt) {
  test::TempDir dir;
  Environment env;
  env.add(cloud(dir, "ground", planeZ(-1, 1, -0.6, 0.6, 0.01), 0.02));
  CollisionChecker checker(robot(), env);
  const Eigen::VectorXd q = balanced();
  CollisionReport report;
  EXPECT_TRUE(checker.isFree(q, wheelStance(q), &report)) << describe(report);
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  EXPECT_EQ(linksHitting(report, "ground"),
            (std::set<std::string>{"wheel_1", "wheel_2", "wheel_3", "wheel_4"}))
      << describe(report);
}

TEST(CollisionChecker, NoisyScannedFloorUnderOffCentreSolesIsExempt) {
  // COMAN+'s sole frames lie off the centre of its foot hulls (the heel reaches 0.105 m from
  // them): a scanned floor, 2 cm cells, points up to 1.2 cm above the sole plane, must be
  // exempt under the whole foot, and still collide with the feet without the stance.
  const std::string dir = test::cogimonDir();
  RobotSource src;
  src.urdf = dir + "/cogimon_urdf/urdf/cogimon.urdf";
  src.srdf = dir + "/cogimon_srdf/srdf/cogimon.srdf";
  src.package_dirs = {dir};
  const Robot coman(src);
  const Eigen::VectorXd q = coman.referencePosture("home");
  RobotData d(coman);
  forwardKinematics(coman, d, q);
  Stance feet;
  double z = 0;
  for (const char* f : {"l_sole", "r_sole"}) {
    Contact c;
    c.frame = f;
    c.type = ContactType::Surface;
    c.half_size = {0.1, 0.05};
    const Eigen::Isometry3d T = framePlacement(coman, d, coman.frameId(f));
    c.position = T.translation();
    c.orientation = Eigen::Quaterniond(T.linear());
    z = c.position.z();
    feet.contacts.push_back(c);
  }
  std::ostringstream floor;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-0.012, 0.012);
  const Eigen::Vector3d mid = 0.5 * (feet.contacts[0].position + feet.contacts[1].position);
  for (double x = -0.4; x < 0.4; x += 0.01)
    for (double y = -0.3; y < 0.3; y += 0.01)
      floor << mid.x() + x << " " << mid.y() + y << " " << z + noise(rng) << "\n";
  test::TempDir tmp;
  Environment env;
  env.add(cloud(tmp, "scan", floor.str(), 0.02));
  CollisionChecker checker(coman, env);
  CollisionReport report;
  EXPECT_TRUE(checker.isFree(q, feet, &report)) << describe(report);
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  EXPECT_TRUE(hasPair(report, "LFoot", "scan")) << describe(report);
}

TEST(CollisionChecker, ACloudWallThroughAContactCollidesAboveTheSupportBand) {
  test::TempDir dir;
  const Eigen::VectorXd q = balanced();
  const Vec3 c1 = framePosition(q, "contact_1");
  // A cloud wall through contact_1 (the plane y = c1.y). Only its cells within the support
  // band (1.5 cm plus half a cell) of the contact's plane are exempt: the wheel, which cuts
  // the wall up to 0.25 m above c_1, collides with it, and so does the ankle.
  Obstacle wall = cloud(dir, "wall", planeY(-0.3, 0.3, 0, 0.5, 0.01), 0.02);
  wall.pose.translation() << c1.x(), c1.y(), 0;
  Environment env;
  env.add(floorPlane());
  env.add(wall);
  CollisionChecker checker(robot(), env);
  const int wheel = linkIndex("wheel_1");
  EXPECT_LT(checker.linkBoundingRadius(wheel), 0.2);
  EXPECT_NEAR(
      checker.linkBoundingRadius(wheel),
      CollisionModelAccess::impl(robot().collision()).geom_radius[static_cast<std::size_t>(wheel)],
      1e-12);
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, wheelStance(q), &report));
  EXPECT_TRUE(hasPair(report, "ankle2_1", "wall")) << describe(report);
  EXPECT_TRUE(hasPair(report, "wheel_1", "wall")) << describe(report);
  EXPECT_FALSE(hasPair(report, "wheel_1", "floor"));
  // A ledge of the same cloud (1 cm cells: a band of 2 cm), through the wheel. 1.5 cm high:
  // all its cells are in the support region, exempt for every link. 3 cm high: its top
  // cells (centres 2.5 cm up) are not, and the wheel's rim cuts them.
  for (const double height : {0.015, 0.03}) {
    Obstacle ledge = cloud(dir, "ledge", planeY(-0.05, 0.05, 0, height, 0.005), 0.01);
    ledge.pose.translation() << c1.x(), c1.y(), 0;
    Environment env2;
    env2.add(floorPlane());
    env2.add(ledge);
    CollisionChecker checker2(robot(), env2);
    const bool free = checker2.isFree(q, wheelStance(q), &report);
    if (height < 0.02) {
      EXPECT_TRUE(free) << describe(report);
    } else {
      EXPECT_FALSE(free);
      EXPECT_EQ(linksHitting(report, "ledge"), (std::set<std::string>{"wheel_1"}))
          << describe(report);
    }
    EXPECT_FALSE(checker2.isFree(q, Stance{}, &report));
    EXPECT_TRUE(hasPair(report, "wheel_1", "ledge")) << describe(report);
  }
}

// ---------------------------------------------------------------------------------------
// Pairs and chains

TEST(CollisionChecker, AWallAgainstTheLeftLegsNamesTheirLinksAndChains) {
  const Eigen::VectorXd q = balanced();
  // A low wall on the left (y > 0.40, z < 0.6): the left legs reach into it, the arms are
  // above it, the contact points (y < 0.37) are clear of it.
  const Obstacle wall = box("wall", {0, 0.5, 0.3}, {2.0, 0.2, 0.6});
  Environment env;
  env.add(floorPlane());
  env.add(wall);
  CollisionChecker checker(robot(), env);
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, wheelStance(q), &report));
  const auto hit = linksHitting(report, "wall");
  std::size_t certain = 0;
  for (const auto& link : robot().collision().links()) {
    const auto v = hullVertices(q, link);
    const bool vertex_inside =
        std::any_of(v.begin(), v.end(), [&](const Vec3& p) { return insideBox(p, wall); });
    if (vertex_inside) {
      ++certain;
      EXPECT_TRUE(hit.count(link)) << link << " has a vertex inside the wall;" << describe(report);
    }
    if (hit.count(link)) {
      EXPECT_TRUE(aabbMeetsBox(q, link, wall)) << link;
    }
  }
  EXPECT_GE(certain, 3u);
  for (const auto& l : hit) EXPECT_TRUE(l.back() == '1' || l.back() == '3') << l;  // left legs
  EXPECT_TRUE(hasChain(report, "front_left_leg"));
  EXPECT_TRUE(hasChain(report, "rear_left_leg"));
  EXPECT_FALSE(hasChain(report, "front_right_leg"));
  EXPECT_FALSE(hasChain(report, "left_arm"));
  EXPECT_FALSE(report.base_colliding);
  // Those chains are constrained: they hold the parent links of contact_1 and contact_3.
  for (int i : {1, 3}) {
    const std::string parent = robot().parentLink(robot().frameId("contact_" + std::to_string(i)));
    EXPECT_EQ(parent, "ankle2_" + std::to_string(i));
    const auto& chain = robot().chains()[static_cast<std::size_t>(
        checker.chainOfLink(linkIndex("ankle2_" + std::to_string(i))))];
    EXPECT_TRUE(hasChain(report, chain.name));
    EXPECT_NE(std::find(chain.links.begin(), chain.links.end(), parent), chain.links.end());
  }
  for (const auto& p : report.pairs) EXPECT_FALSE(p.self) << p.first << "-" << p.second;
}

TEST(CollisionChecker, AnArmFoldedIntoTheTorsoNamesBothChains) {
  Eigen::VectorXd q = robot().referencePosture("homing_nominal");
  setJoint(q, "j_arm1_1", -1.0);
  setJoint(q, "j_arm1_2", 0.3);
  setJoint(q, "j_arm1_3", -1.5);
  setJoint(q, "j_arm1_4", -1.8);
  Environment env;
  CollisionChecker checker(robot(), env);
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  EXPECT_TRUE(hasChain(report, "left_arm"));
  EXPECT_TRUE(hasChain(report, "torso"));
  EXPECT_FALSE(hasChain(report, "right_arm"));
  bool torso_pair = false;
  RobotData d(robot());
  for (const auto& p : report.pairs) {
    EXPECT_TRUE(p.self);
    EXPECT_TRUE(linksInCollision(robot(), d, q, p.first, p.second)) << p.first << "-" << p.second;
    torso_pair = torso_pair || p.first == "torso_2" || p.second == "torso_2";
  }
  EXPECT_TRUE(torso_pair) << describe(report);
  // The same pairs as the model's own self-collision query.
  const auto expected = selfCollisions(robot(), d, q);
  EXPECT_EQ(report.pairs.size(), expected.size()) << describe(report);
  for (const auto& p : expected) EXPECT_TRUE(hasPair(report, p.first, p.second));
}

/// Signed distance between two robot geometries at the placements in d, by Coal's GJK/EPA
/// on the exact hulls of the model's hull vertices (the model's hulls may come with vertex
/// graphs on which Coal's support search stops early).
double exactDistance(const pinocchio::GeometryData& gd, int a, int b) {
  static std::vector<std::shared_ptr<coal::CollisionGeometry>> exact;
  const auto& r = CollisionModelAccess::impl(robot().collision());
  if (exact.empty())
    for (const auto& go : r.geom.geometryObjects) {
      const auto* c = dynamic_cast<const coal::ConvexBase*>(go.geometry.get());
      if (!c) {
        exact.push_back(go.geometry);
        continue;
      }
      auto pts = std::make_shared<std::vector<coal::Vec3s>>(*c->points);
      exact.emplace_back(exactHullOf(pts, c->num_points));
    }
  const auto& Ma = gd.oMg[static_cast<std::size_t>(a)];
  const auto& Mb = gd.oMg[static_cast<std::size_t>(b)];
  coal::DistanceRequest request(false, true);
  coal::DistanceResult result;
  return coal::distance(exact[static_cast<std::size_t>(a)].get(),
                        coal::Transform3s(Ma.rotation(), Ma.translation()),
                        exact[static_cast<std::size_t>(b)].get(),
                        coal::Transform3s(Mb.rotation(), Mb.translation()), request, result);
}

TEST(CollisionChecker, SelfCollisionsMatchExactDistancesOnRandomConfigurations) {
  Environment env;
  CollisionChecker checker(robot(), env);
  const auto& r = CollisionModelAccess::impl(robot().collision());
  RobotData d(robot());
  pinocchio::GeometryData gd(r.geom);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int colliding = 0, free = 0;
  for (int k = 0; k < 150; ++k) {
    const Eigen::VectorXd q = randomConfiguration(robot(), [&] { return u(rng); });
    CollisionReport report;
    const bool f = checker.isFree(q, Stance{}, &report);
    EXPECT_EQ(f, checker.isFree(q, Stance{}));
    updateGeometryPlacements(r, pinocchioData(d), gd, q);
    std::size_t truth = 0;
    for (const auto& gp : r.geom_pairs) {
      const auto& lp = r.pairs[static_cast<std::size_t>(gp.link_pair)];
      const double dist = exactDistance(gd, gp.first, gp.second);
      if (std::abs(dist) < 1e-6) continue;  // touching: either verdict
      truth += dist < 0;
      EXPECT_EQ(hasPair(report, lp.first, lp.second), dist < 0)
          << "sample " << k << ": " << lp.first << "-" << lp.second << " at " << dist;
    }
    EXPECT_EQ(report.pairs.size(), truth) << "sample " << k << describe(report);
    // The model's queries are the checker's: the same pairs, and the first hit among them.
    std::set<std::pair<std::string, std::string>> checked, model;
    for (const auto& p : report.pairs) checked.insert({p.first, p.second});
    for (const auto& p : selfCollisions(robot(), d, q)) model.insert({p.first, p.second});
    EXPECT_EQ(model, checked) << "sample " << k << describe(report);
    const auto first = selfCollisions(robot(), d, q, true);
    ASSERT_EQ(first.size(), f ? 0u : 1u) << "sample " << k;
    if (!f) {
      EXPECT_TRUE(checked.count({first[0].first, first[0].second})) << "sample " << k;
    }
    EXPECT_EQ(isSelfCollisionFree(robot(), d, q), f) << "sample " << k;
    (f ? free : colliding) += 1;
  }
  EXPECT_GT(colliding, 10);
  EXPECT_GT(free, 10);
}

/// Random postures about `q`: joints drawn towards a random configuration by up to a fifth
/// of the way, the base shifted sideways by up to ±4 cm.
std::vector<Eigen::VectorXd> posturesAbout(const Eigen::VectorXd& q, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd r = randomConfiguration(robot(), [&] { return u(rng); });
    Eigen::VectorXd p = q;
    const double t = 0.2 * u(rng) * u(rng);
    p.tail(q.size() - 7) += t * (r.tail(q.size() - 7) - q.tail(q.size() - 7));
    p[1] += 0.08 * (u(rng) - 0.5);
    out.push_back(p);
  }
  return out;
}

/// A floor, a box wall on the left and a noisy cloud wall on the right of CENTAURO.
Environment corridor(const test::TempDir& dir) {
  Environment env;
  env.add(floorPlane());
  env.add(box("left", {0, 0.6, 0.9}, {3, 0.1, 1.8}));
  Obstacle wall = cloud(dir, "cloud", planeY(-1, 1, 0, 1.5, 0.01, 0.005), 0.02);
  wall.pose.translation() << 0, -0.58, 0;
  env.add(wall);
  return env;
}

void expectSameReport(const CollisionReport& a, const CollisionReport& b, int k) {
  EXPECT_EQ(a.free, b.free) << "sample " << k;
  ASSERT_EQ(a.pairs.size(), b.pairs.size()) << "sample " << k << describe(a) << " /" << describe(b);
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_EQ(a.pairs[i].first, b.pairs[i].first) << "sample " << k;
    EXPECT_EQ(a.pairs[i].second, b.pairs[i].second) << "sample " << k;
    EXPECT_EQ(a.pairs[i].self, b.pairs[i].self) << "sample " << k;
  }
  EXPECT_EQ(a.chains, b.chains) << "sample " << k;
  EXPECT_EQ(a.base_colliding, b.base_colliding) << "sample " << k;
}

TEST(CollisionChecker, ThePlacementsOverloadGivesTheSameVerdictsAndReports) {
  test::TempDir dir;
  const Environment env = corridor(dir);
  CollisionChecker checker(robot(), env);
  const Stance stance = wheelStance(balanced());
  RobotData d(robot());
  int free = 0, colliding = 0;
  int k = 0;
  for (const auto& q : posturesAbout(balanced(), 60, 21)) {
    CollisionReport from_q, from_data;
    const bool f = checker.isFree(q, stance, &from_q);
    EXPECT_EQ(checker.isFree(q, stance), f) << "sample " << k;
    // Each kinematics function leaves placements the check can use.
    switch (k % 3) {
      case 0:
        forwardKinematics(robot(), d, q);
        break;
      case 1:
        computeKinematics(robot(), d, q);
        break;
      default:
        computeFrameJacobians(robot(), d, q);
        break;
    }
    EXPECT_EQ(checker.isFree(d, stance, &from_data), f) << "sample " << k;
    EXPECT_EQ(checker.isFree(d, stance), f) << "sample " << k;
    expectSameReport(from_q, from_data, k);
    // Without pairs (the search's report): the same chains and base flag, no pairs.
    CollisionReport chains_only;
    chains_only.with_pairs = false;
    EXPECT_EQ(checker.isFree(d, stance, &chains_only), f) << "sample " << k;
    EXPECT_EQ(chains_only.chains, from_q.chains) << "sample " << k;
    EXPECT_EQ(chains_only.base_colliding, from_q.base_colliding) << "sample " << k;
    EXPECT_TRUE(chains_only.pairs.empty());
    (f ? free : colliding) += 1;
    ++k;
  }
  EXPECT_GE(free, 5);
  EXPECT_GE(colliding, 5);
  // The data of another robot is refused.
  const Robot walker(test::walkerSource());
  RobotData other(walker);
  forwardKinematics(walker, other, walker.defaultPosture());
  test::expectError([&] { checker.isFree(other, Stance{}); }, {"robot data", robot().name()});
}

TEST(CollisionChecker, ABoxAtThePelvisOnlyIsBaseColliding) {
  const Eigen::VectorXd q = balanced();
  const auto v = hullVertices(q, "pelvis");
  // A 4 cm box around the pelvis hull's rearmost vertex.
  const Vec3 rear = *std::min_element(v.begin(), v.end(),
                                      [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  const Obstacle block = box("block", rear, {0.04, 0.04, 0.04});
  for (const auto& link : robot().collision().links())
    if (link != "pelvis") {
      ASSERT_FALSE(aabbMeetsBox(q, link, block)) << link;
    }
  Environment env;
  env.add(block);
  CollisionChecker checker(robot(), env);
  CollisionReport report;
  EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
  ASSERT_EQ(report.pairs.size(), 1u) << describe(report);
  EXPECT_EQ(report.pairs[0].first, "pelvis");
  EXPECT_EQ(report.pairs[0].second, "block");
  EXPECT_FALSE(report.pairs[0].self);
  EXPECT_TRUE(report.chains.empty());
  EXPECT_TRUE(report.base_colliding);
  EXPECT_EQ(checker.chainOfLink(linkIndex("pelvis")), -1);
  EXPECT_EQ(checker.chainOfLink(linkIndex("wheel_1")), chainIndex("front_left_leg"));
  test::expectError([&] { checker.chainOfLink(-1); }, {"link index -1", "out of range"});
}

// ---------------------------------------------------------------------------------------
// Point clouds against boxes

TEST(CollisionChecker, APointCloudWallGivesTheBoxVerdictsAcrossASweep) {
  test::TempDir dir;
  const double res = 0.02;
  const std::string points = planeY(-1, 1, 0, 1.5, 0.01);  // 30 000 points, 4 per cell face
  const Eigen::VectorXd q = balanced();
  int free = 0, colliding = 0;
  for (int k = 0; k < 20; ++k) {
    const double y = 0.30 + 0.02 * k + 0.003;  // 0.303 .. 0.683, off the cell boundaries
    Obstacle wall = cloud(dir, "wall", points, res);
    wall.pose.translation() << 0, y, 0;
    Environment cloud_env;
    cloud_env.add(wall);
    Environment box_env;
    box_env.add(box("wall", {0, y, 0.75}, {2, 1e-3, 1.5}));
    CollisionChecker with_cloud(robot(), cloud_env), with_box(robot(), box_env);
    const bool box_free = with_box.isFree(q, Stance{});
    const bool cloud_free = with_cloud.isFree(q, Stance{});
    double gap = 1.0;  // distance from the robot to the box wall
    for (const auto& d : with_box.distances(q, Stance{}, 1.0)) gap = std::min(gap, d.distance);
    if (!box_free) {
      EXPECT_FALSE(cloud_free) << "y = " << y;  // the cells cover the plane
    }
    if (box_free && gap > res) {
      EXPECT_TRUE(cloud_free) << "y = " << y << ", gap " << gap;
    }
    if (box_free != cloud_free) {
      EXPECT_LT(gap, res) << "y = " << y;
    }
    (box_free ? free : colliding) += 1;
    // Reports name the same links, away from the boundary.
    CollisionReport rc, rb;
    with_cloud.isFree(q, Stance{}, &rc);
    with_box.isFree(q, Stance{}, &rb);
    if (gap > res || !box_free) {
      for (const auto& l : linksHitting(rb, "wall"))
        EXPECT_TRUE(linksHitting(rc, "wall").count(l)) << l;
    }
  }
  EXPECT_GE(free, 5);
  EXPECT_GE(colliding, 5);
}

TEST(CollisionChecker, NoisyCloudWallMatchesItsCells) {
  // A noisy wall (5 mm) at a coarser resolution: the verdict is the one of its occupied
  // cells taken as boxes, found by brute force.
  test::TempDir dir;
  const Eigen::VectorXd q = balanced();
  Obstacle wall = cloud(dir, "wall", planeY(-0.8, 0.8, 0, 1.2, 0.01, 0.005, 5), 0.05);
  wall.pose.translation() << 0, 0.45, 0;
  Environment env;
  env.add(wall);
  CollisionChecker checker(robot(), env);
  CollisionReport report;
  checker.isFree(q, Stance{}, &report);
  const auto& g = EnvironmentAccess::impl(env).geometry[0];
  const auto& r = CollisionModelAccess::impl(robot().collision());
  RobotData d(robot());
  pinocchio::GeometryData gd(r.geom);
  updateGeometryPlacements(r, pinocchioData(d), gd, q);
  std::set<std::string> truth;
  coal::Box cell(0.05, 0.05, 0.05);
  for (const auto& c : g.cells) {
    const Vec3& p = g.points[c.begin];
    const auto key = g.tree->coordToKey(p.x(), p.y(), p.z());
    const Vec3 mid(g.tree->keyToCoord(key[0]), g.tree->keyToCoord(key[1]),
                   g.tree->keyToCoord(key[2]));
    coal::Transform3s tc = coal::Transform3s::Identity();
    tc.setTranslation(mid);
    for (std::size_t k = 0; k < r.geom.ngeoms; ++k) {
      const auto& M = gd.oMg[k];
      coal::CollisionRequest req;
      coal::CollisionResult res;
      if (coal::collide(r.geom.geometryObjects[k].geometry.get(),
                        coal::Transform3s(M.rotation(), M.translation()), &cell, tc, req, res))
        truth.insert(r.collision_links[static_cast<std::size_t>(r.geom_link[k])]);
    }
  }
  EXPECT_FALSE(truth.empty());
  EXPECT_EQ(linksHitting(report, "wall"), truth) << describe(report);
}

// ---------------------------------------------------------------------------------------
// Distances

/// A box beside wheel_1, `gap` m from its rim, in the wheel's plane, horizontally.
Obstacle boxBesideWheel(const Eigen::VectorXd& q, double gap, Vec3* direction = nullptr) {
  const auto& r = CollisionModelAccess::impl(robot().collision());
  RobotData d(robot());
  pinocchio::GeometryData gd(r.geom);
  updateGeometryPlacements(r, pinocchioData(d), gd, q);
  const int link = linkIndex("wheel_1");
  std::size_t g = 0;
  while (r.geom_link[g] != link) ++g;
  const auto* cyl = dynamic_cast<const coal::Cylinder*>(r.geom.geometryObjects[g].geometry.get());
  EXPECT_NE(cyl, nullptr);
  const auto& M = gd.oMg[g];
  const Vec3 axis = M.rotation().col(2);
  Vec3 dir = axis.cross(Vec3::UnitZ()).normalized();  // horizontal, in the wheel's plane
  if (dir.x() < 0) dir = -dir;                        // forward
  if (direction) *direction = dir;
  Obstacle b = box("block", M.translation() + (cyl->radius + gap + 0.05) * dir, {0.1, 0.1, 0.1});
  b.pose.linear().col(0) = dir;
  b.pose.linear().col(1) = Vec3::UnitZ().cross(dir);
  b.pose.linear().col(2) = Vec3::UnitZ();
  return b;
}

TEST(CollisionChecker, DistanceFromAWheelToABox) {
  const Eigen::VectorXd q = balanced();
  for (double gap : {0.03, 0.08}) {
    Vec3 dir;
    Environment env;
    env.add(boxBesideWheel(q, gap, &dir));
    env.add(floorPlane());
    CollisionChecker checker(robot(), env);
    const auto& ds = checker.distances(q, wheelStance(q), 0.2);
    const auto it = std::find_if(ds.begin(), ds.end(), [&](const LinkObstacleDistance& d) {
      return d.link == linkIndex("wheel_1") && d.obstacle == 0;
    });
    ASSERT_NE(it, ds.end());
    EXPECT_NEAR(it->distance, gap, 1e-3);
    EXPECT_NEAR((it->on_obstacle - it->on_link).norm(), gap, 1e-3);
    EXPECT_NEAR((it->on_obstacle - it->on_link).normalized().dot(dir), 1.0, 1e-3);
    for (const auto& d : ds) {
      EXPECT_LT(d.distance, 0.2);
      // The wheels touch the floor at their contacts: exempt, left out.
      EXPECT_FALSE(
          d.obstacle == 1 &&
          robot().collision().links()[static_cast<std::size_t>(d.link)].rfind("wheel_", 0) == 0);
    }
    // The floor is 6-7 cm below the ankles.
    const auto floor = std::find_if(ds.begin(), ds.end(), [&](const LinkObstacleDistance& d) {
      return d.link == linkIndex("ankle2_1") && d.obstacle == 1;
    });
    ASSERT_NE(floor, ds.end());
    const auto v = hullVertices(q, "ankle2_1");
    const double lowest = std::min_element(v.begin(), v.end(), [](const Vec3& a, const Vec3& b) {
                            return a.z() < b.z();
                          })->z();
    EXPECT_NEAR(floor->distance, lowest, 1e-6);
  }
  // Penetrating: negative.
  Environment env;
  env.add(boxBesideWheel(q, -0.02));
  CollisionChecker checker(robot(), env);
  const auto& ds = checker.distances(q, Stance{}, 0.1);
  const auto it = std::find_if(ds.begin(), ds.end(), [&](const LinkObstacleDistance& d) {
    return d.link == linkIndex("wheel_1");
  });
  ASSERT_NE(it, ds.end());
  EXPECT_NEAR(it->distance, -0.02, 1e-3);
}

TEST(CollisionChecker, CloudDistanceIsTheDistanceToItsCells) {
  test::TempDir dir;
  const Eigen::VectorXd q = balanced();
  // Points on y = 0.61 fill the cell slab y in [0.60, 0.62], x in [-1, 1], z in [0, 1.5].
  Obstacle wall = cloud(dir, "wall", planeY(-1, 1, 0, 1.5, 0.01), 0.02);
  wall.pose.translation() << 0, 0.61, 0;
  Environment cloud_env, box_env;
  cloud_env.add(wall);
  box_env.add(box("wall", {0, 0.61, 0.75}, {2, 0.02, 1.5}));
  CollisionChecker with_cloud(robot(), cloud_env), with_box(robot(), box_env);
  const auto dc = with_cloud.distances(q, Stance{}, 0.25);
  const auto db = with_box.distances(q, Stance{}, 0.25);
  ASSERT_GE(db.size(), 5u);
  ASSERT_EQ(dc.size(), db.size());
  for (std::size_t i = 0; i < db.size(); ++i) {
    EXPECT_EQ(dc[i].link, db[i].link);
    EXPECT_NEAR(dc[i].distance, db[i].distance, 1e-4)
        << robot().collision().links()[static_cast<std::size_t>(db[i].link)];
  }
}

// ---------------------------------------------------------------------------------------
// The narrow phase's boolean test and support points against Coal's distances and the hulls

/// The exact hulls of a few of CENTAURO's links (pelvis, ankle, arm, wheel), then a box, a
/// cylinder, a sphere and a capsule (with `cell`: a 2 cm box, an octree cell, after the box),
/// their local boxes computed. `hulls`: how many of them are hulls.
std::vector<std::shared_ptr<coal::ShapeBase>> testShapes(bool cell, std::size_t* hulls = nullptr) {
  const auto& r = CollisionModelAccess::impl(robot().collision());
  std::vector<std::shared_ptr<coal::ShapeBase>> shapes;
  for (const char* link : {"pelvis", "ankle2_1", "arm1_4", "ball1"})
    for (std::size_t g = 0; g < r.geom.ngeoms; ++g)
      if (r.collision_links[static_cast<std::size_t>(r.geom_link[g])] == link) {
        const auto* c =
            dynamic_cast<const coal::ConvexBase*>(r.geom.geometryObjects[g].geometry.get());
        if (!c) throw Error(std::string("test: link ") + link + " is not a hull");
        auto pts = std::make_shared<std::vector<coal::Vec3s>>(*c->points);
        shapes.emplace_back(exactHullOf(pts, c->num_points));
      }
  if (hulls) *hulls = shapes.size();
  shapes.push_back(std::make_shared<coal::Box>(0.3, 0.05, 0.2));
  if (cell) shapes.push_back(std::make_shared<coal::Box>(0.02, 0.02, 0.02));
  shapes.push_back(std::make_shared<coal::Cylinder>(0.124, 0.03));
  shapes.push_back(std::make_shared<coal::Sphere>(0.07));
  shapes.push_back(std::make_shared<coal::Capsule>(0.05, 0.2));
  for (auto& sh : shapes) sh->computeLocalAABB();
  return shapes;
}

TEST(NarrowPhase, DistanceAgreesWithCoalsDistanceAndDoesNotAllocate) {
  // NarrowPhase::distance runs Coal's GJK and EPA itself on two convex shapes (no per-call
  // reset): the same signed distance and witness points as coal::distance, separated and
  // penetrating, on CENTAURO's hulls, boxes, cylinders, spheres and capsules.
  const auto shapes = testShapes(true);
  NarrowPhase narrow;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int penetrating = 0, separated = 0;
  auto pairOf = [&](int k, coal::Transform3s& Ta, coal::Transform3s& Tb) {
    const Eigen::Matrix3d Ra = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Matrix3d Rb = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const double reach = k % 2 ? 0.1 : 0.3;
    Ta = coal::Transform3s(Ra, Vec3(reach * u(rng), reach * u(rng), reach * u(rng)));
    Tb = coal::Transform3s(Rb, Vec3::Zero());
  };
  for (int k = 0; k < 3000; ++k) {
    const std::size_t a = static_cast<std::size_t>(rng() % shapes.size());
    const std::size_t b = static_cast<std::size_t>(rng() % shapes.size());
    coal::Transform3s Ta, Tb;
    pairOf(k, Ta, Tb);
    coal::DistanceRequest request(true, true);
    request.gjk_initial_guess = coal::GJKInitialGuess::BoundingVolumeGuess;
    coal::DistanceResult result;
    const double want = coal::distance(shapes[a].get(), Ta, shapes[b].get(), Tb, request, result);
    Vec3 pa, pb;
    const double got = narrow.distance(shapes[a].get(), Ta, shapes[b].get(), Tb, pa, pb);
    // EPA's and GJK's tolerances are 1e-6: the same algorithm to that precision.
    EXPECT_NEAR(got, want, 1e-5) << "shapes " << a << ", " << b;
    EXPECT_NEAR((pa - pb).norm(), std::abs(got), 1e-5);
    if (want > 1e-4) {
      EXPECT_LT((pa - result.nearest_points[0]).norm(), 1e-3) << "shapes " << a << ", " << b;
      EXPECT_LT((pb - result.nearest_points[1]).norm(), 1e-3) << "shapes " << a << ", " << b;
    }
    (got < 0 ? penetrating : separated) += 1;
  }
  EXPECT_GT(penetrating, 300);
  EXPECT_GT(separated, 300);
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  std::vector<std::pair<coal::Transform3s, coal::Transform3s>> poses(200);
  for (int k = 0; k < 200; ++k)
    pairOf(k, poses[static_cast<std::size_t>(k)].first, poses[static_cast<std::size_t>(k)].second);
  Vec3 pa, pb;
  double sum = 0;
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 200; ++k) {
    const auto& [Ta, Tb] = poses[static_cast<std::size_t>(k)];
    sum += narrow.distance(shapes[static_cast<std::size_t>(k) % shapes.size()].get(), Ta,
                           shapes[static_cast<std::size_t>(k * 7 + 3) % shapes.size()].get(), Tb,
                           pa, pb);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(NarrowPhase, WithinMarginAgreesWithCoalDistance) {
  // Shapes: the exact hulls of a few links, a box, a cylinder, a sphere, a capsule, a point.
  std::size_t hulls = 0;
  const auto shapes = testShapes(false, &hulls);
  coal::Sphere point(0.0);  // the point of the touch tests
  coal::Sphere tiny(1e-9);  // its stand-in for coal::distance
  NarrowPhase narrow;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int within = 0, apart = 0;
  for (int k = 0; k < 4000; ++k) {
    const std::size_t a = static_cast<std::size_t>(rng() % (shapes.size() + 1));
    const std::size_t b = static_cast<std::size_t>(rng() % shapes.size());
    const Eigen::Matrix3d Ra = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Matrix3d Rb = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Vec3 ta(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)), tb = Vec3::Zero();
    const double margin = k % 2 ? 0.0 : 0.03 * (u(rng) + 1);
    const coal::ShapeBase& sa = a < shapes.size() ? *shapes[a] : point;
    const coal::CollisionGeometry* ga = a < shapes.size() ? shapes[a].get() : &tiny;
    const coal::Transform3s Ta(Ra, ta), Tb(Rb, tb);
    coal::DistanceRequest request(false, true);
    coal::DistanceResult result;
    const double dist = coal::distance(ga, Ta, shapes[b].get(), Tb, request, result);
    if (std::abs(dist - margin) < 1e-6) continue;
    const bool got = narrow.within(sa, Ta, *shapes[b], Tb, margin, ta - tb);
    EXPECT_EQ(got, dist <= margin)
        << "shapes " << a << ", " << b << ": distance " << dist << ", margin " << margin;
    (got ? within : apart) += 1;
  }
  EXPECT_GT(within, 500);
  EXPECT_GT(apart, 500);
  // Support points of the hulls: the farthest vertex along the direction.
  for (int k = 0; k < 2000; ++k) {
    const std::size_t h = static_cast<std::size_t>(rng() % hulls);
    const auto& c = static_cast<const coal::ConvexBase&>(*shapes[h]);
    const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const coal::Transform3s T(R, Vec3(u(rng), u(rng), u(rng)));
    const Vec3 d = Vec3(u(rng), u(rng), u(rng)).normalized();
    double best = -1e300;
    for (unsigned i = 0; i < c.num_points; ++i)
      best = std::max(best, d.dot(T.transform((*c.points)[i])));
    EXPECT_NEAR(d.dot(narrow.support(c, T, d)), best, 1e-9) << "hull " << h;
  }
}

// ---------------------------------------------------------------------------------------
// Options, cache, allocation, errors

TEST(CollisionChecker, SecurityMarginAndOptions) {
  const Eigen::VectorXd q = balanced();
  Environment env;
  env.add(boxBesideWheel(q, 0.005));
  CollisionChecker plain(robot(), env);
  EXPECT_TRUE(plain.isFree(q, Stance{}));
  CollisionOptions margin;
  margin.security_margin = 0.01;
  CollisionChecker cautious(robot(), env, margin);
  CollisionReport report;
  EXPECT_FALSE(cautious.isFree(q, Stance{}, &report));
  EXPECT_TRUE(hasPair(report, "wheel_1", "block")) << describe(report);

  Eigen::VectorXd folded = robot().referencePosture("homing_nominal");
  setJoint(folded, "j_arm1_1", -1.0);
  setJoint(folded, "j_arm1_2", 0.3);
  setJoint(folded, "j_arm1_3", -1.5);
  setJoint(folded, "j_arm1_4", -1.8);
  Environment floor_env;  // homing_nominal has the base at z = 0: a floor well below
  Obstacle low = floorPlane();
  low.pose.translation().z() = -5;
  floor_env.add(low);
  CollisionOptions no_self;
  no_self.check_self = false;
  CollisionOptions no_env;
  no_env.check_environment = false;
  EXPECT_FALSE(CollisionChecker(robot(), floor_env).isFree(folded, Stance{}));
  EXPECT_TRUE(CollisionChecker(robot(), floor_env, no_self).isFree(folded, Stance{}));  // floor far
  EXPECT_FALSE(CollisionChecker(robot(), floor_env, no_env).isFree(folded, Stance{}));
  Environment ground;
  ground.add(floorPlane());
  EXPECT_FALSE(CollisionChecker(robot(), ground, no_self).isFree(q, Stance{}));
  EXPECT_TRUE(CollisionChecker(robot(), ground, no_env).isFree(q, Stance{}));
}

TEST(CollisionChecker, PerStanceWorkIsCachedAndIsFreeDoesNotAllocate) {
  test::TempDir dir;
  const Eigen::VectorXd q = balanced();
  Environment env;
  env.add(floorPlane());
  env.add(box("left", {0, 0.6, 0.9}, {3, 0.1, 1.8}));  // 5 cm beside the legs
  Obstacle wall = cloud(dir, "cloud", planeY(-1, 1, 0, 1.5, 0.01, 0.005), 0.02);
  wall.pose.translation() << 0, -0.58, 0;  // 4 cm beside the legs
  env.add(wall);
  CollisionChecker checker(robot(), env);
  const Stance stance = wheelStance(q);
  Eigen::VectorXd left = q, right = q;  // the base moved 10 cm sideways: into a wall
  left[1] += 0.1;
  right[1] -= 0.1;
  CollisionReport report;
  checker.isFree(q, stance, &report);  // warm-up (report mode may allocate)
  EXPECT_TRUE(report.free) << describe(report);
  checker.isFree(left, stance, &report);
  EXPECT_TRUE(hasPair(report, "hip2_3", "left")) << describe(report);
  checker.isFree(right, stance, &report);
  EXPECT_TRUE(hasPair(report, "hip2_4", "cloud")) << describe(report);
  EXPECT_EQ(checker.stats().stance_updates, 1u);
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  g_allocations = 0;
  g_counting = true;
  bool free = false, hit_left = true, hit_right = true;
  for (int i = 0; i < 20; ++i) {
    free = checker.isFree(q, stance);
    hit_left = checker.isFree(left, stance);
    hit_right = checker.isFree(right, stance);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(free);
  EXPECT_FALSE(hit_left);
  EXPECT_FALSE(hit_right);
  // On placements computed by the caller.
  RobotData at_q(robot()), at_left(robot());
  forwardKinematics(robot(), at_q, q);
  computeKinematics(robot(), at_left, left);
  g_allocations = 0;
  g_counting = true;
  bool free_data = false, hit_data = true;
  for (int i = 0; i < 20; ++i) {
    free_data = checker.isFree(at_q, stance);
    hit_data = checker.isFree(at_left, stance);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(free_data);
  EXPECT_FALSE(hit_data);
  // The search's report (chains, no pairs) allocates nothing either, once warm.
  CollisionReport chains;
  chains.with_pairs = false;
  checker.isFree(at_left, stance, &chains);
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 20; ++i) checker.isFree(at_left, stance, &chains);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_FALSE(chains.free);
  EXPECT_FALSE(chains.chains.empty());
  EXPECT_EQ(checker.stats().stance_updates, 1u);  // same contact positions: cached
  Stance moved = stance;
  moved.contacts[0].position.x() += 0.01;
  checker.isFree(q, moved);
  EXPECT_EQ(checker.stats().stance_updates, 2u);
  checker.isFree(q, moved);
  EXPECT_EQ(checker.stats().stance_updates, 2u);
  EXPECT_GT(checker.stats().self_narrow, 0u);
  EXPECT_GT(checker.stats().octree_nodes, 0u);
}

TEST(CollisionChecker, CollidingDistancesDoNotAllocate) {
  // What the directed push reads on every candidate: the colliding links' distances to the
  // boxes and to a cloud, after the search's report, allocate nothing once warm (Coal's
  // distance queries included).
  test::TempDir dir;
  const Eigen::VectorXd q = balanced();
  const Environment env = corridor(dir);
  CollisionChecker checker(robot(), env);
  const Stance stance = wheelStance(q);
  Eigen::VectorXd left = q, right = q;
  left[1] += 0.1;
  right[1] -= 0.1;
  RobotData at_left(robot()), at_right(robot());
  computeKinematics(robot(), at_left, left);
  computeKinematics(robot(), at_right, right);
  CollisionReport chains;
  chains.with_pairs = false;
  std::size_t found = 0;
  auto both = [&] {
    for (const RobotData* d : {&at_left, &at_right}) {
      checker.isFree(*d, stance, &chains);
      found += checker.collidingDistances(stance, 1e-3).size();
      found += checker.collidingSelfDistances(1e-3).size();
    }
  };
  both();  // warm-up
  ASSERT_GT(found, 0u);
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  found = 0;
  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 20; ++i) both();
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(found, 0u);
}

TEST(CollisionChecker, BadInputThrows) {
  Environment env;
  CollisionChecker checker(robot(), env);
  test::expectError([&] { checker.isFree(Eigen::VectorXd::Zero(3), Stance{}); },
                    {"3 entries", "nq = " + std::to_string(robot().nq())});
  Eigen::VectorXd q = balanced();
  q[7] = std::numeric_limits<double>::quiet_NaN();
  test::expectError([&] { checker.isFree(q, Stance{}); }, {"non-finite"});
  CollisionOptions bad;
  bad.touch_tolerance = 0;
  test::expectError([&] { CollisionChecker(robot(), env, bad); }, {"touch_tolerance"});
  bad = CollisionOptions();
  bad.support_band = 0;
  test::expectError([&] { CollisionChecker(robot(), env, bad); }, {"support_band"});
  bad = CollisionOptions();
  bad.sink_tolerance = -0.001;
  test::expectError([&] { CollisionChecker(robot(), env, bad); }, {"sink_tolerance"});
  test::expectError([&] { checker.distances(balanced(), Stance{}, 0); }, {"max_distance"});
}

}  // namespace
}  // namespace nspg
