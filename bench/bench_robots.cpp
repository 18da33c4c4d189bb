// Every legged robot of example-robot-data (and COMAN+, `cogimon`): its default posture on
// flat ground, contacts at its candidate contact frames (its own foot frames; a ball foot's
// contact where its ball touches; ground frames added where the tool asks for them, G1's
// ankles), one `generate` call per seed at default parameters, on a half-space floor
// and on a scanned floor (random samples, 3 mm noise, 2 cm cells). Caches warm: each robot is
// loaded once before timing. Medians over the seeds.
// Usage: bench_robots [--seeds N] [ROBOT...]

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "../tests/legged_robots.hpp"
#include "bench_stats.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using nspg::bench_stats::median;

namespace {

struct Row {
  std::string robot, floor;
  int found = 0, calls = 0;
  double t_med = 0, t_max = 0, it_med = 0;
};

Row measure(const nspg::Robot& m, const nspg::Environment& env, const nspg::FlatGroundStance& s,
            const std::string& floor, int seeds) {
  Row row{m.name(), floor};
  std::vector<double> times, iterations;
  for (int seed = 1; seed <= seeds; ++seed) {
    nspg::NSPGParameters p;  // defaults: T = 0.5 s
    p.seed = static_cast<std::uint64_t>(seed);
    nspg::PostureGenerator gen(m, &env, p);
    const auto t0 = Clock::now();
    const nspg::PostureResult r = gen.generate(s.stance, m.defaultPosture());
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    iterations.push_back(static_cast<double>(r.iterations));
    row.found += r.success ? 1 : 0;
    ++row.calls;
  }
  row.t_med = median(times);
  row.t_max = *std::max_element(times.begin(), times.end());
  row.it_med = median(iterations);
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  std::vector<nspg::RobotSource> sources;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seeds" && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else
      sources.push_back(nspg::robotSource(a));
  }
  if (sources.empty()) {
    for (const char* name : nspg::test::kLeggedRobots) sources.push_back(nspg::robotSource(name));
    sources.push_back(nspg::robotSource("cogimon"));
  }
  const fs::path tmp = fs::temp_directory_path() / "nspg-bench-robots";
  fs::create_directories(tmp);
  std::cout
      << "| robot | floor | contacts | found | median t (ms) | max t (ms) | median iterations |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (auto source : sources) {
    const nspg::Robot probe(source);
    for (const auto& f : nspg::groundFrames(nspg::contactCandidates(probe, probe.defaultPosture())))
      source.frames.push_back(f);
    const nspg::Robot m(source);
    const auto candidates = nspg::contactCandidates(m, m.defaultPosture());
    const nspg::FlatGroundStance s = nspg::flatGroundStance(candidates);
    std::string kinds;
    for (const auto& c : candidates)
      kinds += std::string(kinds.empty() ? "" : "+") + toString(c.kind) +
               (c.ball_radius > 0 ? " (ball)" : "");

    nspg::Environment plane;
    nspg::Obstacle floor;
    floor.name = "floor";
    floor.type = nspg::ObstacleType::HalfSpace;
    floor.pose.translation().z() = s.floor_height;
    plane.add(floor);

    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = lo;
    if (!s.stance.contacts.empty()) lo = hi = s.stance.contacts[0].position.head<2>();
    for (const auto& c : s.stance.contacts) {
      lo = lo.cwiseMin(c.position.head<2>());
      hi = hi.cwiseMax(c.position.head<2>());
    }
    nspg::Environment scan;
    nspg::Obstacle cloud;
    cloud.name = "scan";
    cloud.type = nspg::ObstacleType::PointCloud;
    cloud.file =
        nspg::test::writeScannedFloor((tmp / (m.name() + ".xyz")).string(), lo.array() - 0.6,
                                      hi.array() + 0.6, s.floor_height, 7);
    cloud.resolution = 0.02;
    scan.add(nspg::withPointCloud(cloud));

    for (const Row& r :
         {measure(m, plane, s, "half-space", seeds), measure(m, scan, s, "scan", seeds)})
      std::cout << "| " << r.robot << " | " << r.floor << " | " << kinds << " | " << r.found << "/"
                << r.calls << " | " << std::fixed << std::setprecision(2) << 1000 * r.t_med << " | "
                << 1000 * r.t_max << " | " << std::setprecision(0) << r.it_med << " |\n"
                << std::flush;
  }
  fs::remove_all(tmp);
  return 0;
}
