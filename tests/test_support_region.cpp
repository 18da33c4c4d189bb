// The support regions of point clouds (docs/collision.md): a biped and CENTAURO on a synthetic
// noisy scanned floor are free at default parameters, while what reaches into the scene
// outside the regions still collides (a wheel sunk into the floor, an ankle against a wall
// beside the wheel, a knee on a step edge); upright wheels (Contact::upright) stood up by the
// IK, and a tilted wheel dipping into its floor caught.

#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "collision/collision_detail.hpp"
#include "collision/collision_model_impl.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using Vec3 = Eigen::Vector3d;

const Robot& centauro() { return test::centauro(); }

/// The four wheel point contacts under homing_balanced's contact frames, at z = -depth.
Stance floorStance(double depth, bool upright) {
  const auto& m = centauro();
  Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  q0[2] = 0.780628;
  Stance s = test::wheelContacts(m, q0);
  for (auto& c : s.contacts) {
    c.position.z() = -depth;
    c.upright = upright;
  }
  return s;
}

/// homing_balanced stood on a floor at z = 0. homing_balanced itself is not level (with the
/// base at 0.780628 m its front contact frames are 4.8 and 5.6 mm below z = 0, its rear ones
/// 11.6 mm): the IK puts every wheel upright (its lowest point at its contact frame) with its
/// contact `depth` under the floor.
Eigen::VectorXd onTheFloor(double depth) {
  const auto& m = centauro();
  Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  q0[2] = 0.780628;
  HierarchicalIK ik(m);
  const IKResult& r = ik.solve(floorStance(depth, true), q0, q0);
  if (!r.contacts_met) throw std::runtime_error("onTheFloor: " + r.message);
  return r.q;
}

/// The wheels 1 mm into the floor: colliding with it without their contacts, well within the
/// sink tolerance (1 cm) with them.
Eigen::VectorXd balanced() {
  static const Eigen::VectorXd q = onTheFloor(0.001);
  return q;
}

Eigen::Isometry3d framePose(const Robot& m, const Eigen::VectorXd& q, const std::string& frame) {
  RobotData d(m);
  forwardKinematics(m, d, q);
  return framePlacement(m, d, m.frameId(frame));
}

/// The four wheel point contacts at their frames' positions, at height z.
Stance wheelStance(const Eigen::VectorXd& q, double z = 0, bool upright = false) {
  Stance s;
  for (int i = 1; i <= 4; ++i) {
    Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = framePose(centauro(), q, c.frame).translation();
    c.position.z() = z;
    c.friction = 0.7;
    c.upright = upright;
    s.contacts.push_back(c);
  }
  return s;
}

/// A scanned surface: `n` random samples of the rectangle [x0, x1] × [y0, y1] of the plane
/// z = 0 in frame T, each moved along the plane's normal by Gaussian noise of `sigma`.
std::string scannedPlane(const Eigen::Isometry3d& T, double x0, double x1, double y0, double y1,
                         int n, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::normal_distribution<double> noise(0, sigma);
  std::ostringstream out;
  for (int k = 0; k < n; ++k) {
    const double x = ux(rng), y = uy(rng);
    const double z = noise(rng);
    out << (T * Vec3(x, y, z)).transpose() << "\n";
  }
  return out.str();
}

/// A floor at height z under the box [x0, x1] × [y0, y1]: about 4 samples per 2 cm cell,
/// 3 mm of noise.
std::string scannedFloor(double z, double x0, double x1, double y0, double y1, unsigned seed = 1) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation().z() = z;
  const int n = static_cast<int>((x1 - x0) * (y1 - y0) / 0.0001);
  return scannedPlane(T, x0, x1, y0, y1, n, 0.003, seed);
}

/// A wall y = y0 over [x0, x1] × [z0, z1]: about 4 samples per 2 cm cell, 3 mm of noise.
std::string scannedWall(double y0, double x0, double x1, double z0, double z1, unsigned seed = 2) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // plane coordinates (x, z, -y)
  T.translation().y() = y0;
  const int n = static_cast<int>((x1 - x0) * (z1 - z0) / 0.0001);
  return scannedPlane(T, x0, x1, -z1, -z0, n, 0.003, seed);
}

