// The two readings of a kinematic chain (parameters.chains): the paper's tip-to-base chains
// (§5.2.1) against the SRDF's. The extended joints of COMAN+, Talos and CENTAURO (the torso
// joints between the base and an arm, in order), the SRDF reading as it was, the velocity
// rules on shared torso joints, determinism, and an arm freed by turning the waist.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "generator/nspg_velocity.hpp"
#include "generator/search.hpp"
#include "legged_robots.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "test_scenes.hpp"
#include "test_support.hpp"

namespace nspg::test {
namespace {

using search::CandidateState;
constexpr double kCube = 0.02;  // m, the post's edge
constexpr long kBudget = 2000;  // iterations per call
using Names = std::vector<std::string>;

const Chain& chain(const Robot& m, const std::string& name) {
  for (const auto& c : m.chains())
    if (c.name == name) return c;
  ADD_FAILURE() << "no chain " << name;
  static const Chain none;
  return none;
}

int chainIndex(const Robot& m, const std::string& name) {
  for (std::size_t i = 0; i < m.chains().size(); ++i)
    if (m.chains()[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no chain " << name;
  return -1;
}

Names concat(Names a, const Names& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const Robot& coman() {
  static const Robot m(comanSource(cogimonDir()));
  return m;
}

/// Each joint's parent is the previous one, the first hangs on the root joint: a path from the
/// base down to the tip, in order.
void expectPathFromRoot(const Robot& m, const Chain& c) {
  const auto& model = pinocchioModel(m);
  ASSERT_FALSE(c.joint_ids_to_base.empty()) << c.name;
  EXPECT_EQ(model.parents[static_cast<std::size_t>(c.joint_ids_to_base.front())], 1u) << c.name;
  for (std::size_t k = 1; k < c.joint_ids_to_base.size(); ++k)
    EXPECT_EQ(static_cast<int>(model.parents[static_cast<std::size_t>(c.joint_ids_to_base[k])]),
              c.joint_ids_to_base[k - 1])
        << c.name << " joint " << c.joints_to_base[k];
  ASSERT_EQ(c.joints_to_base.size(), c.joint_ids_to_base.size());
  std::vector<int> v;
  for (std::size_t k = 0; k < c.joint_ids_to_base.size(); ++k) {
    const auto j = static_cast<std::size_t>(c.joint_ids_to_base[k] - 1);
    EXPECT_EQ(c.joints_to_base[k], m.jointNames()[j]);
    v.push_back(m.jointIdxV()[j]);  // revolute: one v each
  }
  EXPECT_EQ(c.v_indices_to_base, v) << c.name;
  EXPECT_EQ(&c.velocityIndices(ChainReading::TipToBase), &c.v_indices_to_base);
  EXPECT_EQ(&c.velocityIndices(ChainReading::Srdf), &c.v_indices);
}

TEST(TipToBase, ComanArmsGainTheWaistJointsInOrder) {
  const auto& m = coman();
  const Names waist{"WaistLat", "WaistYaw"};
  const Names left{"LShSag", "LShLat", "LShYaw", "LElbj", "LForearmPlate", "LWrj1", "LWrj2"};
  const Names right{"RShSag", "RShLat", "RShYaw", "RElbj", "RForearmPlate", "RWrj1", "RWrj2"};
  EXPECT_EQ(chain(m, "left_arm").joints_to_base, concat(waist, left));
  EXPECT_EQ(chain(m, "right_arm").joints_to_base, concat(waist, right));
  // The legs and the torso start at the base (Waist is fixed to base_link): unchanged.
  for (const char* c : {"left_leg", "right_leg", "torso"}) {
    EXPECT_EQ(chain(m, c).joints_to_base, chain(m, c).joints) << c;
    EXPECT_EQ(chain(m, c).v_indices_to_base, chain(m, c).v_indices) << c;
  }
  for (const auto& c : m.chains()) expectPathFromRoot(m, c);
}

TEST(TipToBase, TalosArmsGainTheTorsoJointsInOrder) {
  const auto& m = talos();
  const Names torso{"torso_1_joint", "torso_2_joint"};
  Names left, right;
  for (int k = 1; k <= 7; ++k) {
    left.push_back("arm_left_" + std::to_string(k) + "_joint");
    right.push_back("arm_right_" + std::to_string(k) + "_joint");
  }
  EXPECT_EQ(chain(m, "l_arm").joints_to_base, concat(torso, left));
  EXPECT_EQ(chain(m, "r_arm").joints_to_base, concat(torso, right));
  for (const char* c : {"l_leg", "r_leg", "torso"})
    EXPECT_EQ(chain(m, c).joints_to_base, chain(m, c).joints) << c;
  for (const auto& c : m.chains()) expectPathFromRoot(m, c);
}

TEST(TipToBase, CentauroArmsAndHeadsGainTheTorsoYaw) {
  const auto& m = centauro();
  for (const char* c : {"left_arm", "right_arm", "velodyne", "d435_head"}) {
    EXPECT_EQ(chain(m, c).joints_to_base, concat({"torso_yaw"}, chain(m, c).joints)) << c;
    expectPathFromRoot(m, chain(m, c));
  }
  for (const char* c : {"front_left_leg", "rear_right_leg", "torso"})
    EXPECT_EQ(chain(m, c).joints_to_base, chain(m, c).joints) << c;
}

TEST(TipToBase, OwnLinksStayTheChainsOwn) {
  // Which links make a chain collide does not change with the reading: an arm's links only.
  const auto& m = talos();
  const auto& links = chain(m, "l_arm").links;
  EXPECT_EQ(std::find(links.begin(), links.end(), "torso_2_link"), links.end());
  EXPECT_NE(std::find(links.begin(), links.end(), "arm_left_1_link"), links.end());
}

// The SRDF reading is the chains as they were: the lists below are what `nspg robot info`
// printed before the option existed.
TEST(SrdfReading, TheChainsAsBefore) {
  const auto& m = coman();
  const std::vector<std::pair<std::string, Names>> expected{
      {"left_leg", {"LHipLat", "LHipSag", "LHipYaw", "LKneePitch", "LAnklePitch", "LAnkleRoll"}},
      {"right_leg", {"RHipLat", "RHipSag", "RHipYaw", "RKneePitch", "RAnklePitch", "RAnkleRoll"}},
      {"torso", {"WaistLat", "WaistYaw"}},
      {"left_arm", {"LShSag", "LShLat", "LShYaw", "LElbj", "LForearmPlate", "LWrj1", "LWrj2"}},
      {"right_arm", {"RShSag", "RShLat", "RShYaw", "RElbj", "RForearmPlate", "RWrj1", "RWrj2"}}};
  ASSERT_EQ(m.chains().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Chain& c = m.chains()[i];
    EXPECT_EQ(c.name, expected[i].first);
    EXPECT_EQ(c.joints, expected[i].second) << c.name;
    std::vector<int> v;
    for (const auto& j : c.joints)
      v.push_back(m.jointIdxV()[static_cast<std::size_t>(m.jointIndex(j))]);
    EXPECT_EQ(c.v_indices, v) << c.name;
    EXPECT_EQ(c.velocityIndices(ChainReading::Srdf), v) << c.name;
  }
  EXPECT_EQ(chain(m, "left_arm").base_link, "DWYTorso");
  // SRDF chains partition the joints: none shared.
  std::vector<int> all;
  for (const auto& c : m.chains()) all.insert(all.end(), c.v_indices.begin(), c.v_indices.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end());
}

TEST(ChainReadingNames, RoundTripAndErrors) {
  for (auto r : {ChainReading::TipToBase, ChainReading::Srdf})
    EXPECT_EQ(chainReadingFromString(toString(r)), r);
  expectError([] { chainReadingFromString("tree"); }, {"tree", "tip_to_base", "srdf"});
}

TEST(ChainReadingNames, ProblemFilesReadTheKeyAndNameTheBadValue) {
  TempDir tmp;
  auto write = [&](const std::string& value) {
    const std::string path = tmp.path() + "/p.yaml";
    std::ofstream(path) << "robot: talos\nq: half_sitting\nstance:\n"
                        << "  - {frame: left_sole_link, type: point, position: [0, 0.085, 0], "
                           "friction: 0.8}\n"
                        << "parameters: {max_iterations: 10, chains: " << value << "}\n";
    return path;
  };
  EXPECT_EQ(readProblemFile(write("tip_to_base")).parameters.chains, ChainReading::TipToBase);
  EXPECT_EQ(readProblemFile(write("srdf")).parameters.chains, ChainReading::Srdf);
  expectError([&] { readProblemFile(write("torso")); }, {"p.yaml:5", "chains", "torso"});
}

CandidateState colliding(const Robot& m, std::initializer_list<int> chains) {
  CandidateState s;
  s.contacts_met = true;
  s.stable = true;
  s.free = chains.size() == 0;
  s.chain_colliding.assign(m.chains().size(), 0);
  for (int c : chains) s.chain_colliding[static_cast<std::size_t>(c)] = 1;
  return s;
}

double norm(const Eigen::VectorXd& nu, const std::vector<int>& v) {
  double n = 0;
  for (int k : v) n += nu[k] * nu[k];
  return std::sqrt(n);
}

TEST(ChainVelocity, AnArmInCollisionMovesTheTorsoOnlyTipToBase) {
  const auto& m = talos();
  const std::vector<char> constrained(m.chains().size(), 0);
  const int arm = chainIndex(m, "l_arm");
  const auto& torso = chain(m, "torso").v_indices;
  const Eigen::Vector3d bound(50, 50, 50);
  Eigen::VectorXd nu(m.nv());
  std::mt19937_64 rng(3);
  search::initialVelocity(m, ChainReading::Srdf, constrained, colliding(m, {arm}), bound, rng, nu);
  EXPECT_EQ(norm(nu, torso), 0);
  EXPECT_GT(norm(nu, chain(m, "l_arm").v_indices), 0);
  search::initialVelocity(m, ChainReading::TipToBase, constrained, colliding(m, {arm}), bound, rng,
                          nu);
  EXPECT_GT(norm(nu, torso), 0);
  EXPECT_EQ(nu.head<6>().norm(), 0);  // a free chain: no base
  for (int k : chain(m, "l_arm").v_indices_to_base)
    EXPECT_LE(std::abs(nu[k]), m.velocityLimits()[k]);
  EXPECT_EQ(norm(nu, chain(m, "r_arm").v_indices), 0);
}

TEST(ChainVelocity, TheTorsoGainScalesOnlyTheTorsoJointsOfAnArm) {
  const auto& m = talos();
  const std::vector<char> constrained(m.chains().size(), 0);
  const int arm = chainIndex(m, "l_arm");
  const auto& own = chain(m, "l_arm").v_indices;
  const auto& torso = chain(m, "torso").v_indices;
  const Eigen::Vector3d bound(50, 50, 50);
  Eigen::VectorXd nu(m.nv());
  std::mt19937_64 rng(5);
  bool beyond = false;  // some torso draw beyond 1x its limit, none beyond 3x; the arm within 1x
  for (int draw = 0; draw < 50; ++draw) {
    search::initialVelocity(m, ChainReading::TipToBase, constrained, colliding(m, {arm}), bound,
                            rng, nu, false, 3.0);
    for (int k : torso) {
      EXPECT_LE(std::abs(nu[k]), 3.0 * m.velocityLimits()[k]);
      beyond = beyond || std::abs(nu[k]) > m.velocityLimits()[k];
    }
    for (int k : own) EXPECT_LE(std::abs(nu[k]), m.velocityLimits()[k]);
  }
  EXPECT_TRUE(beyond);
}

TEST(ChainVelocity, CLessKeepsTheTorsoWhileTheOtherArmStillCollides) {
  const auto& m = talos();
  const std::vector<char> constrained(m.chains().size(), 0);
  const int l = chainIndex(m, "l_arm"), r = chainIndex(m, "r_arm");
  const auto& torso = chain(m, "torso").v_indices;
  const Eigen::Vector3d bound(50, 50, 50);
  Eigen::VectorXd nu(m.nv());
  std::mt19937_64 rng(5);
  const auto both = colliding(m, {l, r}), right = colliding(m, {r}), none = colliding(m, {});
  search::initialVelocity(m, ChainReading::TipToBase, constrained, both, bound, rng, nu);
  const Eigen::VectorXd drawn = nu;
  // The left arm stops colliding (C_less): its own joints lose their velocity, the torso
  // joints it shares with the still colliding right arm keep theirs.
  search::updateVelocity(m, ChainReading::TipToBase, constrained, both, right, bound, rng, nu);
  EXPECT_EQ(norm(nu, chain(m, "l_arm").v_indices), 0);
  EXPECT_GT(norm(nu, torso), 0);
  for (int k : torso) EXPECT_EQ(nu[k], drawn[k]);
  for (int k : chain(m, "r_arm").v_indices) EXPECT_EQ(nu[k], drawn[k]);
  // Then the right arm too: nothing left.
  search::updateVelocity(m, ChainReading::TipToBase, constrained, right, none, bound, rng, nu);
  EXPECT_EQ(nu.norm(), 0);
}

TEST(ChainVelocity, AConstrainedArmStillMovesOnlyThroughTheBase) {
  // §5.2.1 under either reading: a colliding arm that holds a contact gets no joint velocity
  // (its torso joints included); the base moves.
  const auto& m = talos();
  std::vector<char> constrained(m.chains().size(), 0);
  const int arm = chainIndex(m, "l_arm");
  constrained[static_cast<std::size_t>(arm)] = 1;
  const Eigen::Vector3d bound(50, 50, 50);
  Eigen::VectorXd nu(m.nv());
  std::mt19937_64 rng(9);
  search::initialVelocity(m, ChainReading::TipToBase, constrained, colliding(m, {arm}), bound, rng,
                          nu);
  EXPECT_EQ(norm(nu, chain(m, "l_arm").v_indices_to_base), 0);
  EXPECT_GT(nu.head<3>().norm(), 0);
}

// An arm in collision that its own joints cannot free: COMAN+ at `home` on both soles, a small
// cube on the axis of the left shoulder's first joint (LShSag), inside the link that joint turns
// and touching nothing else. The arm's own joints turn that link about the cube (LShSag) or move
// only the links below it; no other chain collides and the robot is stable, so the NSPG never
// draws a base velocity (§5.2.1). The waist joints, between the base and the arm, carry the
// shoulder off.
struct PostScene {
  Stance stance;
  Environment env;
  Eigen::VectorXd q;
  std::string link;  ///< the link LShSag turns
};

PostScene postScene(const Robot& m, double cube) {
  PostScene s;
  s.q = m.referencePosture("home");
  RobotData d(m);
  forwardKinematics(m, d, s.q);
  s.stance = solesAt(m, s.q, {"l_sole", "r_sole"});
  const auto& model = pinocchioModel(m);
  const auto j = model.getJointId("LShSag");
  for (const auto& f : model.frames)
    if (f.type == pinocchio::BODY && f.parentJoint == j) s.link = f.name;
  // The joint's axis in the world, from its child link turned by a small angle.
  const Eigen::Isometry3d T0 = framePlacement(m, d, m.frameId(s.link));
  Eigen::VectorXd q1 = s.q;
  q1[model.joints[j].idx_q()] += 1e-3;
  forwardKinematics(m, d, q1);
  const Eigen::AngleAxisd turn(framePlacement(m, d, m.frameId(s.link)).linear() *
                               T0.linear().transpose());
  const Eigen::Vector3d axis = turn.axis();
  const Eigen::Vector3d origin = framePlacement(m, d, m.frameId("LShSag")).translation();
  forwardKinematics(m, d, s.q);
  // Along the axis, outward from the torso, the middle of the first stretch where the cube
  // touches the link and nothing else: deep inside it, so that turning the link about the axis
  // keeps the cube in.
  const Eigen::Vector3d out =
      axis.dot(origin - framePlacement(m, d, m.frameId("DWYTorso")).translation()) > 0
          ? axis
          : Eigen::Vector3d(-axis);
  double first = -1, last = -1;
  for (double t = 0; t < 0.2; t += 0.0025) {
    Environment env;
    env.add(box("post", origin + t * out, Eigen::Vector3d::Constant(cube)));
    const PostureCheck c = checkPosture(m, &env, s.stance, s.stance, s.q);
    const bool alone = c.collisions.pairs.size() == 1 && c.collisions.pairs[0].first == s.link;
    if (alone && first < 0) first = t;
    if (alone) last = t;
    if (!alone && first >= 0) break;
  }
  if (first >= 0) {
    s.env.add(box("post", origin + 0.5 * (first + last) * out, Eigen::Vector3d::Constant(cube)));
    return s;
  }
  ADD_FAILURE() << "no place on LShSag's axis where the cube touches " << s.link << " alone";
  return s;
}

TEST(TipToBase, AnArmOnTheShoulderAxisIsFreedWithTheWaistTurning) {
  const auto& m = coman();
  const PostScene s = postScene(m, kCube);
  if (HasFailure()) return;
  const PostureCheck start = checkPosture(m, &s.env, s.stance, s.stance, s.q);
  ASSERT_FALSE(start.collision_free);
  ASSERT_TRUE(start.statics.stable) << start.reasons;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    NSPGParameters p = budget(kBudget, seed);
    // The SRDF reading frees it too, through the IK: the whole-body IK tracking the arm's
    // random reference moves the base a few centimetres with the legs (measured: 2–4 cm), which
    // carries the shoulder off the cube. So only the tip-to-base reading's own witness is
    // asserted: the waist's random velocity turned it.
    p.chains = ChainReading::Srdf;
    const PostureResult srdf = PostureGenerator(m, &s.env, p).generate(s.stance, s.q);
    if (srdf.success) {
      EXPECT_TRUE(checkPosture(m, &s.env, s.stance, s.stance, srdf.q).feasible);
    }
    p.chains = ChainReading::TipToBase;
    const PostureResult tip = PostureGenerator(m, &s.env, p).generate(s.stance, s.q);
    expectFeasibleOnItsOwn(m, s.env, s.stance, tip);
    // The waist turned (the witness), and the same seed repeats bit for bit.
    const double waist =
        std::abs(tip.q[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("WaistYaw"))]] -
                 s.q[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("WaistYaw"))]]) +
        std::abs(tip.q[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("WaistLat"))]] -
                 s.q[m.jointIdxQ()[static_cast<std::size_t>(m.jointIndex("WaistLat"))]]);
    EXPECT_GT(waist, 1e-3) << "seed " << seed;
    const PostureResult again = PostureGenerator(m, &s.env, p).generate(s.stance, s.q);
    EXPECT_EQ(again.success, tip.success);
    EXPECT_EQ(again.iterations, tip.iterations);
    EXPECT_EQ(again.q, tip.q);
  }
}

}  // namespace
}  // namespace nspg::test
