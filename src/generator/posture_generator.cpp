#include "nspg/posture_generator.hpp"

#include "generator/empty_environment.hpp"
#include "generator/search.hpp"

namespace nspg {

using search::CandidateState;

struct PostureGenerator::Impl {
  Impl(const RobotModel& r, const Environment* e, const NSPGParameters& p)
      : robot(r),
        env(e ? e : &emptyEnvironment()),
        params(p),
        ik(r, p.ik),
        checker(r, *env, p.check.collision),
        statics(r.mass(), p.check.statics),
        final_check(r, env, p.check),
        data(r),
        nu(r.nv()),
        v(r.nv()),
        q_new(r.nq()),
        constrained(r.chains().size(), 0) {
    current.chain_colliding.assign(r.chains().size(), 0);
    next.chain_colliding.assign(r.chains().size(), 0);
  }

  double uniform(double lo, double hi) { return search::uniform(rng, lo, hi); }

  /// Chains holding the parent link of an active contact's frame (DESIGN.md, Chains).
  void markConstrainedChains(const Stance& stance) {
    const auto& chains = robot.chains();
    for (std::size_t c = 0; c < chains.size(); ++c) {
      constrained[c] = 0;
      for (const auto& contact : stance.contacts) {
        const int f = robot.frameId(contact.frame);
        const std::string a = robot.frameLink(f), b = robot.parentLink(f);
        for (const auto& l : chains[c].links)
          if (l == a || l == b) constrained[c] = 1;
      }
    }
  }

  /// Collisions (with the colliding chains) and stability of the candidate q into `st`.
  void evaluate(const Eigen::VectorXd& q, bool met, CandidateState& st, PostureResult& out) {
    search::evaluate(checker, statics, robot, data, *stance, *stab, q, met, &report, st, out);
  }

  bool baseNeeded(const CandidateState& s) const {
    if (!s.stable || s.base_colliding) return true;
    for (std::size_t c = 0; c < constrained.size(); ++c)
      if (s.chain_colliding[c] && constrained[c]) return true;
    return false;
  }

  void randomBase() {
    for (int k = 0; k < 3; ++k)
      nu[k] = uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
    nu.segment<3>(3).setZero();  // no base rotation
  }

  void randomChain(std::size_t c) {
    const auto& vmax = robot.velocityLimits();
    for (int k : robot.chains()[c].v_indices) nu[k] = uniform(-vmax[k], vmax[k]);
  }

  void zeroChain(std::size_t c) {
    for (int k : robot.chains()[c].v_indices) nu[k] = 0.0;
  }

  /// Lines 11–23: ν from the colliding chains and the stability of the candidate.
  void initialVelocity(const CandidateState& s) {
    nu.setZero();
    for (std::size_t c = 0; c < constrained.size(); ++c)
      if (s.chain_colliding[c] && !constrained[c]) randomChain(c);
    if (baseNeeded(s)) randomBase();
  }

  /// §5.4: C_more gets random components (Eq. 19a), C_less loses its own (19b); a base
  /// velocity is added when stability is lost (20a–b) and removed when nothing needs it (20c).
  void updateVelocity(const CandidateState& was, const CandidateState& now) {
    for (std::size_t c = 0; c < constrained.size(); ++c) {
      if (constrained[c]) continue;
      if (now.chain_colliding[c] && !was.chain_colliding[c]) randomChain(c);
      if (!now.chain_colliding[c] && was.chain_colliding[c]) zeroChain(c);
    }
    const bool base_active = nu.head<3>().squaredNorm() > 0;
    if (was.stable && !now.stable) {
      for (int k = 0; k < 3; ++k)
        nu[k] += uniform(-params.base_velocity_bound[k], params.base_velocity_bound[k]);
    } else if (baseNeeded(now) && !base_active) {
      randomBase();
    } else if (!baseNeeded(now)) {
      nu.head<3>().setZero();
    }
  }

  void integrate(const Eigen::VectorXd& q_old, Eigen::VectorXd& q_out) {
    search::integrateVelocity(robot, nu, params.dt, q_old, v, q_out);
  }
  void solved(const IKResult&) {}
  void describe(std::ostream&) const {}

  const RobotModel& robot;
  const Environment* env;
  NSPGParameters params;
  HierarchicalIK ik;
  CollisionChecker checker;
  CentroidalStatics statics;
  PostureChecker final_check;  ///< its own objects, apart from the search's
  RobotData data;
  std::mt19937_64 rng;
  Eigen::VectorXd nu, v, q_old, q_pose, seed, q_new;
  std::vector<char> constrained;
  CandidateState current, next;
  CollisionReport report;
  const Stance* stance = nullptr;  ///< of the current generate()
  const Stance* stab = nullptr;
};

PostureGenerator::PostureGenerator(const RobotModel& robot, const Environment* environment,
                                   const NSPGParameters& parameters)
    : impl_(std::make_unique<Impl>(robot, environment, parameters)) {}

PostureGenerator::~PostureGenerator() = default;

const RobotModel& PostureGenerator::robot() const { return impl_->robot; }
const NSPGParameters& PostureGenerator::parameters() const { return impl_->params; }
NSPGParameters& PostureGenerator::parameters() { return impl_->params; }

PostureResult PostureGenerator::generate(const Stance& stance, const Eigen::VectorXd& q_prev,
                                         const Stance* stability_stance) {
  Impl& s = *impl_;
  const NSPGParameters& p = s.params;
  const Stance& stab = stability_stance ? *stability_stance : stance;
  validateStance(stance, s.robot);
  validateStance(stab, s.robot);
  validateConfiguration(s.robot, q_prev, "NSPG seed q_{i-1}");
  s.rng.seed(p.seed);
  s.markConstrainedChains(stance);
  s.ik.options() = p.ik;
  s.ik.options().eps_position = p.check.eps_position;
  s.ik.options().eps_orientation = p.check.eps_orientation;

  s.stance = &stance;
  s.stab = &stab;
  return search::run(s, stance, stab, q_prev, p);
}

}  // namespace nspg
