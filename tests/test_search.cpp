// Algorithm 1's pieces one at a time: the velocity rules of §5.2–5.4 (C_more, C_less, the
// constrained chains, Eq. 20), the loop's reset every N and its IK-failure path (lines 27–29)
// on a scripted search, and the paper's statistics against a log worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "generator/nspg_velocity.hpp"
#include "generator/search.hpp"
#include "nspg/generator/sequence.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

using search::CandidateState;
using test::centauro;

CandidateState state(const Robot& m, bool stable, std::initializer_list<int> colliding = {},
                     bool base = false) {
  CandidateState s;
  s.contacts_met = true;
  s.free = colliding.size() == 0 && !base;
  s.stable = stable;
  s.base_colliding = base;
  s.chain_colliding.assign(m.chains().size(), 0);
  for (int c : colliding) s.chain_colliding[static_cast<std::size_t>(c)] = 1;
  return s;
}

/// Indices of CENTAURO's chains: one holding `contact_1` (a leg) and one arm.
struct Chains {
  int leg = -1, arm = -1;
};

Chains centauroChains(const std::vector<char>& constrained) {
  Chains c;
  const auto& chains = centauro().chains();
  for (std::size_t i = 0; i < chains.size(); ++i) {
    if (constrained[i] && c.leg < 0) c.leg = static_cast<int>(i);
    if (!constrained[i] && c.arm < 0 && !chains[i].v_indices.empty()) c.arm = static_cast<int>(i);
  }
  return c;
}

Stance wheelStance(const Robot& m) {
  Stance s;
  RobotData d(m);
  const Eigen::VectorXd q = m.referencePosture("homing_nominal");
  forwardKinematics(m, d, q);
  Contact c;
  c.frame = "contact_1";
  c.position = framePlacement(m, d, m.frameId("contact_1")).translation();
  s.contacts.push_back(c);
  return s;
}

double chainNorm(const Robot& m, int chain, const Eigen::VectorXd& nu) {
  double n = 0;
  for (int k : m.chains()[static_cast<std::size_t>(chain)].v_indices) n += nu[k] * nu[k];
  return std::sqrt(n);
}

bool withinVelocityLimits(const Robot& m, int chain, const Eigen::VectorXd& nu) {
  for (int k : m.chains()[static_cast<std::size_t>(chain)].v_indices)
    if (std::abs(nu[k]) > m.velocityLimits()[k]) return false;
  return true;
}

class VelocityRules : public ::testing::Test {
 protected:
  VelocityRules()
      : stance(wheelStance(centauro())),
        bound(centauro(), stance),
        chains(centauroChains(bound.constrainedChains())),
        base_bound(50, 50, 50),
        nu(Eigen::VectorXd::Zero(centauro().nv())) {}

  const std::vector<char>& constrained() const { return bound.constrainedChains(); }

  Stance stance;
  BoundStance bound;
  Chains chains;
  Eigen::Vector3d base_bound;
  std::mt19937_64 rng{7};
  Eigen::VectorXd nu;
};

TEST_F(VelocityRules, TheChainHoldingAContactIsConstrained) {
  ASSERT_GE(chains.leg, 0);
  ASSERT_GE(chains.arm, 0);
  const auto& leg = centauro().chains()[static_cast<std::size_t>(chains.leg)].links;
  EXPECT_NE(std::find(leg.begin(), leg.end(), "ankle2_1"), leg.end());
  EXPECT_EQ(std::count(constrained().begin(), constrained().end(), 1), 1);
}

TEST_F(VelocityRules, ACollidingFreeChainGetsItsOwnVelocityAndTheBaseNone) {
  const auto s = state(centauro(), true, {chains.arm});
  search::initialVelocity(centauro(), ChainReading::Srdf, constrained(), s, base_bound, rng, nu);
  EXPECT_GT(chainNorm(centauro(), chains.arm, nu), 0);
  EXPECT_TRUE(withinVelocityLimits(centauro(), chains.arm, nu));
  EXPECT_EQ(nu.head<6>().norm(), 0);
  EXPECT_EQ(chainNorm(centauro(), chains.leg, nu), 0);
}

