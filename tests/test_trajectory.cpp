// The segment interpolation (Appendix A) against its definition: end points reached exactly,
// zero end velocities, the velocity the derivative of the configuration (central finite
// differences on the manifold), velocity limits respected and reached by the limiting joint,
// the base's path the SE(3) geodesic (its midpoint composed with itself is the end), and
// samples projected back onto the contacts.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "nspg/core/error.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/io/trajectory_file.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/contact_projection.hpp"
#include "nspg/trajectory/cubic_segment.hpp"
#include "nspg/trajectory/trajectory.hpp"
#include "nspg/trajectory/transition_check.hpp"
#include "nspg/trajectory/transition_repair.hpp"
#include "nspg/trajectory/wheel.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

double manifoldDistance(const Robot& m, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  Eigen::VectorXd d;
  difference(m, a, b, d);
  return d.lpNorm<Eigen::Infinity>();
}

/// Talos's half_sitting and a posture 0.6 rad away on every arm joint, the base turned and
/// moved: a segment touching every kind of coordinate.
struct TalosSegment {
  const Robot& m = talos();
  Eigen::VectorXd q0 = m.referencePosture("half_sitting"), q1 = q0;
  TalosSegment() {
    for (const char* j : {"arm_left_1_joint", "arm_left_4_joint", "arm_right_2_joint",
                          "torso_1_joint", "head_2_joint"}) {
      const int k = m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex(j))];
      q1[k] += 0.3;
    }
    q1.head<3>() += Eigen::Vector3d(0.4, -0.2, -0.05);
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()));
    Eigen::Quaterniond r(q1[6], q1[3], q1[4], q1[5]);
    r = turn * r;
    q1.segment<4>(3) << r.x(), r.y(), r.z(), r.w();
  }
};

TEST(CubicSegment, EndsExactlyAtRestAndIsTheDerivativeOfItsPath) {
  TalosSegment s;
  const double T = minimumCubicDuration(s.m, s.q0, s.q1);
  ASSERT_GT(T, 0);
  const CubicSegment seg(s.m, s.q0, s.q1, T);
  Eigen::VectorXd q, v, qa, qb, fd;
  seg.configuration(0, q);
  EXPECT_EQ(q, s.q0);
  seg.configuration(T, q);
  EXPECT_EQ(q, s.q1);
  seg.configuration(T * (1 - 1e-12), q);
  EXPECT_LT(manifoldDistance(s.m, q, s.q1), 1e-9);
  seg.velocity(0, v);
  EXPECT_EQ(v.norm(), 0);
  seg.velocity(T, v);
  EXPECT_EQ(v.norm(), 0);
  const double h = 1e-6 * T;
  for (double f : {1e-3, 0.1, 0.37, 0.5, 0.81, 0.999}) {
    seg.configuration(f * T - h, qa);
    seg.configuration(f * T + h, qb);
    difference(s.m, qa, qb, fd);
    fd /= 2 * h;
    seg.configuration(f * T, q);
    seg.velocity(f * T, v);
    // v is the tangent at q0 carried along; on the base the geodesic's tangent is the same
    // in the moving frame (exp of a multiple of one twist), so it matches at every t.
    EXPECT_LT((fd - v).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + v.lpNorm<Eigen::Infinity>()))
        << "t = " << f << " T";
  }
}

