// NSPG iterations per second: CENTAURO on its wheels in a corridor of boxes 0.7 m wide (the
// paper's §6.2 scene) in a narrowed posture whose left hand is 4 cm into the left wall
// (examples/centauro_corridor.yaml), and the same robot caged (every candidate collides: the
// loop runs its whole budget).

#include <benchmark/benchmark.h>

#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace {

const nspg::Robot& centauro() {
  static const nspg::Robot m(nspg::robotSource("centauro"));
  return m;
}

Eigen::VectorXd onFloor() {
  Eigen::VectorXd q = centauro().referencePosture("homing_balanced");
  q[2] = 0.780628;
  return q;
}

/// The wheel contacts of q, on the floor.
nspg::Stance wheels(const Eigen::VectorXd& q) {
  const auto& m = centauro();
  nspg::RobotData d(m);
  nspg::forwardKinematics(m, d, q);
  nspg::Stance s;
  for (int i = 1; i <= 4; ++i) {
    nspg::Contact c;
    c.frame = "contact_" + std::to_string(i);
    c.position = nspg::framePlacement(m, d, m.frameId(c.frame)).translation();
    c.position.z() = 0;
    c.friction = 0.7;
    s.contacts.push_back(c);
  }
  return s;
}

nspg::Obstacle box(const std::string& name, const Eigen::Vector3d& c, const Eigen::Vector3d& size) {
  nspg::Obstacle o;
  o.name = name;
  o.pose.translation() = c;
  o.size = size;
  return o;
}

/// Argument 0: the paper's strategy (Algorithm 1, the figure); 1: the hybrid default.
nspg::SearchStrategy strategyOf(const benchmark::State& state) {
  return state.range(0) == 0 ? nspg::SearchStrategy::Paper : nspg::SearchStrategy::Hybrid;
}

/// Whole NSPG calls in the corridor (seed varies per call): t̄ and iterations per second.
void BM_NSPGCorridor(benchmark::State& state) {
  const nspg::ProblemFile problem =
      nspg::readProblemFile(std::string(NSPG_SOURCE_DIR) + "/examples/centauro_corridor.yaml");
  const auto env = nspg::problemEnvironment(problem);
  const auto& s = problem.stance;
  const Eigen::VectorXd q = nspg::problemConfiguration(problem, centauro());
  nspg::NSPGParameters p;
  p.timeout = 0.5;
  p.strategy = strategyOf(state);
  state.SetLabel(nspg::toString(p.strategy));
  nspg::PostureGenerator nspg(centauro(), &env, p);
  long iterations = 0, ok = 0, calls = 0;
  for (auto _ : state) {
    nspg.parameters().seed = static_cast<std::uint64_t>(calls);
    const auto r = nspg.generate(s, q);
    iterations += r.iterations;
    ok += r.success;
    ++calls;
  }
  state.counters["iterations/call"] = static_cast<double>(iterations) / calls;
  state.counters["success"] = static_cast<double>(ok) / calls;
  state.counters["iterations/s"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate);
}

/// A fixed budget of iterations on a caged robot: the cost of one NSPG iteration.
void BM_NSPGIterationCaged(benchmark::State& state) {
  nspg::Environment env;
  env.add(box("cage", {0.1, 0.0, 0.6}, {2.0, 2.0, 1.6}));
  nspg::NSPGParameters p;
  p.timeout = 0;
  p.max_iterations = 200;
  p.strategy = strategyOf(state);
  p.stuck_after = 0;  // the hybrid's pushes from the start: the cost of a directed iteration
  state.SetLabel(nspg::toString(p.strategy));
  nspg::PostureGenerator nspg(centauro(), &env, p);
  const Eigen::VectorXd q = onFloor();
  const auto s = wheels(q);
  long iterations = 0;
  for (auto _ : state) iterations += nspg.generate(s, q).iterations;
  state.counters["iterations/s"] =
      benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_NSPGCorridor)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NSPGIterationCaged)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