TEST_F(VelocityRules, AChainWithAContactMovesOnlyThroughTheBase) {
  const auto s = state(centauro(), true, {chains.leg});
  search::initialVelocity(centauro(), ChainReading::Srdf, constrained(), s, base_bound, rng, nu);
  EXPECT_EQ(chainNorm(centauro(), chains.leg, nu), 0);
  EXPECT_GT(nu.head<3>().norm(), 0);
  EXPECT_LE(nu.head<3>().cwiseAbs().maxCoeff(), 50);
  EXPECT_EQ(nu.segment<3>(3).norm(), 0);  // no base rotation
  // It starts colliding later (C_more): still no velocity of its own, the base moves.
  nu.setZero();
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), state(centauro(), true),
                         state(centauro(), true, {chains.leg}), base_bound, rng, nu);
  EXPECT_EQ(chainNorm(centauro(), chains.leg, nu), 0);
  EXPECT_GT(nu.head<3>().norm(), 0);
}

TEST_F(VelocityRules, ReshapingAConstrainedChainGivesItJointVelocitiesAndTheBaseToo) {
  const auto none = state(centauro(), true), leg = state(centauro(), true, {chains.leg});
  search::initialVelocity(centauro(), ChainReading::Srdf, constrained(), leg, base_bound, rng, nu,
                          /*reshape_constrained=*/true);
  EXPECT_GT(chainNorm(centauro(), chains.leg, nu), 0);
  EXPECT_TRUE(withinVelocityLimits(centauro(), chains.leg, nu));
  EXPECT_GT(nu.head<3>().norm(), 0);
  EXPECT_EQ(chainNorm(centauro(), chains.arm, nu), 0);
  // C_more and C_less apply to it as to a free chain.
  nu.setZero();
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), none, leg, base_bound, rng,
                         nu, true);
  EXPECT_GT(chainNorm(centauro(), chains.leg, nu), 0);
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), leg, none, base_bound, rng,
                         nu, true);
  EXPECT_EQ(chainNorm(centauro(), chains.leg, nu), 0);
}

TEST_F(VelocityRules, CMoreGetsRandomComponentsAndCLessLosesThem) {
  const auto none = state(centauro(), true), arm = state(centauro(), true, {chains.arm});
  nu.setZero();
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), none, arm, base_bound, rng,
                         nu);
  EXPECT_GT(chainNorm(centauro(), chains.arm, nu), 0);  // Eq. 19a
  const Eigen::VectorXd after_more = nu;
  // Still colliding: the components stay as drawn.
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), arm, arm, base_bound, rng,
                         nu);
  EXPECT_EQ(nu, after_more);
  // C_less (Eq. 19b).
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), arm, none, base_bound, rng,
                         nu);
  EXPECT_EQ(chainNorm(centauro(), chains.arm, nu), 0);
}

TEST_F(VelocityRules, Equation20AddsOnLossKeepsWhileUnstableAndRemovesOnceStable) {
  const auto stable = state(centauro(), true), unstable = state(centauro(), false);
  nu.head<3>() = Eigen::Vector3d(1, 2, 3);
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), stable, unstable,
                         base_bound, rng, nu);
  const Eigen::Vector3d added = nu.head<3>() - Eigen::Vector3d(1, 2, 3);  // Eq. 20a–b
  EXPECT_GT(added.norm(), 0);
  EXPECT_LE(added.cwiseAbs().maxCoeff(), 50);
  const Eigen::Vector3d kept = nu.head<3>();
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), unstable, unstable,
                         base_bound, rng, nu);
  EXPECT_EQ(nu.head<3>(), kept);
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), unstable, stable,
                         base_bound, rng, nu);
  EXPECT_EQ(nu.head<3>().norm(), 0);  // Eq. 20c
  // Unstable with no base velocity at all: one is drawn.
  search::updateVelocity(centauro(), ChainReading::Srdf, constrained(), unstable, unstable,
                         base_bound, rng, nu);
  EXPECT_GT(nu.head<3>().norm(), 0);
}

TEST_F(VelocityRules, ABaseLinkInCollisionMovesTheBase) {
  search::initialVelocity(centauro(), ChainReading::Srdf, constrained(),
                          state(centauro(), true, {}, true), base_bound, rng, nu);
  EXPECT_GT(nu.head<3>().norm(), 0);
}