TEST(CubicSegment, TheSmallestDurationKeepsEveryJointWithinItsLimitAndReachesOne) {
  TalosSegment s;
  const Eigen::VectorXd& vmax = s.m.velocityLimits();
  for (double factor : {1.0, 2.5}) {
    const double T = minimumCubicDuration(s.m, s.q0, s.q1, factor);
    const CubicSegment seg(s.m, s.q0, s.q1, T);
    double worst = 0;  // the largest |v_k| / v̄_k over the samples
    Eigen::VectorXd v;
    for (int i = 0; i <= 1000; ++i) {
      seg.velocity(T * i / 1000.0, v);
      for (int k = 6; k < s.m.nv(); ++k) {
        ASSERT_LE(std::abs(v[k]), vmax[k] * (1 + 1e-12)) << "tangent " << k;
        worst = std::max(worst, std::abs(v[k]) / vmax[k]);
      }
    }
    EXPECT_NEAR(worst, 1.0 / factor, 1e-9);  // at t = T/2 the limiting joint is at v̄ / factor
  }
  EXPECT_EQ(minimumCubicDuration(s.m, s.q0, s.q0), 0.0);
  EXPECT_THROW(minimumCubicDuration(s.m, s.q0, s.q1, 0.5), Error);
  EXPECT_THROW(CubicSegment(s.m, s.q0, s.q1, -1.0), Error);
  EXPECT_THROW(CubicSegment(s.m, s.q0, Eigen::VectorXd::Zero(3), 1.0), Error);
}

TEST(CubicSegment, TheBaseFollowsTheSE3Geodesic) {
  TalosSegment s;
  Eigen::VectorXd q1 = s.q0;
  q1.head<7>() = s.q1.head<7>();  // the base alone moves
  Eigen::VectorXd q0 = s.q0;
  q0.head<7>() << 0, 0, 0, 0, 0, 0, 1;  // from the identity
  q1.head<3>() -= s.q0.head<3>();
  const CubicSegment seg(s.m, q0, q1, 1.0);
  Eigen::VectorXd mid;
  seg.configuration(0.5, mid);  // s(½) = ½: the geodesic's midpoint M, with M·M = M1
  const Eigen::Quaterniond r(mid[6], mid[3], mid[4], mid[5]);
  const Eigen::Vector3d p = mid.head<3>();
  const Eigen::Quaterniond r1(q1[6], q1[3], q1[4], q1[5]);
  EXPECT_LT((r * r).angularDistance(r1), 1e-12);
  EXPECT_LT((r * p + p - q1.head<3>()).norm(), 1e-12);
  // not the straight line: the screw motion bends the base's path
  EXPECT_GT((p - 0.5 * q1.head<3>()).norm(), 1e-3);
}

/// Two postures of Talos on the same two feet: standing, and crouched with the torso turned.
struct Crouch {
  const Robot& m = talos();
  const Eigen::VectorXd hs = m.referencePosture("half_sitting");
  const Stance stance = solesAt(m, hs, {"left_sole_link", "right_sole_link"});
  Eigen::VectorXd standing, crouched;
  Crouch() {
    Eigen::VectorXd ref = hs;
    auto add = [&](const char* joint, double v) {
      ref[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex(joint))]] += v;
    };
    for (const char* side : {"left", "right"}) {
      const std::string leg = std::string("leg_") + side + "_";
      add((leg + "3_joint").c_str(), -0.4);  // hip pitch
      add((leg + "4_joint").c_str(), 0.8);   // knee
      add((leg + "5_joint").c_str(), -0.4);  // ankle pitch
    }
    add("torso_1_joint", 0.5);
    HierarchicalIK ik(m);
    const IKResult a = ik.solve(stance, hs, hs);
    const IKResult b = ik.solve(stance, hs, ref);
    EXPECT_TRUE(a.contacts_met && b.contacts_met);
    standing = a.q;
    crouched = b.q;
  }
};

TEST(ContactProjection, SamplesDriftAndAreProjectedBackOntoTheContacts) {
  const Crouch c;
  const Robot& m = c.m;
  const Stance& stance = c.stance;
  HierarchicalIK ik(m);
  ASSERT_GT(manifoldDistance(m, c.standing, c.crouched), 0.3);
  const CubicSegment seg(m, c.standing, c.crouched,
                         minimumCubicDuration(m, c.standing, c.crouched));
  ContactProjection projection(m);
  double drift = 0;
  Eigen::VectorXd q;
  for (int i = 1; i < 10; ++i) {
    seg.configuration(seg.duration() * i / 10.0, q);
    drift = std::max(drift, ik.evaluate(stance, q).worst_position);
    const IKResult& p = projection.project(stance, q);
    EXPECT_TRUE(p.contacts_met) << "sample " << i << ": " << p.message;
    EXPECT_LE(p.worst_position, 1e-5);
    EXPECT_LT(manifoldDistance(m, p.q, q), 0.05);  // a correction, not another posture
  }
  EXPECT_GT(drift, 1e-4);  // the interpolated joints alone do drift the feet
}

