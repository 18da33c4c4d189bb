// The support regions of point clouds (docs/collision.md): a biped and CENTAURO on a synthetic
// noisy scanned floor are free at default parameters, while what reaches into the scene
// outside the regions still collides (a wheel sunk into the floor, an ankle against a wall
// beside the wheel, a knee on a step edge); upright wheels (Contact::upright) stood up by the
// IK, and a tilted wheel dipping into its floor caught.

#include <coal/shape/convex.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <set>
#include <sstream>

#include "nspg/collision/collision_checker.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/kinematics.hpp"
#include "robot/collision_detail.hpp"
#include "robot/robot_model_impl.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using Vec3 = Eigen::Vector3d;

const RobotModel& centauro() { return test::centauro(); }

/// homing_balanced with the base raised so that the wheels rest on a floor at z = 0.
Eigen::VectorXd balanced() {
  Eigen::VectorXd q = centauro().referencePosture("homing_balanced");
  q[2] = 0.780628;
  return q;
}

Eigen::Isometry3d framePose(const RobotModel& m, const Eigen::VectorXd& q,
                            const std::string& frame) {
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
  return o;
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
std::vector<Vec3> hullVertices(const RobotModel& m, const Eigen::VectorXd& q,
                               const std::string& link) {
  const auto& r = m.impl();
  RobotData d(m);
  updateGeometryPlacements(r, d.impl(), q);
  std::vector<Vec3> out;
  for (std::size_t g = 0; g < r.geom.ngeoms; ++g) {
    if (r.collision_links[static_cast<std::size_t>(r.geom_link[g])] != link) continue;
    const auto* c = dynamic_cast<const coal::ConvexBase*>(r.geom.geometryObjects[g].geometry.get());
    if (!c) continue;
    for (unsigned i = 0; i < c->num_points; ++i)
      out.push_back(d.impl().geom_data.oMg[g].act((*c->points)[i]));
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

TEST(SupportRegion, Probe) {
  const Eigen::VectorXd q = balanced();
  for (const char* l : {"wheel_1", "ankle2_1", "ankle1_1", "knee_1", "hip2_1"}) {
    const auto v = hullVertices(centauro(), q, l);
    if (v.empty()) continue;
    std::cout << l << " min " << hullMin(v).transpose() << " max " << hullMax(v).transpose()
              << "\n";
  }
  std::cout << "contact_1 " << framePose(centauro(), q, "contact_1").translation().transpose()
            << "\n";
  const auto& t = test::talos();
  const Eigen::VectorXd qt = t.referencePosture("half_sitting");
  const Eigen::Isometry3d sole = framePose(t, qt, "left_sole_link");
  std::cout << "talos sole " << sole.translation().transpose() << "\n";
  for (const auto& l : t.collisionLinks()) {
    const auto v = hullVertices(t, qt, l);
    if (v.empty()) continue;
    const Vec3 lo = hullMin(v), hi = hullMax(v);
    if (lo.z() - sole.translation().z() < 0.3 && lo.y() > 0)
      std::cout << l << " min " << lo.transpose() << " max " << hi.transpose() << "\n";
  }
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
  CollisionChecker checker(centauro(), env);
  const Eigen::VectorXd q = balanced();
  const Stance stance = wheelStance(q);  // the contacts on the floor
  CollisionReport report;
  // 3 mm down: within the sink tolerance; 3 cm down: every wheel is in the floor.
  Eigen::VectorXd q_low = q;
  q_low[2] -= 0.003;
  EXPECT_TRUE(checker.isFree(q_low, stance, &report)) << describe(report);
  q_low[2] = q[2] - 0.03;
  EXPECT_FALSE(checker.isFree(q_low, stance, &report));
  EXPECT_EQ(linksHitting(report, "scan"),
            (std::set<std::string>{"wheel_1", "wheel_2", "wheel_3", "wheel_4"}))
      << describe(report);
  EXPECT_FALSE(checker.isFree(q_low, stance));
  // A floor half-space instead: the same.
  Environment flat;
  flat.add(test::floorPlane());
  CollisionChecker on_flat(centauro(), flat);
  EXPECT_FALSE(on_flat.isFree(q_low, stance, &report));
  EXPECT_EQ(linksHitting(report, "floor").size(), 4u) << describe(report);
  q_low[2] = q[2] - 0.003;
  EXPECT_TRUE(on_flat.isFree(q_low, stance, &report)) << describe(report);
}

TEST(SupportRegion, AnAnkleAgainstAScannedWallBesideTheWheelCollides) {
  const Eigen::VectorXd q = balanced();
  const Vec3 c1 = framePose(centauro(), q, "contact_1").translation();
  const Vec3 ankle = hullMax(hullVertices(centauro(), q, "ankle2_1"));
  // Floor and wall in one scan, the wall 1 cm into the ankle's side (y), then 5 cm clear of
  // everything on that side.
  double clear = -1e9;
  for (const auto& l : centauro().collisionLinks()) {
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
  const Eigen::VectorXd q0 = balanced();
  Stance s = wheelStance(q0);
  Eigen::VectorXd seed = q0;
  seed[m.jointIdxQ()[m.jointIndex("ankle_pitch_1")]] += 0.35;
  HierarchicalIK ik(m);
  const Eigen::VectorXd tilted = ik.solve(s, seed, seed).q;
  ASSERT_TRUE(ik.evaluate(s, tilted).contacts_met);
  test::TempDir dir;
  Environment flat, scan;
  flat.add(test::floorPlane());
  scan.add(cloud(dir, "scan", scannedFloor(0, -1, 1, -0.7, 0.7)));
  CollisionChecker on_flat(m, flat), on_scan(m, scan);
  CollisionReport report;
  // The point contact is met, but the wheel's rim dips below the floor (> 5 mm).
  EXPECT_FALSE(on_flat.isFree(tilted, s, &report));
  EXPECT_EQ(linksHitting(report, "floor"), (std::set<std::string>{"wheel_1"})) << describe(report);
  EXPECT_FALSE(on_scan.isFree(tilted, s, &report));
  EXPECT_EQ(linksHitting(report, "scan"), (std::set<std::string>{"wheel_1"})) << describe(report);
  // Upright: the IK stands it up, and it is free.
  for (auto& c : s.contacts) c.upright = true;
  const IKResult& r = ik.solve(s, seed, seed);
  EXPECT_TRUE(r.contacts_met) << r.message;
  EXPECT_TRUE(on_flat.isFree(r.q, s, &report)) << describe(report);
  EXPECT_TRUE(on_scan.isFree(r.q, s, &report)) << describe(report);
}

}  // namespace
}  // namespace nspg