/// A step face x = x0 over [y0, y1] × [z0, z1].
std::string scannedFace(double x0, double y0, double y1, double z0, double z1, unsigned seed = 3) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // plane coordinates (y, z, x)
  T.translation().x() = x0;
  const int n = static_cast<int>((y1 - y0) * (z1 - z0) / 0.0001);
  return scannedPlane(T, y0, y1, z0, z1, n, 0.003, seed);
}

Obstacle cloud(const test::TempDir& dir, const std::string& name, const std::string& points) {
  Obstacle o;
  o.name = name;
  o.type = ObstacleType::PointCloud;
  o.file = dir.write(name + ".xyz", points);
  o.resolution = 0.02;
  return withPointCloud(o);
}

std::string describe(const CollisionReport& r) {
  std::string s;
  for (const auto& p : r.pairs) s += " (" + p.first + ", " + p.second + ")";
  return s.empty() ? " none" : s;
}

std::set<std::string> linksHitting(const CollisionReport& r, const std::string& obstacle) {
  std::set<std::string> out;
  for (const auto& p : r.pairs)
    if (!p.self && p.second == obstacle) out.insert(p.first);
  return out;
}

/// World vertices of a link's convex hulls at q.
std::vector<Vec3> hullVertices(const Robot& m, const Eigen::VectorXd& q, const std::string& link) {
  const auto& r = CollisionModelAccess::impl(m.collision());
  RobotData d(m);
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

Vec3 hullMin(const std::vector<Vec3>& v) {
  Vec3 m = Vec3::Constant(1e9);
  for (const auto& p : v) m = m.cwiseMin(p);
  return m;
}
Vec3 hullMax(const std::vector<Vec3>& v) {
  Vec3 m = Vec3::Constant(-1e9);
  for (const auto& p : v) m = m.cwiseMax(p);
  return m;
}

/// The lowest z of a link's geometries at q (its cylinders exactly, its hulls by their
/// vertices).
double lowestZ(const Robot& m, const Eigen::VectorXd& q, const std::string& link) {
  const auto& r = CollisionModelAccess::impl(m.collision());
  RobotData d(m);
  pinocchio::GeometryData gd(r.geom);
  updateGeometryPlacements(r, pinocchioData(d), gd, q);
  double low = 1e9;
  for (std::size_t g = 0; g < r.geom.ngeoms; ++g) {
    if (r.collision_links[static_cast<std::size_t>(r.geom_link[g])] != link) continue;
    const auto& T = gd.oMg[g];
    const auto* cy = dynamic_cast<const coal::Cylinder*>(r.geom.geometryObjects[g].geometry.get());
    if (cy) {
      const double az = T.rotation()(2, 2);
      low = std::min(low, T.translation().z() - cy->radius * std::sqrt(std::max(0.0, 1 - az * az)) -
                              cy->halfLength * std::abs(az));
    }
  }
  for (const auto& v : hullVertices(m, q, link)) low = std::min(low, v.z());
  return low;
}

/// Talos's feet as surface contacts where half_sitting puts them.
Stance talosFeet(const Eigen::VectorXd& q) {
  Stance s;
  for (const char* f : {"left_sole_link", "right_sole_link"}) {
    const Eigen::Isometry3d T = framePose(test::talos(), q, f);
    Contact c;
    c.frame = f;
    c.type = ContactType::Surface;
    c.half_size = {0.1, 0.05};
    c.friction = 0.8;
    c.position = T.translation();
    c.orientation = Eigen::Quaterniond(T.linear());
    s.contacts.push_back(c);
  }
  return s;
}

TEST(SupportRegion, ABipedOnANoisyScannedFloorIsFreeAtDefaultParameters) {
  const auto& talos = test::talos();
  const Eigen::VectorXd q = talos.referencePosture("half_sitting");
  const Stance feet = talosFeet(q);
  const double z = feet.contacts[0].position.z();
  const Vec3 mid = 0.5 * (feet.contacts[0].position + feet.contacts[1].position);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    test::TempDir dir;
    Environment env;
    env.add(
        cloud(dir, "scan",
              scannedFloor(z, mid.x() - 0.6, mid.x() + 0.6, mid.y() - 0.5, mid.y() + 0.5, seed)));
    CollisionChecker checker(talos, env);  // default options: ε_touch = 1 cm
    CollisionReport report;
    EXPECT_TRUE(checker.isFree(q, feet, &report)) << "seed " << seed << describe(report);
    // Without the stance the feet are in the floor.
    EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
    EXPECT_EQ(linksHitting(report, "scan").count("leg_left_6_link"), 1u) << describe(report);
  }
}