TEST(TransitionCheck, ACrouchOnTheFloorIsFeasibleAtTheResolution) {
  const Crouch c;
  Environment env;
  env.add(floorPlane());
  TransitionChecker checker(c.m, &env);
  const CubicSegment seg(c.m, c.standing, c.crouched,
                         minimumCubicDuration(c.m, c.standing, c.crouched));
  const TransitionCheck t = checker.check(seg, c.stance, c.stance);
  EXPECT_TRUE(t.feasible) << "sample " << t.first_failure << ": " << t.reason;
  EXPECT_GT(t.samples, 8);
  EXPECT_EQ(t.times.front(), 0.0);
  EXPECT_EQ(t.times.back(), seg.duration());
  EXPECT_LE(t.worst_drift, 1e-5);         // held after projection...
  EXPECT_GT(t.worst_drift_before, 1e-4);  // ...not before
  // Ground truth for the resolution: no link frame's origin moves more than 1 cm between
  // consecutive samples of the interpolation.
  RobotData d(c.m);
  Eigen::VectorXd q;
  std::vector<Eigen::Vector3d> before;
  for (std::size_t i = 0; i < t.times.size(); ++i) {
    seg.configuration(t.times[i], q);
    forwardKinematics(c.m, d, q);
    for (std::size_t l = 0; l < c.m.collision().links().size(); ++l) {
      const Eigen::Vector3d p =
          framePlacement(c.m, d, c.m.frameId(c.m.collision().links()[l])).translation();
      if (i > 0) {
        EXPECT_LE((p - before[l]).norm(), 0.01 + 1e-12);
      }
      if (before.size() <= l) before.resize(l + 1);
      before[l] = p;
    }
  }
}

TEST(TransitionCheck, ASegmentThroughABoxFailsAtItsFirstCollidingSample) {
  const Robot& m = talos();
  const Eigen::VectorXd q0 = m.referencePosture("half_sitting");
  const Stance stance = solesAt(m, q0, {"left_sole_link", "right_sole_link"});
  Eigen::VectorXd q1 = q0;  // the left arm swung forward and up
  q1[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("arm_left_1_joint"))]] -= 1.2;
  const CubicSegment seg(m, q0, q1, minimumCubicDuration(m, q0, q1));
  Eigen::VectorXd mid;
  seg.configuration(0.5 * seg.duration(), mid);
  RobotData d(m);
  forwardKinematics(m, d, mid);
  Environment env;
  env.add(floorPlane());
  env.add(box("post", framePlacement(m, d, m.frameId("gripper_left_base_link")).translation(),
              Eigen::Vector3d::Constant(0.04)));
  ASSERT_TRUE(checkPosture(m, &env, stance, stance, q0).feasible);
  ASSERT_TRUE(checkPosture(m, &env, stance, stance, q1).feasible);
  TransitionChecker checker(m, &env);
  const TransitionCheck t = checker.check(seg, stance, stance);
  EXPECT_FALSE(t.feasible);
  ASSERT_GT(t.first_failure, 0);
  EXPECT_EQ(t.first_failure, t.samples - 1);  // it stopped there
  EXPECT_LT(t.first_failure_time, seg.duration());
  EXPECT_NE(t.reason.find("post"), std::string::npos) << t.reason;
  // the sample before it was free
  EXPECT_TRUE(checkPosture(m, &env, stance, stance, t.q[t.q.size() - 2]).collision_free);
}

