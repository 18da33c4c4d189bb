#include "nspg/run/plan_scenario.hpp"

#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/planning/contact_planner.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/run/start_placement.hpp"
#include "run/result_header.hpp"

namespace nspg {

PlannerSpec planSpec(const Scenario& sc, const PlanOptions& o) {
  if (!sc.planner)
    throw Error(sc.path + ": no 'planner' and 'goal' to plan with (docs/planning.md)");
  PlannerSpec spec = *sc.planner;
  o.planner.apply(spec);
  return spec;
}

RunResult planScenario(const LoadedScenario& ls, const PlanOptions& o,
                       const PlanProgressCallback& progress, const CancellationToken* cancel) {
  const PlannerSpec spec = planSpec(ls.scenario, o);
  RunResult out = resultHeader(ls, o.run);
  PlannerSummary summary;
  summary.planner = spec.planner;
  summary.motion = toString(spec.motion);
  summary.goal = spec.goal;
  summary.max_calls = spec.max_calls;
  summary.time_limit = spec.time_limit;
  summary.call_iterations = spec.call_iterations;
  ContactPlanner planner(ls.robot, &ls.environment, spec, out.parameters, o.run.method,
                         constrainedIKOptions(o.run));
  try {
    out.start_placed = placeStart(ls.robot, &ls.environment, planner.startStance(ls.q_start),
                                  ls.q_start, out.parameters.check);
  } catch (const Error& e) {  // a start the planner can't begin from: name the file
    throw Error(ls.scenario.path + ":" + std::to_string(ls.scenario.planner_line) +
                ": key 'planner': " + e.what());
  }
  const Eigen::VectorXd& q_start = out.start_placed->q;
  std::vector<PostureResult> calls;
  for (int rep = 0; rep < out.repetitions; ++rep) {
    const std::uint64_t seed = out.seed + static_cast<std::uint64_t>(rep);
    PlanResult plan;
    try {
      plan = planner.plan(q_start, seed, cancel,
                          [&](const PlannerStats& stats, const PostureResult& r) {
                            if (progress) progress({rep, out.repetitions, &stats, &r});
                          });
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {  // a start the planner can't begin from: name the file
      throw Error(ls.scenario.path + ":" + std::to_string(ls.scenario.planner_line) +
                  ": key 'planner': " + e.what());
    }
    if (plan.cancelled || (cancel && cancel->cancelled()))
      throw Cancelled(cancel ? cancel->signal() : 0);
    PlannerRun run;
    run.repetition = rep;
    run.seed = seed;
    run.stats = plan.stats;
    run.path_postures = plan.path.size();
    run.tree = std::move(plan.tree);
    summary.runs.push_back(run);
    Eigen::VectorXd q_prev = q_start, dq;
    for (std::size_t i = 0; i < plan.path.size(); ++i) {
      PlanStep& step = plan.path[i];
      PostureRecord rec;
      rec.index = i;
      rec.repetition = rep;
      rec.seed = seed;
      difference(ls.robot, q_prev, step.result.q, dq);  // ‖q_i ⊖ q_{i−1}‖ (§4)
      rec.displacement = dq.norm();
      if (step.result.success) q_prev = step.result.q;
      rec.stance = std::move(step.stance);
      rec.stability_stance = std::move(step.stability_stance);
      rec.result = std::move(step.result);
      out.postures.push_back(std::move(rec));
    }
    calls.insert(calls.end(), plan.calls.begin(), plan.calls.end());
  }
  std::vector<PostureResult> path;
  for (const auto& p : out.postures) path.push_back(p.result);
  out.stats = computeStats(path);
  summary.calls = computeStats(calls);
  out.success = out.failed() == 0 && summary.goalReached();
  out.planner = std::move(summary);
  out.created = isoNow();
  return out;
}

}  // namespace nspg