// A swing foot beside the stance foot is checked like any link: the stance foot's support
// region is its footprint grown by the band, not a disc about its contact that reaches under the
// other foot. Talos's right foot brought in beside the left (soles 16 cm apart, 6 cm between
// their edges), then held 3 mm above a scanned floor (inside the cells) and 5 cm above it.
TEST(SupportRegion, ASwingFootBesideTheStanceFootIsNotExempt) {
  const auto& talos = test::talos();
  const Eigen::VectorXd q0 = talos.referencePosture("half_sitting");
  const Stance feet = talosFeet(q0);
  const Contact& left = feet.contacts[0];
  const double z = left.position.z();
  HierarchicalIK ik(talos);
  for (const double lift : {0.003, 0.05}) {
    Stance moved = feet;
    moved.contacts[1].position = left.position + Vec3(0, -0.16, lift);
    moved.contacts[1].orientation = left.orientation;
    const IKResult& r = ik.solve(moved, q0, q0);
    ASSERT_TRUE(r.contacts_met) << r.message;
    const Eigen::VectorXd q = r.q;
    const Vec3 mid = 0.5 * (left.position + moved.contacts[1].position);
    test::TempDir dir;
    Environment env;
    env.add(cloud(dir, "scan",
                  scannedFloor(z, mid.x() - 0.5, mid.x() + 0.5, mid.y() - 0.4, mid.y() + 0.4)));
    CollisionChecker checker(talos, env);
    CollisionReport report;
    const Stance stance{{left}};  // the single stance: the right foot swings
    const bool free = checker.isFree(q, stance, &report);
    if (lift < 0.01) {
      EXPECT_FALSE(free);
      EXPECT_EQ(linksHitting(report, "scan").count("leg_right_6_link"), 1u) << describe(report);
      EXPECT_EQ(linksHitting(report, "scan").count("leg_left_6_link"), 0u) << describe(report);
    } else {
      EXPECT_TRUE(free) << describe(report);
    }
  }
}

TEST(SupportRegion, CentauroOnANoisyScannedFloorIsFreeAtDefaultParameters) {
  const Eigen::VectorXd q = balanced();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    test::TempDir dir;
    Environment env;
    env.add(cloud(dir, "scan", scannedFloor(0, -1, 1, -0.7, 0.7, seed)));
    CollisionChecker checker(centauro(), env);
    CollisionReport report;
    EXPECT_TRUE(checker.isFree(q, wheelStance(q), &report)) << "seed " << seed << describe(report);
    EXPECT_TRUE(checker.isFree(q, wheelStance(q, 0, true), &report)) << describe(report);
    EXPECT_FALSE(checker.isFree(q, Stance{}, &report));
    EXPECT_EQ(linksHitting(report, "scan"),
              (std::set<std::string>{"wheel_1", "wheel_2", "wheel_3", "wheel_4"}))
        << describe(report);
  }
}