// A lift (§4): from both feet to the right foot alone, interpolated straight. The left foot
// leaves the floor at once while the CoM is still between the feet: infeasible on the right
// foot alone, caught at the first sample after the start; the ends are feasible on their own.
TEST(TransitionCheck, AStraightLiftFailsAndALiftOffPostureRepairsIt) {
  const Robot& m = talos();
  const Eigen::VectorXd hs = m.referencePosture("half_sitting");
  const Stance both = solesAt(m, hs, {"left_sole_link", "right_sole_link"});
  const Stance right = solesAt(m, hs, {"right_sole_link"});
  Environment env;
  env.add(floorPlane());
  NSPGParameters p = budget(5000, 1);
  const PostureResult single = PostureGenerator(m, &env, p).generate(right, hs);
  ASSERT_TRUE(single.success) << single.message;
  const PostureResult start = PostureGenerator(m, &env, p).generate(both, hs);
  ASSERT_TRUE(start.success) << start.message;
  ASSERT_FALSE(checkPosture(m, &env, right, right, start.q).statics.stable);
  const CubicSegment seg(m, start.q, single.q, minimumCubicDuration(m, start.q, single.q));
  TransitionChecker checker(m, &env);
  const TransitionCheck t = checker.check(seg, both, right);
  EXPECT_FALSE(t.feasible);
  EXPECT_EQ(t.first_failure, 1) << t.reason;
  EXPECT_NE(t.reason.find("stab"), std::string::npos) << t.reason;
  // Repaired with a lift-off posture: on both feet, stable on the right one.
  PostureGenerator generator(m, &env, p);
  TransitionRepair repair(checker, generator);
  const RepairedTransition r = repair.repair(start.q, both, single.q, right);
  EXPECT_TRUE(r.feasible) << r.reason;
  EXPECT_GE(r.inserted, 1);
  ASSERT_EQ(r.q.size(), r.stances.size());
  ASSERT_EQ(r.q.size(), r.checks.size());
  EXPECT_EQ(r.q.back(), single.q);
  for (const auto& c : r.checks) EXPECT_TRUE(c.feasible) << c.reason;
  EXPECT_EQ(r.stances[0].size(), 2);
  EXPECT_TRUE(checkPosture(m, &env, both, right, r.q[0]).feasible);  // the lift-off posture
}

TEST(TransitionCheck, BadOptionsAreRefused) {
  TransitionCheckOptions o;
  o.resolution = 0;
  EXPECT_THROW(TransitionChecker(talos(), nullptr, o), Error);
  o = {};
  o.max_contact_drift = -1;
  EXPECT_THROW(TransitionChecker(talos(), nullptr, o), Error);
}

}  // namespace
}  // namespace nspg::test

