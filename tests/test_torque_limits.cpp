// Joint torques of a static posture, τ = g(q) − Σ J_cᵀ w_c, and the URDF's effort limits as
// rows of the statics QP (StaticsOptions::torque_limits): an analytic crouch of the walker,
// a cross-check against Pinocchio's RNEA with external forces, the reason naming the joint,
// no allocation on repeated solves, and `nspg check` reporting the worst ratio.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <sstream>
#include <string>

#include "nspg/generator/posture_check.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "nspg/stance/bound_stance.hpp"
#include "nspg/statics/centroidal_statics.hpp"
#include "nspg/statics/joint_torques.hpp"
#include "test_support.hpp"

#include "alloc_counter.hpp"

namespace nspg {
namespace {

using test::TempDir;

const Robot& walker() {
  static const Robot m(test::walkerSource());
  return m;
}

/// The walker with its legs bent by θ: hip −θ, knee 2θ, so each foot stays under its hip
/// (thigh and shin of 0.3 m), the body level, the feet's soles at z = 0.
Eigen::VectorXd crouch(const Robot& r, double theta) {
  Eigen::VectorXd q = r.neutralConfiguration();
  for (const char* side : {"l", "r"}) {
    q[r.jointIdxQ()[static_cast<std::size_t>(r.jointIndex(std::string(side) + "_hip"))]] = -theta;
    q[r.jointIdxQ()[static_cast<std::size_t>(r.jointIndex(std::string(side) + "_knee"))]] =
        2 * theta;
  }
  q[2] = 0.1 + 0.6 * std::cos(theta);  // hip 0.1 m under the body's origin
  return q;
}

Contact foot(const std::string& frame, const Eigen::Vector3d& p) {
  Contact c;
  c.frame = frame;
  c.type = ContactType::Surface;
  c.position = p;
  c.friction = 0.8;
  c.half_size = Eigen::Vector2d(0.06, 0.03);
  return c;
}

/// Both feet as surface contacts where they are at q (level ground).
Stance feetAt(const Robot& r, RobotData& d, const Eigen::VectorXd& q) {
  computeFrameJacobians(r, d, q);
  Stance s;
  for (const char* f : {"l_foot", "r_foot"})
    s.contacts.push_back(foot(f, framePlacement(r, d, r.frameId(f)).translation()));
  return s;
}

double tauOf(const Robot& r, const StaticsResult& res, const std::string& joint) {
  return res.tau[r.jointIdxV()[static_cast<std::size_t>(r.jointIndex(joint))]];
}

TEST(JointTorques, EffortLimitsFromTheUrdfBaseUnlimited) {
  const Robot& r = walker();
  const JointTorques t(r);
  ASSERT_EQ(t.effortLimits().size(), r.nv());
  for (int k = 0; k < 6; ++k) EXPECT_TRUE(std::isinf(t.effortLimits()[k]));
  auto limit = [&](const char* j) {
    return t.effortLimits()[r.jointIdxV()[static_cast<std::size_t>(r.jointIndex(j))]];
  };
  EXPECT_EQ(limit("l_knee"), 50.0);
  EXPECT_EQ(limit("shoulder"), 20.0);
  EXPECT_EQ(limit("wheel_joint"), 5.0);
  EXPECT_EQ(static_cast<int>(t.limitedIndices().size()), r.nv() - 6);
  // 0 or infinite: unlimited.
  JointTorques u(r);
  Eigen::VectorXd l = u.effortLimits();
  l[r.jointIdxV()[static_cast<std::size_t>(r.jointIndex("shoulder"))]] = 0.0;
  l[r.jointIdxV()[static_cast<std::size_t>(r.jointIndex("wheel_joint"))]] =
      std::numeric_limits<double>::infinity();
  u.setEffortLimits(l);
  EXPECT_EQ(static_cast<int>(u.limitedIndices().size()), r.nv() - 8);
  test::expectError([&] { u.setEffortLimits(Eigen::VectorXd::Ones(3)); }, {"expected", "nv"});
}

TEST(JointTorques, CrouchAsksMoreKneeTorqueThanStanding) {
  const Robot& r = walker();
  RobotData d(r);
  CentroidalStatics cs(r.mass());
  double knee_ratio[2] = {0, 0};
  const double thetas[2] = {0.1, 0.8};
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd q = crouch(r, thetas[k]);
    const Stance s = feetAt(r, d, q);
    const Eigen::Vector3d com = centerOfMass(r, d, q);
    computeFrameJacobians(r, d, q);
    const StaticsResult& res = cs.solve(s, com, r, d, q);
    ASSERT_TRUE(res.stable) << res.reason;
    ASSERT_TRUE(res.torques_computed);
    // The base's rows are the balance: ~0.
    EXPECT_LT(res.tau.head<6>().norm(), 1e-2 * r.mass() * 9.81) << res.tau.head<6>().transpose();
    // Analytic, the free body of the left shin and foot (1.5 kg at 0.15 m below the knee
    // along the shin, 0.5 kg at the foot frame): the knee's torque about y balances the
    // moments about the knee of the contact wrench and of their weights.
    const Eigen::Isometry3d shin = framePlacement(r, d, r.frameId("l_shin"));
    const Eigen::Vector3d knee = shin.translation(), gravity(0, 0, -9.81);
    const Eigen::VectorXd& w = res.wrenches[0];
    const Eigen::Vector3d f = w.head<3>(), moment_c = w.tail<3>();
    const Eigen::Vector3d shin_com = shin * Eigen::Vector3d(0, 0, -0.15);
    const Eigen::Vector3d foot_com = framePlacement(r, d, r.frameId("l_foot")).translation();
    const Eigen::Vector3d moment = (s.contacts[0].position - knee).cross(f) + moment_c +
                                   (shin_com - knee).cross(1.5 * gravity) +
                                   (foot_com - knee).cross(0.5 * gravity);
    EXPECT_NEAR(tauOf(r, res, "l_knee"), -moment.y(), 1e-9 * r.mass() * 9.81);
    // About half the weight on a lever of 0.3 sin θ, give or take the CoP's shift.
    const double lever = 0.3 * std::sin(thetas[k]), half = 0.5 * r.mass() * 9.81;
    EXPECT_NEAR(std::abs(tauOf(r, res, "l_knee")), half * lever, 0.06 * half + 0.2 * half * lever);
    knee_ratio[k] = std::abs(tauOf(r, res, "l_knee")) / 50.0;
    EXPECT_GT(res.worst_torque_ratio, 0.0);
    EXPECT_LE(res.worst_torque_ratio, 1.0);
  }
  EXPECT_GT(knee_ratio[1], 3 * knee_ratio[0]) << knee_ratio[0] << " vs " << knee_ratio[1];
}

TEST(JointTorques, TorquesMatchPinocchioRneaWithExternalForces) {
  const Robot& r = walker();
  RobotData d(r);
  CentroidalStatics cs(r.mass());
  Eigen::VectorXd q = crouch(r, 0.6);
  q[r.jointIdxQ()[static_cast<std::size_t>(r.jointIndex("shoulder"))]] = std::cos(0.9);
  q[r.jointIdxQ()[static_cast<std::size_t>(r.jointIndex("shoulder"))] + 1] = std::sin(0.9);
  const Stance s = feetAt(r, d, q);
  const Eigen::Vector3d com = centerOfMass(r, d, q);
  computeFrameJacobians(r, d, q);
  const StaticsResult& res = cs.solve(s, com, r, d, q);
  ASSERT_TRUE(res.solved) << res.reason;

  // τ = rnea(q, 0, 0, f_ext): each contact's world wrench at its point, moved into the frame
  // of the joint its link hangs on.
  const auto& m = pinocchioModel(r);
  pinocchio::Data pd(m);
  pinocchio::forwardKinematics(m, pd, q);
  PINOCCHIO_ALIGNED_STD_VECTOR(pinocchio::Force) fext(m.joints.size(), pinocchio::Force::Zero());
  for (int i = 0; i < s.size(); ++i) {
    const Contact& c = s.contacts[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& w = res.wrenches[static_cast<std::size_t>(i)];
    const Eigen::Vector3d f = w.head<3>(), tau = w.tail<3>();
    const pinocchio::Force at_origin(f, c.position.cross(f) + tau);  // world frame, at 0
    const auto joint = m.frames[m.getFrameId(c.frame)].parentJoint;
    fext[joint] += pd.oMi[joint].actInv(at_origin);
  }
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(r.nv());
  const Eigen::VectorXd tau_rnea = pinocchio::rnea(m, pd, q, v0, v0, fext);
  EXPECT_LT((tau_rnea - res.tau).lpNorm<Eigen::Infinity>(), 1e-9 * r.mass() * 9.81)
      << tau_rnea.transpose() << "\n"
      << res.tau.transpose();

  // g(q) itself against a finite difference of the potential energy m g z_CoM.
  JointTorques t(r);
  t.update(d, q, s);
  Eigen::VectorXd dv = Eigen::VectorXd::Zero(r.nv()), qp(r.nq()), qm(r.nq());
  for (int k = 0; k < r.nv(); ++k) {
    dv.setZero();
    dv[k] = 1e-6;
    integrate(r, q, dv, 1.0, qp);
    integrate(r, q, -dv, 1.0, qm);
    const double fd =
        r.mass() * 9.81 * (centerOfMass(r, d, qp).z() - centerOfMass(r, d, qm).z()) / 2e-6;
    EXPECT_NEAR(t.gravityTorques()[k], fd, 1e-5) << "v index " << k;
  }
}

TEST(JointTorques, TightLimitsMakeTheCrouchUnstableNamingTheJoint) {
  const Robot& r = walker();
  RobotData d(r);
  const Eigen::VectorXd q = crouch(r, 0.8);
  const Stance s = feetAt(r, d, q);
  const BoundStance bs(r, s);
  const Eigen::Vector3d com = centerOfMass(r, d, q);
  computeFrameJacobians(r, d, q);
  JointTorques t(r);
  t.update(d, q, bs);

  StaticsOptions on;
  on.torque_limits = true;
  CentroidalStatics cs(r.mass(), on);
  // The URDF's 50 N·m: stable, and within the limits.
  const StaticsResult& ok = cs.solve(bs, com, &t);
  ASSERT_TRUE(ok.stable) << ok.reason;
  EXPECT_LE(ok.worst_torque_ratio, 1.0 + 1e-6);
  const double knee = std::abs(tauOf(r, ok, "l_knee"));

  // The knees limited to a third of what they need: the feet cannot share the load so that
  // the knees hold; the reason names a knee.
  Eigen::VectorXd l = t.effortLimits();
  for (const char* j : {"l_knee", "r_knee"})
    l[r.jointIdxV()[static_cast<std::size_t>(r.jointIndex(j))]] = knee / 3;
  t.setEffortLimits(l);
  const StaticsResult& bad = cs.solve(bs, com, &t);
  EXPECT_FALSE(bad.stable);
  EXPECT_NE(bad.reason.find("_knee'"), std::string::npos) << bad.reason;
  EXPECT_NE(bad.reason.find("effort limit"), std::string::npos) << bad.reason;
  EXPECT_LE(bad.worst_torque_ratio, 1.0 + 1e-6);  // the QP kept the limits, not the balance

  // The option off: the same limits are only reported.
  CentroidalStatics off(r.mass());
  const StaticsResult& rep = off.solve(bs, com, &t);
  EXPECT_TRUE(rep.stable) << rep.reason;
  EXPECT_NEAR(rep.worst_torque_ratio, 3.0, 0.6);
  const std::string worst = r.jointNames()[static_cast<std::size_t>(rep.worst_torque_joint)];
  EXPECT_TRUE(worst == "l_knee" || worst == "r_knee") << worst;

  // Without a JointTorques the option cannot be honoured.
  test::expectError([&] { cs.solve(bs, com); }, {"torque_limits", "no joint torques"});
  // Nor with one updated for another stance.
  Stance one;
  one.contacts.push_back(s.contacts[0]);
  test::expectError([&] { cs.solve(one, com, &t); }, {"another stance"});
}

TEST(JointTorques, RepeatedSolvesWithTorqueRowsDoNotAllocate) {
  NSPG_REQUIRE_ALLOCATION_COUNTING();
  const Robot& r = walker();
  RobotData d(r);
  const Eigen::VectorXd q0 = crouch(r, 0.5);
  const Stance s = feetAt(r, d, q0);
  const BoundStance bs(r, s);
  StaticsOptions on;
  on.torque_limits = true;
  CentroidalStatics cs(r.mass(), on);
  Eigen::VectorXd q = q0;
  for (int k = 0; k < 3; ++k) {
    computeFrameJacobians(r, d, q);
    cs.solve(bs, updateCenterOfMass(r, d), r, d, q);
  }
  for (int k = 0; k < 20; ++k) {
    q = crouch(r, 0.5 + 0.01 * k);
    computeFrameJacobians(r, d, q);
    g_allocations = 0;
    g_counting = true;
    const StaticsResult& res = cs.solve(bs, updateCenterOfMass(r, d), r, d, q);
    g_counting = false;
    EXPECT_EQ(g_allocations, 0) << "k = " << k;
    EXPECT_TRUE(res.solved);
    EXPECT_TRUE(res.torques_computed);
  }
}

/// The walker with its knees' effort limit set to `knee_effort`, in `tmp`.
RobotSource walkerWithKneeEffort(const TempDir& tmp, const std::string& knee_effort) {
  std::string urdf = test::readFile(test::walkerSource().urdf);
  const std::string knee = "<limit lower=\"0\" upper=\"2.5\" effort=\"50\"";
  int replaced = 0;
  for (std::size_t at = urdf.find(knee); at != std::string::npos; at = urdf.find(knee, at)) {
    urdf.replace(at, knee.size(),
                 "<limit lower=\"0\" upper=\"2.5\" effort=\"" + knee_effort + "\"");
    ++replaced;
  }
  EXPECT_EQ(replaced, 2);
  RobotSource src = test::walkerSource();
  src.urdf = tmp.write("weak.urdf", urdf);
  return src;
}

TEST(JointTorques, PostureCheckReportsTheRatioAndEnforcesItWhenAsked) {
  TempDir tmp;
  const Robot r(walkerWithKneeEffort(tmp, "4"));
  RobotData d(r);
  const Eigen::VectorXd q = crouch(r, 0.5);
  Stance s = feetAt(r, d, q);
  // The soles' orientation as the feet are, pitched by θ (the contacts are met exactly), and
  // a friction that holds on that slope.
  for (auto& c : s.contacts) {
    c.orientation = Eigen::Quaterniond(framePlacement(r, d, r.frameId(c.frame)).linear());
    c.friction = 1.5;
  }

  const PostureCheck off = checkPosture(r, nullptr, s, s, q);
  EXPECT_TRUE(off.statics.stable) << off.reasons;
  EXPECT_GT(off.torque_ratio, 1.5);
  EXPECT_TRUE(off.torque_joint == "l_knee" || off.torque_joint == "r_knee") << off.torque_joint;

  PostureCheckOptions o;
  o.statics.torque_limits = true;
  const PostureCheck on = checkPosture(r, nullptr, s, s, q, o);
  EXPECT_FALSE(on.feasible);
  EXPECT_FALSE(on.statics.stable);
  EXPECT_NE(on.reasons.find("_knee'"), std::string::npos) << on.reasons;
}

TEST(JointTorques, TheSearchFindsAPostureWithinTheLimits) {
  // Knees of 7 N·m on a crouch of 0.5 rad that needs about 8.8 (the soles pitched with the
  // shins, so the shins keep their pitch): without the option the crouch itself is returned
  // at once (ratio 1.25); with it the search moves on (the base's random velocity, Eq. 20)
  // to a posture whose contact wrenches the knees can hold.
  TempDir tmp;
  const Robot r(walkerWithKneeEffort(tmp, "7"));
  RobotData d(r);
  const Eigen::VectorXd q = crouch(r, 0.5);
  const Stance s = feetAt(r, d, q);
  Stance soles = s;  // the soles as they are (pitched by θ), as in the check above
  for (auto& c : soles.contacts) {
    c.orientation = Eigen::Quaterniond(framePlacement(r, d, r.frameId(c.frame)).linear());
    c.friction = 1.5;
  }
  NSPGParameters p;
  p.timeout = 0;
  p.max_iterations = 3000;
  p.seed = 3;
  PostureGenerator off(r, nullptr, p);
  const PostureResult a = off.generate(soles, q);
  p.check.statics.torque_limits = true;
  PostureGenerator on(r, nullptr, p);
  const PostureResult b = on.generate(soles, q);
  ASSERT_TRUE(b.success) << b.message;
  EXPECT_TRUE(b.check.feasible) << b.check.reasons;
  // At most the limit, give or take the tolerance (constraint_tolerance·(m|g|·1 m + τ_max)).
  EXPECT_LE(b.check.torque_ratio, 1.0 + 1e-4);
  EXPECT_TRUE(b.check.statics.stable);
  EXPECT_GT(b.iterations, 0);
  ASSERT_TRUE(a.success) << a.message;
  EXPECT_EQ(a.iterations, 0);
  EXPECT_GT(a.check.torque_ratio, 1.2);
}

std::string yamlVector(const Eigen::VectorXd& v) {
  std::ostringstream out;
  out << std::setprecision(17) << "[";
  for (int i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
  return out.str() + "]";
}

TEST(JointTorques, CheckCommandReportsTheWorstRatioEitherWay) {
  TempDir tmp;
  const RobotSource src = walkerWithKneeEffort(tmp, "4");
  const Robot r(src);
  RobotData d(r);
  const Eigen::VectorXd q = crouch(r, 0.5);
  const Stance s = feetAt(r, d, q);
  std::ostringstream yaml;
  yaml << "robot:\n  urdf: " << src.urdf << "\n  srdf: " << src.srdf << "\n  package_dirs: ["
       << test::dataDir() << "]\nq: " << yamlVector(q) << "\nstance:\n";
  for (const Contact& c : s.contacts) {
    const Eigen::Quaterniond o(framePlacement(r, d, r.frameId(c.frame)).linear());
    yaml << "  - {frame: " << c.frame << ", type: surface, position: " << yamlVector(c.position)
         << ", quaternion: " << yamlVector(o.coeffs())
         << ", friction: 1.5, half_size: [0.06, 0.03]}\n";
  }
  const std::string off = tmp.write("off.yaml", yaml.str());
  const std::string on = tmp.write("on.yaml", yaml.str() + "parameters:\n  torque_limits: true\n");

  test::CliRun run = test::runCli("check " + off + " --json");
  auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(run.status, j["feasible"].get<bool>() ? 0 : 1) << run.out;
  EXPECT_TRUE(j["stable"].get<bool>()) << run.out;
  EXPECT_GT(j["torque_ratio"].get<double>(), 1.5);
  const std::string joint = j["torque_ratio_joint"].get<std::string>();
  EXPECT_TRUE(joint == "l_knee" || joint == "r_knee") << joint;
  EXPECT_FALSE(j["torque_limits"].get<bool>());

  run = test::runCli("check " + off);
  EXPECT_NE(run.out.find("worst |tau|/tau_max "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("(" + joint + "), effort limits not enforced"), std::string::npos)
      << run.out;

  run = test::runCli("check " + on + " --json");
  EXPECT_EQ(run.status, 1) << run.out;
  j = nlohmann::json::parse(run.out);
  EXPECT_FALSE(j["stable"].get<bool>());
  EXPECT_TRUE(j["torque_limits"].get<bool>());
  EXPECT_LE(j["torque_ratio"].get<double>(), 1.0 + 1e-6);
  EXPECT_NE(j["statics_reason"].get<std::string>().find("_knee'"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace nspg