TEST(SupportRegion, AWheelSunkIntoTheScannedFloorCollides) {
  test::TempDir dir;
  Environment env;
  env.add(cloud(dir, "scan", scannedFloor(0, -1, 1, -0.7, 0.7)));
  Environment flat;
  flat.add(test::floorPlane());  // a floor half-space instead: the same verdicts
  CollisionChecker checker(centauro(), env), on_flat(centauro(), flat);
  const Stance stance = wheelStance(balanced());  // the contacts on the floor
  const std::set<std::string> wheels{"wheel_1", "wheel_2", "wheel_3", "wheel_4"};
  CollisionReport report;
  // The wheels upright, their rims `depth` below the contacts' plane (the floor): within the
  // sink tolerance (1 cm) at 1 and 8 mm, beyond it at 12 mm and 3 cm.
  for (const double depth : {0.001, 0.008, 0.012, 0.03}) {
    const Eigen::VectorXd q = onTheFloor(depth);
    for (int i = 1; i <= 4; ++i)
      ASSERT_NEAR(lowestZ(centauro(), q, "wheel_" + std::to_string(i)), -depth, 1e-5);
    if (depth < 0.01) {
      EXPECT_TRUE(checker.isFree(q, stance, &report)) << depth << describe(report);
      EXPECT_TRUE(on_flat.isFree(q, stance, &report)) << depth << describe(report);
    } else {
      EXPECT_FALSE(checker.isFree(q, stance, &report)) << depth;
      EXPECT_EQ(linksHitting(report, "scan"), wheels) << depth << describe(report);
      EXPECT_FALSE(checker.isFree(q, stance)) << depth;
      EXPECT_FALSE(on_flat.isFree(q, stance, &report)) << depth;
      EXPECT_EQ(linksHitting(report, "floor"), wheels) << depth << describe(report);
    }
  }
}

TEST(SupportRegion, AnAnkleAgainstAScannedWallBesideTheWheelCollides) {
  const Eigen::VectorXd q = balanced();
  const Vec3 c1 = framePose(centauro(), q, "contact_1").translation();
  const Vec3 ankle = hullMax(hullVertices(centauro(), q, "ankle2_1"));
  // Floor and wall in one scan, the wall 1 cm into the ankle's side (y), then 5 cm clear of
  // everything on that side.
  double clear = -1e9;
  for (const auto& l : centauro().collision().links()) {
    const auto v = hullVertices(centauro(), q, l);
    if (!v.empty() && hullMin(v).z() < 0.5 && std::abs(hullMin(v).x() - c1.x()) < 0.3)
      clear = std::max(clear, hullMax(v).y());
  }
  for (const double y : {ankle.y() - 0.01, clear + 0.05}) {
    test::TempDir dir;
    Environment env;
    env.add(cloud(dir, "scan",
                  scannedFloor(0, c1.x() - 0.4, c1.x() + 0.4, c1.y() - 0.4, y) +
                      scannedWall(y, c1.x() - 0.4, c1.x() + 0.4, 0, 0.5)));
    CollisionChecker checker(centauro(), env);
    CollisionReport report;
    const bool free = checker.isFree(q, wheelStance(q), &report);
    if (y < clear) {
      EXPECT_FALSE(free);
      EXPECT_EQ(linksHitting(report, "scan").count("ankle2_1"), 1u) << describe(report);
    } else {
      EXPECT_TRUE(free) << describe(report);
    }
  }
}

TEST(SupportRegion, AKneeOnAScannedStepEdgeCollides) {
  const Eigen::VectorXd q = balanced();
  const Vec3 c1 = framePose(centauro(), q, "contact_1").translation();
  const auto knee = hullVertices(centauro(), q, "knee_1");
  const Vec3 lo = hullMin(knee), hi = hullMax(knee);
  // A step in front of the robot, its edge 2 cm under the knee's front; then 5 cm ahead of it.
  const double top = 0.5 * (lo.z() + hi.z());
  for (const double edge : {hi.x() - 0.02, hi.x() + 0.05}) {
    test::TempDir dir;
    Environment env;
    env.add(cloud(dir, "scan",
                  scannedFloor(0, c1.x() - 0.4, edge, c1.y() - 0.4, c1.y() + 0.4) +
                      scannedFace(edge, c1.y() - 0.4, c1.y() + 0.4, 0, top) +
                      scannedFloor(top, edge, edge + 0.4, c1.y() - 0.4, c1.y() + 0.4)));
    CollisionChecker checker(centauro(), env);
    CollisionReport report;
    const bool free = checker.isFree(q, wheelStance(q), &report);
    if (edge < hi.x()) {
      EXPECT_FALSE(free);
      EXPECT_EQ(linksHitting(report, "scan").count("knee_1"), 1u) << describe(report);
    } else {
      EXPECT_TRUE(free) << describe(report);
    }
  }
}