namespace nspg::test {
namespace {

/// CENTAURO at homing_balanced on its four wheels.
struct Wheels {
  const Robot& m = centauro();
  Eigen::VectorXd q = m.referencePosture("homing_balanced");
  Stance stance;
  Wheels() {
    RobotData d(m);
    forwardKinematics(m, d, q);
    for (const char* f : {"contact_1", "contact_2", "contact_3", "contact_4"}) {
      Contact c;
      c.frame = f;
      c.type = ContactType::Point;
      c.position = framePlacement(m, d, m.frameId(f)).translation();
      c.friction = 0.7;
      stance.contacts.push_back(c);
    }
  }
  Eigen::Vector3d heading(const Eigen::VectorXd& at, const WheelJoints& w) const {
    // the rolling direction a × z from the wheel link's placement: the axis is found by
    // turning the rolling joint and watching a point on the rim
    RobotData d(m);
    forwardKinematics(m, d, at);
    const int wheel_link = m.frameId("wheel_" + w.contact_frame.substr(8));
    const Eigen::Isometry3d T0 = framePlacement(m, d, wheel_link);
    Eigen::VectorXd q1 = at;
    q1[w.rolling_q] += 1e-4;
    forwardKinematics(m, d, q1);
    const Eigen::Isometry3d T1 = framePlacement(m, d, wheel_link);
    const Eigen::AngleAxisd turn(T1.linear() * T0.linear().transpose());
    const Eigen::Vector3d a = turn.axis() * (turn.angle() > 0 ? 1 : -1);
    return a.cross(Eigen::Vector3d::UnitZ()).normalized();
  }
};

TEST(Wheels, CentaurosWheelsAreReadFromTheRobot) {
  Wheels s;
  const auto wheels = findWheels(s.m, s.stance, s.q);
  ASSERT_EQ(wheels.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& w = wheels[static_cast<std::size_t>(i)];
    EXPECT_EQ(w.steering_joint, "ankle_yaw_" + std::to_string(i + 1));
    EXPECT_EQ(w.rolling_joint, "j_wheel_" + std::to_string(i + 1));
    EXPECT_NEAR(w.radius, 0.26835 - 0.14435, 1e-9);  // the URDF's offsets in ankle2_i
  }
}

TEST(Wheels, AStraightRollIsDOverRAndASideStepSteersAQuarterTurn) {
  Wheels s;
  const auto wheels = findWheels(s.m, s.stance, s.q);
  ASSERT_FALSE(wheels.empty());
  const WheelJoints& w = wheels[0];
  const Eigen::Vector3d p = s.stance.contacts[0].position;
  const Eigen::Vector3d h = s.heading(s.q, w);
  // along the heading: no steer, α = d / r
  WheelMove a = wheelMove(s.m, w, s.q, p, p + 0.3 * h);
  EXPECT_TRUE(a.feasible);
  EXPECT_NEAR(a.turn, 0, 1e-9);
  EXPECT_NEAR(a.distance, 0.3, 1e-12);
  EXPECT_NEAR(a.roll, 0.3 / w.radius, 1e-9);
  // against it: no steer, rolled backward
  a = wheelMove(s.m, w, s.q, p, p - 0.3 * h);
  EXPECT_NEAR(a.turn, 0, 1e-9);
  EXPECT_NEAR(a.roll, -0.3 / w.radius, 1e-9);
  // sideways: a quarter turn, and the steered wheel's heading is along the move
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(h);
  a = wheelMove(s.m, w, s.q, p, p + 0.2 * side);
  EXPECT_TRUE(a.feasible);
  // a quarter turn up to the steering axis's tilt from the vertical at homing_balanced
  EXPECT_NEAR(std::abs(a.turn), 3.14159265358979323846 / 2, 0.01);
  Eigen::VectorXd steered = s.q;
  steered[w.steering_q] = a.steer;
  const Eigen::Vector3d h2 = s.heading(steered, w);
  EXPECT_NEAR(std::abs(h2.dot(side)), 1.0, 1e-9);
  EXPECT_NEAR(a.roll * h2.dot(side), 0.2 / w.radius, 1e-9);  // rolls toward the target
  // no move, no steer
  a = wheelMove(s.m, w, s.q, p, p);
  EXPECT_EQ(a.turn, 0);
  EXPECT_EQ(a.roll, 0);
}

// Appendix A on CENTAURO: the four wheels' contacts 0.2 m forward and 0.1 m left. The repair
// steers each wheel along the displacement, rolls it by α = d / r on the straight line, then
// steers back to the NSPG's angle, the wheels staying where the roll left them.
TEST(TransitionRepair, ACentauroRollIsSteeredRolledThenSteeredBack) {
  Wheels s;
  // on the floor: the base raised until the wheels touch z = 0
  const double lift = -s.stance.contacts[0].position.z();
  s.q[2] += lift;
  for (auto& c : s.stance.contacts) c.position.z() += lift;
  Environment env;
  env.add(floorPlane());
  Stance moved = s.stance;
  const Eigen::Vector3d delta(0.2, 0.1, 0);
  for (auto& c : moved.contacts) c.position += delta;
  NSPGParameters p = budget(5000, 1);
  PostureGenerator generator(s.m, &env, p);
  const PostureResult to = generator.generate(moved, s.q);
  ASSERT_TRUE(to.success) << to.message;
  ASSERT_EQ(rollingContacts(s.m, s.stance, moved, s.q).size(), 4u);
  TransitionChecker checker(s.m, &env);
  TransitionRepair repair(checker, generator);
  const RepairedTransition r = repair.repair(s.q, s.stance, to.q, moved);
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_EQ(r.kinds, (std::vector<std::string>{"steer", "roll", "posture"}));
  ASSERT_EQ(r.checks.size(), 3u);
  for (const auto& c : r.checks) {
    EXPECT_TRUE(c.feasible) << c.reason;
    EXPECT_LE(c.worst_drift, 0.005);
  }
  const auto wheels = findWheels(s.m, s.stance, s.q);
  ASSERT_EQ(wheels.size(), 4u);
  RobotData d(s.m);
  for (const auto& w : wheels) {
    const Eigen::VectorXd& steered = r.q[0];
    // rolled by α = d / r (backward when the wheel is steered against the move)
    const double alpha = r.q[1][w.rolling_q] - s.q[w.rolling_q];
    EXPECT_NEAR(std::abs(alpha), delta.norm() / w.radius, 1e-9) << w.rolling_joint;
    EXPECT_EQ(r.q[1][w.steering_q], steered[w.steering_q]);  // rolled without steering
    EXPECT_EQ(r.q[2][w.rolling_q], r.q[1][w.rolling_q]);     // the wheels stay turned
    EXPECT_EQ(r.q[2][w.steering_q], to.q[w.steering_q]);     // steered back
    // the steered wheel rolls along the displacement
    const Eigen::Vector3d h = s.heading(steered, w);
    EXPECT_NEAR(std::abs(h.dot(delta.normalized())), 1.0, 1e-6) << w.contact_frame;
  }
  // the steer turns the steering joints only, the contacts staying where they were
  std::vector<bool> steering(static_cast<std::size_t>(s.m.nq()), false);
  for (const auto& w : wheels) steering[static_cast<std::size_t>(w.steering_q)] = true;
  for (int k = 0; k < s.m.nq(); ++k)
    if (!steering[static_cast<std::size_t>(k)]) {
      EXPECT_EQ(r.q[0][k], s.q[k]) << "coordinate " << k;
    }
  forwardKinematics(s.m, d, r.q[0]);
  for (std::size_t k = 0; k < 4; ++k) {
    const int f = s.m.frameId(s.stance.contacts[k].frame);
    EXPECT_LT((framePlacement(s.m, d, f).translation() - s.stance.contacts[k].position).norm(),
              1e-6);
  }
}

// A roll whose straight way sweeps a hand through a block (placed where the hand is halfway):
// the repair inserts a posture on the stance halfway along the wheels' lines, its wheels
// steered and turned as the roll has them there, and both halves check.
TEST(TransitionRepair, ARollThatSweepsAHandThroughABlockGetsAMidpoint) {
  Wheels s;
  const double lift = -s.stance.contacts[0].position.z();
  s.q[2] += lift;
  for (auto& c : s.stance.contacts) c.position.z() += lift;
  const Eigen::Vector3d delta(0.3, 0, 0);
  Stance moved = s.stance;
  for (auto& c : moved.contacts) c.position += delta;
  RobotData d(s.m);
  forwardKinematics(s.m, d, s.q);
  Environment env;
  env.add(floorPlane());
  env.add(box("block", framePlacement(s.m, d, s.m.frameId("arm1_8")).translation() + 0.5 * delta,
              Eigen::Vector3d::Constant(0.04)));
  NSPGParameters p = budget(5000, 1);
  PostureGenerator generator(s.m, &env, p);
  const PostureResult to = generator.generate(moved, s.q);
  ASSERT_TRUE(to.success) << to.message;
  ASSERT_TRUE(checkPosture(s.m, &env, s.stance, s.stance, s.q).feasible);
  TransitionChecker checker(s.m, &env);
  TransitionRepair repair(checker, generator);
  const RepairedTransition r = repair.repair(s.q, s.stance, to.q, moved);
  ASSERT_TRUE(r.feasible) << r.reason;
  ASSERT_GE(r.kinds.size(), 4u);
  EXPECT_EQ(r.kinds.front(), "steer");
  const auto mid = std::find(r.kinds.begin(), r.kinds.end(), "midpoint");
  ASSERT_NE(mid, r.kinds.end()) << "no midpoint: the straight roll did not hit the block";
  const std::size_t k = static_cast<std::size_t>(mid - r.kinds.begin());
  for (const auto& c : r.checks) EXPECT_TRUE(c.feasible) << c.reason;
  // the midpoint keeps the roll's steering, its wheels turned part of the way, and its contacts
  // on the wheels' lines
  const auto wheels = findWheels(s.m, s.stance, s.q);
  const std::size_t roll =
      static_cast<std::size_t>(std::find(r.kinds.begin(), r.kinds.end(), "roll") - r.kinds.begin());
  ASSERT_LT(k, roll);
  forwardKinematics(s.m, d, r.q[k]);
  for (const auto& w : wheels) {
    EXPECT_EQ(r.q[k][w.steering_q], r.q[0][w.steering_q]) << w.steering_joint;
    const double turned = r.q[k][w.rolling_q] - s.q[w.rolling_q];
    const double total = r.q[roll][w.rolling_q] - s.q[w.rolling_q];
    EXPECT_GT(turned / total, 0.0) << w.rolling_joint;
    EXPECT_LT(turned / total, 1.0) << w.rolling_joint;
    const Eigen::Vector3d x = framePlacement(s.m, d, s.m.frameId(w.contact_frame)).translation();
    for (const auto& c : s.stance.contacts)
      if (c.frame == w.contact_frame) {
        const Eigen::Vector3d along = x - c.position;
        EXPECT_LT((along - along.dot(delta.normalized()) * delta.normalized()).norm(), 1e-3)
            << w.contact_frame;  // on its line
      }
  }
}

// A placement over a 4 cm bar on the floor between Talos's feet: the straight segment from
// single support sweeps the left foot through the bar; the repair raises it above the bar
// (two swing postures), and every segment then checks.
TEST(TransitionRepair, AFootSwungOverABarIsRepairedWithRaisedPostures) {
  const Robot& m = talos();
  const Eigen::VectorXd hs = m.referencePosture("half_sitting");
  const Stance both = solesAt(m, hs, {"left_sole_link", "right_sole_link"});
  Stance single = solesAt(m, hs, {"right_sole_link"});
  Stance placed = both;
  placed.contacts[0].position.x() += 0.3;  // the left foot 0.3 m forward
  Environment env;
  env.add(floorPlane());
  env.add(box(
      "bar",
      Eigen::Vector3d(both.contacts[0].position.x() + 0.15, both.contacts[0].position.y(), 0.02),
      Eigen::Vector3d(0.04, 0.3, 0.04)));
  NSPGParameters p = budget(5000, 1);
  PostureGenerator generator(m, &env, p);
  const PostureResult a = generator.generate(single, hs);
  ASSERT_TRUE(a.success) << a.message;
  const PostureResult b = generator.generate(placed, a.q, &single);
  ASSERT_TRUE(b.success) << b.message;
  TransitionChecker checker(m, &env);
  const CubicSegment straight(m, a.q, b.q, minimumCubicDuration(m, a.q, b.q));
  const TransitionCheck c = checker.check(straight, single, placed);
  ASSERT_FALSE(c.feasible);
  EXPECT_NE(c.reason.find("bar"), std::string::npos) << c.reason;
  TransitionRepair repair(checker, generator);
  const RepairedTransition r = repair.repair(a.q, single, b.q, placed);
  ASSERT_TRUE(r.feasible) << r.reason;
  EXPECT_EQ(std::count(r.kinds.begin(), r.kinds.end(), "swing"), 2);
  EXPECT_EQ(r.q.back(), b.q);
  for (const auto& k : r.checks) EXPECT_TRUE(k.feasible) << k.reason;
  // the swing postures hold the foot above the bar's top, on the right foot alone
  RobotData d(m);
  for (std::size_t k = 0; k + 1 < r.q.size(); ++k) {
    if (r.kinds[k] != "swing") continue;
    forwardKinematics(m, d, r.q[k]);
    EXPECT_GT(framePlacement(m, d, m.frameId("left_sole_link")).translation().z(), 0.04);
    EXPECT_TRUE(checkPosture(m, &env, single, single, r.q[k]).feasible);
  }
}

}  // namespace
}  // namespace nspg::test

