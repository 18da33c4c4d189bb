#include "nspg/generator/sequence.hpp"

#include <algorithm>

namespace nspg {
namespace {

bool containsAll(const Stance& big, const Stance& small) {
  for (const auto& c : small.contacts) {
    const bool found = std::any_of(big.contacts.begin(), big.contacts.end(),
                                   [&](const Contact& b) { return b.frame == c.frame; });
    if (!found) return false;
  }
  return true;
}

}  // namespace

Stance stabilityStance(const Stance& previous, const Stance& current) {
  if (previous.size() + 1 == current.size() && containsAll(current, previous)) return previous;
  if (current.size() + 1 == previous.size() && containsAll(previous, current)) return current;
  return current;
}

SequenceStats computeStats(const std::vector<PostureResult>& results) {
  SequenceStats s;
  s.calls = static_cast<int>(results.size());
  if (results.empty()) return s;
  double t = 0, t_ok = 0, t_ik = 0, t_cs = 0, t_cc = 0;
  long n_ik = 0, n_cs = 0, n_cc = 0, iters = 0, ok = 0, fail_cc = 0, fail_cs = 0, failed = 0;
  for (const auto& r : results) {
    t += r.time_s;
    if (r.success) {
      t_ok += r.time_s;
      ++ok;
    }
    t_ik += r.ik_time_s;
    t_cs += r.cs_time_s;
    t_cc += r.cc_time_s;
    n_ik += r.ik_calls;
    n_cs += r.cs_calls;
    n_cc += r.cc_calls;
    iters += r.iterations;
    fail_cc += r.failures.collision;
    fail_cs += r.failures.stability;
    failed += r.failures.failed_candidates;
  }
  const double n = static_cast<double>(results.size());
  s.t_mean_s = t / n;
  s.t_success_mean_s = ok ? t_ok / static_cast<double>(ok) : 0.0;
  s.t_hik_ms = n_ik ? 1e3 * t_ik / static_cast<double>(n_ik) : 0.0;
  s.t_cs_ms = n_cs ? 1e3 * t_cs / static_cast<double>(n_cs) : 0.0;
  s.t_cc_ms = n_cc ? 1e3 * t_cc / static_cast<double>(n_cc) : 0.0;
  s.iterations_mean = static_cast<double>(iters) / n;
  const double per_iteration_ms = s.t_hik_ms + s.t_cs_ms + s.t_cc_ms;
  s.iterations_eq23 = per_iteration_ms > 0 ? 1e3 * s.t_mean_s / per_iteration_ms : 0.0;
  s.iterations_per_s = t > 0 ? static_cast<double>(iters) / t : 0.0;
  s.success_rate = 100.0 * static_cast<double>(ok) / n;
  s.fail_cc_pct = failed ? 100.0 * static_cast<double>(fail_cc) / static_cast<double>(failed) : 0.0;
  s.fail_cs_pct = failed ? 100.0 * static_cast<double>(fail_cs) / static_cast<double>(failed) : 0.0;
  return s;
}

SequenceResult generateSequence(Generator& generator, const std::vector<Stance>& stances,
                                const Eigen::VectorXd& q_start, const SequenceProgress& progress,
                                const CancellationToken* cancel) {
  SequenceResult out;
  Eigen::VectorXd seed = q_start, dq;
  for (std::size_t i = 0; i < stances.size(); ++i) {
    const Stance stab = i == 0 ? stances[0] : stabilityStance(stances[i - 1], stances[i]);
    PostureResult r = generator.generate(stances[i], seed, &stab, cancel);
    out.stability_stances.push_back(stab);
    difference(generator.robot(), seed, r.q, dq);
    out.displacement.push_back(dq.norm());
    if (r.success) seed = r.q;
    if (progress) progress(i, r);
    out.postures.push_back(std::move(r));
  }
  out.stats = computeStats(out.postures);
  return out;
}

}  // namespace nspg