TEST(SupportRegion, ATiltedWheelDippingIntoItsFloorCollidesAndUprightStandsItUp) {
  const auto& m = centauro();
  const Eigen::VectorXd q0 = onTheFloor(0);
  const Stance s = floorStance(0, false);  // point contacts on the floor, met by q0
  ASSERT_TRUE(HierarchicalIK(m).evaluate(s, q0).contacts_met);
  // wheel_1 pitched 0.5 rad about its ankle's pitch axis (the wheel's rolling axis), its
  // contact point kept: a surface contact at contact_1 holds the tilted frame while the IK
  // moves the leg. The point contact is still met, but the rim's lowest point, under the
  // wheel's centre, is r (1 - cos 0.5) = 15 mm below the floor.
  const int pitch = m.jointIdxQ()[m.jointIndex("ankle_pitch_1")];
  Eigen::VectorXd qp = q0;
  qp[pitch] += 1e-6;
  const Eigen::Matrix3d R0 = framePose(m, q0, "contact_1").linear();
  const Eigen::AngleAxisd step(framePose(m, qp, "contact_1").linear() * R0.transpose());
  const Eigen::Vector3d axis = step.axis() * (step.angle() > 0 ? 1.0 : -1.0);
  Stance hold = s;
  Contact& c1 = hold.contacts[0];
  c1.type = ContactType::Surface;
  c1.half_size = {0.01, 0.01};
  c1.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, axis).toRotationMatrix() * R0);
  HierarchicalIK ik(m);
  const Eigen::VectorXd tilted = ik.solve(hold, q0, q0).q;
  ASSERT_TRUE(ik.evaluate(hold, tilted).contacts_met);
  ASSERT_TRUE(ik.evaluate(s, tilted).contacts_met);
  const double tilt = std::acos(std::min(framePose(m, tilted, "contact_1").linear()(2, 2), 1.0));
  EXPECT_NEAR(tilt, 0.5, 0.05);
  EXPECT_LT(lowestZ(m, tilted, "wheel_1"), -0.013);
  test::TempDir dir;
  Environment flat, scan;
  flat.add(test::floorPlane());
  scan.add(cloud(dir, "scan", scannedFloor(0, -1, 1, -0.7, 0.7)));
  CollisionChecker on_flat(m, flat), on_scan(m, scan);
  CollisionReport report;
  // The point contact is met, but the wheel's rim dips below the floor (> 1 cm).
  EXPECT_FALSE(on_flat.isFree(tilted, s, &report));
  EXPECT_EQ(linksHitting(report, "floor"), (std::set<std::string>{"wheel_1"})) << describe(report);
  EXPECT_FALSE(on_scan.isFree(tilted, s, &report));
  EXPECT_EQ(linksHitting(report, "scan"), (std::set<std::string>{"wheel_1"})) << describe(report);
  // Upright: the IK, from the tilted posture (seed and reference), stands the wheel up, and
  // it is free.
  Stance up = s;
  for (auto& c : up.contacts) c.upright = true;
  ASSERT_FALSE(ik.evaluate(up, tilted).contacts_met);
  const IKResult& r = ik.solve(up, tilted, tilted);
  EXPECT_TRUE(r.contacts_met) << r.message;
  EXPECT_LT(std::acos(std::min(framePose(m, r.q, "contact_1").linear()(2, 2), 1.0)), 1e-4);
  EXPECT_GT(lowestZ(m, r.q, "wheel_1"), -1e-4);
  EXPECT_TRUE(on_flat.isFree(r.q, up, &report)) << describe(report);
  EXPECT_TRUE(on_scan.isFree(r.q, up, &report)) << describe(report);
  EXPECT_TRUE(on_flat.isFree(r.q, s, &report)) << describe(report);
}

}  // namespace
}  // namespace nspg
