#include "generator/search.hpp"

#include "generator/empty_environment.hpp"
#include "nspg/core/error.hpp"

namespace nspg::search {

SearchCore::SearchCore(const Robot& r, const Environment* e, const NSPGParameters& p,
                       const IKOptions& ik_options)
    : robot(r),
      env(e ? e : &emptyEnvironment()),
      params(p),
      ik(r, ik_options),
      checker(r, *env, p.check.collision),
      statics(r.mass(), p.check.statics),
      final_check(r, env, p.check),
      nu(r.nv()),
      v(r.nv()),
      q_new(r.nq()) {
  current.chain_colliding.assign(r.chains().size(), 0);
  next.chain_colliding.assign(r.chains().size(), 0);
}

void SearchCore::begin(const Stance& st, const Stance* stability_stance,
                       const Eigen::VectorXd& q_prev, const char* seed_name,
                       const IKOptions& ik_options, const CancellationToken* token) {
  // Files refuse an empty stance; a caller of the library (the bindings) may still pass one.
  if (st.contacts.empty()) throw Error("stance: no contact (a posture stands on at least one)");
  stance.emplace(robot, st);
  if (stability_stance && stability_stance != &st)
    stab.emplace(robot, *stability_stance);
  else
    stab.emplace(*stance);
  validateConfiguration(robot, q_prev, seed_name);
  impossible = env ? sinkingContact(robot, *env, params.check.collision, st) : std::string();
  rng.seed(params.seed);
  ik.options() = ik_options;
  ik.options().eps_position = params.check.eps_position;
  ik.options().eps_orientation = params.check.eps_orientation;
  cancel = token;
}

void SearchCore::evaluate(bool met, CollisionReport* report, CandidateState& s,
                          PostureResult& out) {
  s.contacts_met = met;
  const auto t0 = Clock::now();
  s.free = checker.isFree(ik.data(), stance->stance(), report);
  const auto t1 = Clock::now();
  if (report) {
    std::fill(s.chain_colliding.begin(), s.chain_colliding.end(), 0);
    for (int c : report->chains) s.chain_colliding[static_cast<std::size_t>(c)] = 1;
    s.base_colliding = report->base_colliding;
  }
  // With the effort limits on, the joint torques come from the IK's kinematics too, at
  // q_pose (the candidate run() took from the IK just before).
  const Eigen::Vector3d com = updateCenterOfMass(robot, ik.data());
  s.stable = (statics.options().torque_limits ? statics.solve(*stab, com, robot, ik.data(), q_pose)
                                              : statics.solve(*stab, com))
                 .stable;
  const auto t2 = Clock::now();
  out.cc_time_s += seconds(t0, t1);
  out.cs_time_s += seconds(t1, t2);
  ++out.cc_calls;
  ++out.cs_calls;
  if (!s.free) ++out.failures.collision;
  if (!s.stable) ++out.failures.stability;
  if (!s.free || !s.stable) ++out.failures.failed_candidates;
}

}  // namespace nspg::search