// A scripted search: the loop of search::run on an IK whose answers are given, recording
// what the loop integrates from and when it redraws ν.
struct ScriptedBound {
  Stance s;
  const Stance& stance() const { return s; }
};

struct ScriptedIK {
  std::vector<bool> met;  ///< the IK's verdict on each solve, in order (then true)
  std::size_t calls = 0;
  IKResult result;
  const IKResult& solve(const ScriptedBound&, const Eigen::VectorXd& seed,
                        const Eigen::VectorXd& ref, const IKLimits&) {
    result.contacts_met = calls < met.size() ? bool(met[calls]) : true;
    ++calls;
    result.q = result.contacts_met ? ref : seed + Eigen::VectorXd::Constant(seed.size(), 100.0);
    return result;
  }
};

struct ScriptedCheck {
  PostureCheck check(const Stance&, const Stance&, const Eigen::VectorXd&) {
    PostureCheck c;
    c.feasible = false;
    c.reasons = "scripted";
    return c;
  }
};

struct ScriptedSearch {
  NSPGParameters params;
  std::optional<ScriptedBound> stance, stab;
  ScriptedIK ik;
  ScriptedCheck final_check;
  const CancellationToken* cancel = nullptr;
  std::string impossible;  // never: the loop runs
  Eigen::VectorXd q_old, q_pose, seed, q_new;
  CandidateState current, next;
  std::vector<Eigen::VectorXd> integrated_from;
  std::vector<long> redraws, updates;
  long iteration = 0;

  void evaluate(bool met, CandidateState& s, PostureResult&) {
    s.contacts_met = met;
    s.free = false;  // never feasible: the loop runs to its budget
    s.stable = true;
  }
  void initialVelocity(const CandidateState&) { redraws.push_back(iteration); }
  void updateVelocity(const CandidateState&, const CandidateState&) {
    updates.push_back(iteration);
  }
  void integrate(const Eigen::VectorXd& from, Eigen::VectorXd& to) {
    integrated_from.push_back(from);
    to = from + Eigen::VectorXd::Ones(from.size());  // one unit per iteration
    ++iteration;
  }
  void solved(const IKResult&) {}
  void describe(std::ostream&) const {}
  bool resetDue(long it) const {
    return it > 0 && params.reset_every > 0 && it % params.reset_every == 0;
  }
  void ikFailed() {}
};

ScriptedSearch scripted(long budget, int reset_every, std::vector<bool> met = {}) {
  ScriptedSearch s;
  s.params.max_iterations = budget;
  s.params.timeout = 0;
  s.params.reset_every = reset_every;
  s.stance.emplace();
  s.stab.emplace();
  s.ik.met = std::move(met);
  return s;
}

TEST(SearchLoop, EveryNIterationsQOldIsResetToTheSeedAndNuRedrawn) {
  ScriptedSearch s = scripted(12, 5);
  const Eigen::VectorXd q_prev = Eigen::VectorXd::Zero(2);
  const PostureResult r = search::run(s, s, q_prev);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 12);
  ASSERT_EQ(s.integrated_from.size(), 12u);
  // q_old advances one unit per successful iteration and goes back to q_prev at 5 and 10.
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_DOUBLE_EQ(s.integrated_from[i][0], static_cast<double>(i % 5)) << "iteration " << i;
  // ν drawn before the loop (after the nominal projection), then at each reset.
  EXPECT_EQ(s.redraws, (std::vector<long>{0, 5, 10}));
  EXPECT_NE(r.message.find("iteration budget reached after 12 iterations"), std::string::npos)
      << r.message;
}

TEST(SearchLoop, AnIKFailureKeepsQOldNuAndTheCandidate) {
  // Solve 0 is the nominal projection; solves 2 and 3 (iterations 2 and 3) fail.
  ScriptedSearch s = scripted(6, 0, {true, true, false, false});
  const Eigen::VectorXd q_prev = Eigen::VectorXd::Zero(2);
  const PostureResult r = search::run(s, s, q_prev);
  EXPECT_EQ(r.iterations, 6);
  EXPECT_EQ(r.failures.ik, 2);
  EXPECT_EQ(r.ik_calls, 7);
  ASSERT_EQ(s.integrated_from.size(), 6u);
  // Lines 27–29: q_old kept through both failures.
  const std::vector<double> from = {0, 1, 1, 1, 2, 3};
  for (std::size_t i = 0; i < from.size(); ++i)
    EXPECT_DOUBLE_EQ(s.integrated_from[i][0], from[i]) << "iteration " << i;
  // ν is adapted only after candidates the IK produced (not after its failures).
  EXPECT_EQ(s.updates, (std::vector<long>{1, 4, 5, 6}));
  EXPECT_EQ(s.redraws, (std::vector<long>{0}));
  // The candidate stays the last one the IK met the contacts for (not the failed answer).
  EXPECT_DOUBLE_EQ(r.q[0], 4.0);
}