namespace nspg::test {
namespace {

TEST(Trajectory, PosturesAreReachedOnTimeAndSampledAtTheRate) {
  TalosSegment s;
  const Eigen::VectorXd q2 = s.q0;  // and back
  TrajectoryOptions o;
  o.rate = 100;
  o.base_linear_velocity = o.base_angular_velocity = 1e9;  // the joints' limits alone
  const Trajectory t = interpolatePostures(s.m, {s.q0, s.q1, q2}, o);
  ASSERT_EQ(t.posture_times.size(), 3u);
  EXPECT_EQ(t.posture_times[0], 0.0);
  const double T1 = minimumCubicDuration(s.m, s.q0, s.q1);
  EXPECT_NEAR(t.posture_times[1], T1, 1e-12);
  EXPECT_NEAR(t.posture_times[2], 2 * T1, 1e-12);  // the same distance back
  ASSERT_EQ(t.times.size(), t.q.size());
  for (std::size_t i = 1; i < t.times.size(); ++i) {
    EXPECT_GT(t.times[i], t.times[i - 1]);
    EXPECT_LE(t.times[i] - t.times[i - 1], 0.01 + 1e-12);
  }
  // each posture is a sample, exactly
  for (std::size_t p = 0; p < 3; ++p) {
    const auto it = std::find(t.times.begin(), t.times.end(), t.posture_times[p]);
    ASSERT_NE(it, t.times.end());
    const Eigen::VectorXd& want = p == 1 ? s.q1 : s.q0;
    EXPECT_EQ(t.q[static_cast<std::size_t>(it - t.times.begin())], want);
  }
  o.rate = 0;
  EXPECT_THROW(interpolatePostures(s.m, {s.q0, s.q1}, o), Error);
}

TEST(Trajectory, CsvNamesEveryCoordinateAndRoundTrips) {
  const Robot& m = centauro();
  const auto names = configurationNames(m);
  ASSERT_EQ(static_cast<int>(names.size()), m.nq());
  EXPECT_EQ(names[0], "base_x");
  EXPECT_EQ(names[6], "base_qw");
  for (std::size_t j = 1; j < m.jointNames().size(); ++j) {
    const std::string& n = m.jointNames()[j];
    EXPECT_TRUE(std::find(names.begin(), names.end(), n) != names.end() ||
                std::find(names.begin(), names.end(), n + "_cos") != names.end())
        << n;
  }
  const Eigen::VectorXd q0 = m.referencePosture("homing_balanced");
  Eigen::VectorXd q1 = q0;
  q1[0] += 0.2;  // the base alone: its speed limit sets the duration, 1.5 · 0.2 m / 0.5 m/s
  const Trajectory t = interpolatePostures(m, {q0, q1});
  EXPECT_NEAR(t.posture_times[1], 0.6, 1e-9);
  EXPECT_EQ(t.times.size(), 61u);
  const std::string csv = trajectoryCsv(m, t);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t,base_x,base_y,base_z,base_qx", 0), 0u);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_EQ(std::stod(cell), t.times[rows]);
    for (int k = 0; k < m.nq(); ++k) {
      ASSERT_TRUE(std::getline(cells, cell, ','));
      EXPECT_EQ(std::stod(cell), t.q[rows][k]);  // shortest round-trip form: exact
    }
    ++rows;
  }
  EXPECT_EQ(rows, t.times.size());
}

}  // namespace
}  // namespace nspg::test
