// One solveIK from a neighbouring seed and one IK step, on CENTAURO (four wheel points) and
// Talos (two feet surfaces), for each QP backend. t̄_HIK in the paper is the time of a whole
// solveIK call; the time per step and the steps per call are reported beside it.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>

#include "nspg/ik/hierarchical_ik.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace {

using nspg::ContactType;

const nspg::RobotModel& robot(const std::string& name) {
  static const nspg::RobotModel centauro(nspg::robotSource("centauro"));
  static const nspg::RobotModel talos(nspg::robotSource("talos"));
  return name == "centauro" ? centauro : talos;
}

struct Problem {
  nspg::Stance stance;
  Eigen::VectorXd q0;
  std::vector<Eigen::VectorXd> seeds;  ///< neighbours of q0: base 1 cm / 0.02 rad, joints 0.02 rad
};

Problem problem(const std::string& name, bool bound_active) {
  const auto& m = robot(name);
  Problem p;
  p.q0 = m.defaultPosture();
  nspg::RobotData d(m);
  nspg::forwardKinematics(m, d, p.q0);
  const std::vector<std::pair<std::string, ContactType>> frames =
      name == "centauro"
          ? std::vector<std::pair<std::string, ContactType>>{{"contact_1", ContactType::Point},
                                                             {"contact_2", ContactType::Point},
                                                             {"contact_3", ContactType::Point},
                                                             {"contact_4", ContactType::Point}}
          : std::vector<std::pair<std::string, ContactType>>{
                {"left_sole_link", ContactType::Surface},
                {"right_sole_link", ContactType::Surface}};
  for (const auto& [f, t] : frames) {
    nspg::Contact c;
    c.frame = f;
    c.type = t;
    const Eigen::Isometry3d T = nspg::framePlacement(m, d, m.frameId(f));
    c.position = T.translation();
    c.orientation = Eigen::Quaterniond(T.linear());
    c.half_size = {0.1, 0.05};
    p.stance.contacts.push_back(c);
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 32; ++i) {
    Eigen::VectorXd v(m.nv());
    for (int k = 0; k < m.nv(); ++k) v[k] = (k < 3 ? 0.01 : 0.02) * u(rng);
    Eigen::VectorXd s;
    nspg::integrate(m, p.q0, v, 1.0, s);
    if (bound_active) {  // one arm joint asked beyond its limit: the QP path
      const int iq = m.jointIdxQ()[name == "centauro" ? m.jointIndex("j_arm1_2")
                                                      : m.jointIndex("arm_left_2_joint")];
      s[iq] = m.lowerPositionLimits()[iq] - 0.1;
    }
    p.seeds.push_back(s);
  }
  return p;
}

void BM_SolveIK(benchmark::State& state, const std::string& name, nspg::QpBackend backend,
                bool bound_active) {
  const auto& m = robot(name);
  const Problem p = problem(name, bound_active);
  nspg::IKOptions o;
  o.backend = backend;
  nspg::HierarchicalIK ik(m, o);
  std::size_t i = 0;
  long steps = 0, calls = 0, converged = 0, qp = 0;
  for (auto _ : state) {
    const auto& s = p.seeds[i++ % p.seeds.size()];
    const auto& r = ik.solve(p.stance, s, s);
    steps += r.iterations;
    qp += r.qp_steps;
    converged += r.converged;
    ++calls;
  }
  state.counters["steps/call"] = static_cast<double>(steps) / calls;
  state.counters["qp_steps/call"] = static_cast<double>(qp) / calls;
  state.counters["converged"] = static_cast<double>(converged) / calls;
  state.counters["us/step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_OneIKStep(benchmark::State& state, const std::string& name, nspg::QpBackend backend,
                  bool bound_active) {
  const auto& m = robot(name);
  const Problem p = problem(name, bound_active);
  nspg::IKOptions o;
  o.backend = backend;
  o.max_iterations = 1;
  nspg::HierarchicalIK ik(m, o);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& s = p.seeds[i++ % p.seeds.size()];
    benchmark::DoNotOptimize(ik.solve(p.stance, s, s).q.data());
  }
}

#define NSPG_IK_BENCH(robot_name, backend, label)                                                  \
  BENCHMARK_CAPTURE(BM_SolveIK, robot_name##_##label, std::string(#robot_name), backend, false);   \
  BENCHMARK_CAPTURE(BM_SolveIK, robot_name##_##label##_bound, std::string(#robot_name), backend,   \
                    true);                                                                         \
  BENCHMARK_CAPTURE(BM_OneIKStep, robot_name##_##label, std::string(#robot_name), backend, false); \
  BENCHMARK_CAPTURE(BM_OneIKStep, robot_name##_##label##_bound, std::string(#robot_name), backend, \
                    true);

NSPG_IK_BENCH(centauro, nspg::QpBackend::QpOases, qpoases)
NSPG_IK_BENCH(centauro, nspg::QpBackend::ProxQp, proxqp)
NSPG_IK_BENCH(centauro, nspg::QpBackend::Eiquadprog, eiquadprog)
NSPG_IK_BENCH(talos, nspg::QpBackend::QpOases, qpoases)
NSPG_IK_BENCH(talos, nspg::QpBackend::ProxQp, proxqp)
NSPG_IK_BENCH(talos, nspg::QpBackend::Eiquadprog, eiquadprog)

}  // namespace

BENCHMARK_MAIN();