TEST(SearchLoop, ACancelledTokenEndsTheSearchAtOnce) {
  ScriptedSearch s = scripted(-1, 10);
  CancellationToken token;
  token.cancel(15);
  s.cancel = &token;
  const PostureResult r = search::run(s, s, Eigen::VectorXd::Zero(2));
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(token.signal(), 15);
}

// computeStats against a log of three calls whose figures are worked out by hand.
TEST(Statistics, TheFiguresOfAHandMadeLog) {
  std::vector<PostureResult> log(3);
  // call 0: found at once (nominal), 2 ms
  log[0].success = true;
  log[0].time_s = 0.002;
  log[0].iterations = 0;
  log[0].ik_calls = 1;
  log[0].cs_calls = 1;
  log[0].cc_calls = 1;
  log[0].ik_time_s = 0.001;
  log[0].cs_time_s = 0.0002;
  log[0].cc_time_s = 0.0003;
  // call 1: found after 10 iterations, 10 ms; 6 failed candidates (4 collide, 3 unstable)
  log[1].success = true;
  log[1].time_s = 0.010;
  log[1].iterations = 10;
  log[1].ik_calls = 11;
  log[1].cs_calls = 11;
  log[1].cc_calls = 11;
  log[1].ik_time_s = 0.0055;
  log[1].cs_time_s = 0.0011;
  log[1].cc_time_s = 0.0022;
  log[1].failures = {4, 3, 0, 6};
  // call 2: failed after 20 iterations, 18 ms; 20 failed candidates, all colliding, 1 unstable
  log[2].success = false;
  log[2].time_s = 0.018;
  log[2].iterations = 20;
  log[2].ik_calls = 21;
  log[2].cs_calls = 20;
  log[2].cc_calls = 20;
  log[2].ik_time_s = 0.0105;
  log[2].cs_time_s = 0.0020;
  log[2].cc_time_s = 0.0040;
  log[2].failures = {20, 1, 1, 20};
  const SequenceStats s = computeStats(log);
  EXPECT_EQ(s.calls, 3);
  EXPECT_NEAR(s.t_mean_s, 0.030 / 3, 1e-15);          // (2 + 10 + 18) ms / 3
  EXPECT_NEAR(s.t_success_mean_s, 0.012 / 2, 1e-15);  // (2 + 10) ms / 2
  EXPECT_NEAR(s.t_hik_ms, 17.0 / 33, 1e-12);          // 17 ms over 33 solves
  EXPECT_NEAR(s.t_cs_ms, 3.3 / 32, 1e-12);            // 3.3 ms over 32 checks
  EXPECT_NEAR(s.t_cc_ms, 6.5 / 32, 1e-12);            // 6.5 ms over 32 checks
  EXPECT_NEAR(s.iterations_mean, 10.0, 1e-12);        // 30 / 3
  EXPECT_NEAR(s.iterations_eq23, 10.0 / (17.0 / 33 + 3.3 / 32 + 6.5 / 32), 1e-9);
  EXPECT_NEAR(s.iterations_per_s, 30 / 0.030, 1e-9);
  EXPECT_NEAR(s.success_rate, 200.0 / 3, 1e-12);
  EXPECT_NEAR(s.fail_cc_pct, 100.0 * 24 / 26, 1e-12);  // 24 collisions over 26 failed
  EXPECT_NEAR(s.fail_cs_pct, 100.0 * 4 / 26, 1e-12);   // 4 unstable over 26 failed
  EXPECT_EQ(computeStats({}).calls, 0);
}

}  // namespace
}  // namespace nspg
