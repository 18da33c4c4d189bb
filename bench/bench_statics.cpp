// One centroidal-statics solve (paper Eq. 14) per iteration, for each QP backend, on a
// CENTAURO-like stance (four wheel points) and a Talos-like one (two feet, optionally two hands
// on a wall). The CoM moves a little at every iteration, as it does between NSPG iterations,
// so warm starts count; the "cold" variants disable the warm start.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "nspg/statics/centroidal_statics.hpp"

namespace {

using nspg::CentroidalStatics;
using nspg::Contact;
using nspg::ContactType;
using nspg::QpBackend;
using nspg::Stance;
using nspg::StaticsOptions;

Contact contact(const std::string& frame, ContactType type, const Eigen::Vector3d& p,
                const Eigen::Quaterniond& q, double mu) {
  Contact c;
  c.frame = frame;
  c.type = type;
  c.position = p;
  c.orientation = q;
  c.friction = mu;
  if (type == ContactType::Surface) c.half_size = Eigen::Vector2d(0.1, 0.05);
  return c;
}

struct Case {
  double mass;
  Stance stance;
  Eigen::Vector3d com;
};

// CENTAURO: 117 kg on its four wheel contacts, CoM 0.7 m above their centre.
Case centauro() {
  Case k{117.0, {}, Eigen::Vector3d(0.0, 0.0, 0.7)};
  int i = 1;
  for (double x : {0.35, -0.35})
    for (double y : {0.35, -0.35})
      k.stance.contacts.push_back(contact("contact_" + std::to_string(i++), ContactType::Point,
                                          Eigen::Vector3d(x, y, 0.0),
                                          Eigen::Quaterniond::Identity(), 0.5));
  return k;
}

// Talos: 93 kg on two 0.2 x 0.1 m soles at y = ±0.085; with hands, two points on a wall
// 0.5 m ahead (normal −x) and the CoM leaning towards it.
Case talos(bool hands) {
  Case k{93.0, {}, Eigen::Vector3d(hands ? 0.12 : 0.0, 0.0, 0.87)};
  for (double y : {0.085, -0.085})
    k.stance.contacts.push_back(contact(y > 0 ? "left_sole_link" : "right_sole_link",
                                        ContactType::Surface, Eigen::Vector3d(0.0, y, 0.0),
                                        Eigen::Quaterniond::Identity(), 0.6));
  if (hands) {
    const Eigen::Quaterniond wall(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
    for (double y : {0.3, -0.3})
      k.stance.contacts.push_back(contact(y > 0 ? "gripper_left" : "gripper_right",
                                          ContactType::Point, Eigen::Vector3d(0.5, y, 1.1), wall,
                                          0.6));
  }
  return k;
}

void solveRepeatedly(benchmark::State& state, Case k, QpBackend backend, bool warm) {
  StaticsOptions options;
  options.backend = backend;
  options.qp.warm_start = warm;
  CentroidalStatics statics(k.mass, options);
  statics.solve(k.stance, k.com);  // sizes the workspace of this contact layout
  long iteration = 0, stable = 0;
  for (auto _ : state) {
    // A CoM wandering by up to ±5 mm around its nominal place.
    const double t = 0.37 * static_cast<double>(iteration++);
    const Eigen::Vector3d com =
        k.com + 0.005 * Eigen::Vector3d(std::sin(t), std::cos(1.3 * t), 0.2 * std::sin(0.7 * t));
    const nspg::StaticsResult& r = statics.solve(k.stance, com);
    benchmark::DoNotOptimize(r.force_residual);
    stable += r.stable;
  }
  state.counters["stable"] =
      benchmark::Counter(static_cast<double>(stable) / static_cast<double>(iteration));
}

void registerAll() {
  struct {
    const char* name;
    Case (*make)();
  } cases[] = {{"centauro_4pts", [] { return centauro(); }},
               {"talos_2feet", [] { return talos(false); }},
               {"talos_2feet_2hands", [] { return talos(true); }}};
  for (const auto& c : cases)
    for (QpBackend b : {QpBackend::QpOases, QpBackend::ProxQp, QpBackend::Eiquadprog})
      for (bool warm : {true, false}) {
        const std::string name =
            std::string("statics/") + c.name + "/" + nspg::toString(b) + (warm ? "/warm" : "/cold");
        benchmark::RegisterBenchmark(name.c_str(), solveRepeatedly, c.make(), b, warm)
            ->Unit(benchmark::kMicrosecond)
            ->Repetitions(5)
            ->ReportAggregatesOnly(true);
      }
}

}  // namespace

int main(int argc, char** argv) {
  // Google Benchmark 1.7 (Debian's) reads --benchmark_min_time as a plain number of seconds;
  // 1.8 writes it "0.1s". Accept both.
  const std::string flag = "--benchmark_min_time=";
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind(flag, 0) == 0 && arg.size() > flag.size() && arg.back() == 's')
      argv[i][arg.size() - 1] = '\0';
  }
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
