// Hard single-call problems (examples/hard/): deep collisions and balance far from the nominal
// posture, each with a witness posture that proves it feasible. Two modes:
//   bench_hard --make DIR   builds the problems from the robots' own data (their SRDF postures,
//                           candidate contact frames, geometry bounds) and writes DIR/NAME.yaml;
//                           searches a witness (directed, then paper; seeds 1-5, 20,000
//                           iterations, no timeout), re-checks it and writes DIR/NAME.witness.yaml
//                           (the same problem with q the witness: `nspg check` passes it)
//   bench_hard [DIR]        for each DIR/NAME.yaml (default examples/hard): the paper's strategy
//                           against the directed one, seeds 1..10 at T = 0.5 s, side by side;
//                           and each witness checked with the torque limits on.

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/generator/posture_check.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/robot_catalog.hpp"
#include "nspg/run/problem_run.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

using nspg::bench_stats::median;

namespace {
using namespace nspg;

std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(9) << v;
  return o.str();
}

std::string list(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (int i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

struct BoxSpec {
  std::string name;
  Eigen::Vector3d centre, size;
};

/// A hard problem as built from a robot: its name, comment, stance, obstacles beside the floor.
struct Hard {
  std::string name, comment, robot, posture;
  std::vector<FrameSpec> frames;
  Stance stance;
  double floor = 0;
  std::vector<BoxSpec> boxes;
};

std::string problemYaml(const Hard& h, const std::string& q) {
  std::ostringstream o;
  for (std::istringstream c(h.comment); !c.eof();) {
    std::string line;
    std::getline(c, line);
    o << "# " << line << "\n";
  }
  o << "robot:\n  name: " << h.robot << "\n";
  if (!h.frames.empty()) {
    o << "  frames:\n";
    for (const auto& f : h.frames)
      o << "    " << f.name << ": {parent: " << f.parent
        << ", position: " << list(f.placement.translation()) << "}\n";
  }
  o << "q: " << q << "\nstance:\n";
  for (const auto& c : h.stance.contacts) {
    o << "  - {frame: " << c.frame << ", type: " << toString(c.type)
      << ", position: " << list(c.position) << ", quaternion: "
      << list(Eigen::Vector4d(c.orientation.x(), c.orientation.y(), c.orientation.z(),
                              c.orientation.w()))
      << ", friction: " << num(c.friction);
    if (c.type == ContactType::Surface) o << ", half_size: " << list(c.half_size);
    if (c.upright) o << ", upright: true";
    o << "}\n";
  }
  o << "environment:\n  - {name: floor, type: halfspace, position: [0, 0, " << num(h.floor)
    << "]}\n";
  for (const auto& b : h.boxes)
    o << "  - {name: " << b.name << ", type: box, position: " << list(b.centre)
      << ", size: " << list(b.size) << "}\n";
  o << "parameters: {timeout: 0.5, seed: 1}\n";
  return o.str();
}

/// The robot by name with the ground frames its candidates need, its default posture's
/// candidates on a level floor.
Hard standing(const std::string& robot, const std::string& name) {
  Hard h;
  h.name = name;
  h.robot = robot;
  const Robot probe(robotSource(robot));
  h.frames = groundFrames(contactCandidates(probe, probe.defaultPosture()));
  RobotSource src = robotSource(robot);
  src.frames = h.frames;
  const Robot m(src);
  h.posture = m.referencePostures().front().name;
  const FlatGroundStance s = flatGroundStance(contactCandidates(m, m.defaultPosture()));
  h.stance = s.stance;
  h.floor = s.floor_height;
  return h;
}

/// The robot's world bounds over the links whose names contain one of `parts` (all: empty).
Eigen::AlignedBox3d bounds(const std::string& robot, const std::vector<FrameSpec>& frames,
                           const std::vector<std::string>& parts = {}) {
  RobotSource src = robotSource(robot);
  src.frames = frames;
  const Robot m(src);
  const Environment env;
  CollisionChecker checker(m, env);
  RobotData d(m);
  forwardKinematics(m, d, m.defaultPosture());
  Eigen::AlignedBox3d box;
  for (int l = 0; l < static_cast<int>(m.collision().links().size()); ++l) {
    bool take = parts.empty();
    for (const auto& p : parts)
      take =
          take || m.collision().links()[static_cast<std::size_t>(l)].find(p) != std::string::npos;
    if (take) box.extend(checker.linkBounds(d, l));
  }
  return box;
}

std::vector<Hard> makeProblems() {
  std::vector<Hard> out;
  for (const std::string robot : {"go1", "anymal", "solo12"}) {
    Hard h = standing(robot, robot + "_low_ceiling");
    const auto b = bounds(robot, h.frames);
    const double bottom = b.max().z() - 0.08;
    h.boxes.push_back({"ceiling", Eigen::Vector3d(b.center().x(), b.center().y(), bottom + 0.05),
                       Eigen::Vector3d(3, 3, 0.1)});
    h.comment = robot + " at '" + h.posture +
                "' under a ceiling 8 cm below the top of its standing geometry: it must crouch.\n"
                "Made by bench_hard --make; a witness in " +
                h.name + ".witness.yaml.";
    out.push_back(h);
  }
  {
    Hard h = standing("centauro", "centauro_wheels_in_corridor");
    h.posture = "homing_balanced";
    for (auto& c : h.stance.contacts) c.position.y() = std::clamp(c.position.y(), -0.22, 0.22);
    h.boxes.push_back({"wall_left", Eigen::Vector3d(0, 0.45, 0.9), Eigen::Vector3d(4, 0.2, 1.8)});
    h.boxes.push_back({"wall_right", Eigen::Vector3d(0, -0.45, 0.9), Eigen::Vector3d(4, 0.2, 1.8)});
    h.comment =
        "CENTAURO from its SRDF posture 'homing_balanced' with its wheels placed inside the\n"
        "paper's 0.7 m corridor (|y| <= 0.22 m): its legs and arms start deep in the walls.\n"
        "Made by bench_hard --make; a witness in " +
        h.name + ".witness.yaml.";
    out.push_back(h);
  }
  {
    Hard h = standing("talos", "talos_arm_through_wall");
    const auto body = bounds("talos", h.frames, {"torso", "base", "leg"});
    const auto arm = bounds("talos", h.frames, {"arm_left", "gripper_left"});
    const double face = std::max(body.max().y() + 0.02, arm.max().y() - 0.10);
    h.boxes.push_back({"wall", Eigen::Vector3d(0, face + 0.1, 1.0), Eigen::Vector3d(2, 0.2, 2.0)});
    h.comment = "Talos at 'half_sitting' beside a wall whose face cuts its left arm (the arm " +
                num(std::round(100 * (arm.max().y() - face))) +
                " cm into it).\nMade by bench_hard --make; a witness in " + h.name +
                ".witness.yaml.";
    out.push_back(h);
  }
  {
    Hard h = standing("talos", "talos_low_shelf");
    const auto b = bounds("talos", h.frames);
    const double bottom = b.max().z() - 0.10;
    h.boxes.push_back({"shelf", Eigen::Vector3d(b.center().x(), b.center().y(), bottom + 0.025),
                       Eigen::Vector3d(1.2, 1.2, 0.05)});
    h.comment =
        "Talos at 'half_sitting' with its head and shoulders 10 cm inside a shelf board above\n"
        "it: it must crouch under it. Made by bench_hard --make; a witness in " +
        h.name + ".witness.yaml.";
    out.push_back(h);
  }
  {
    Hard h = standing("talos", "talos_single_stance_small_foot");
    // The left sole alone, a 10 cm x 5 cm foot: the CoM must move over it.
    Stance one;
    for (const auto& c : h.stance.contacts)
      if (c.frame.find("left") != std::string::npos) one.contacts.push_back(c);
    one.contacts.at(0).half_size = Eigen::Vector2d(0.05, 0.025);
    h.stance = one;
    h.comment =
        "Talos at 'half_sitting' on its left sole alone, the sole 10 cm x 5 cm: the CoM must\n"
        "move 8.5 cm sideways over it. Made by bench_hard --make; a witness in " +
        h.name + ".witness.yaml.";
    out.push_back(h);
  }
  return out;
}

int make(const fs::path& dir) {
  fs::create_directories(dir);
  for (const Hard& h : makeProblems()) {
    const fs::path problem = dir / (h.name + ".yaml");
    std::ofstream(problem) << problemYaml(h, h.posture);
    const LoadedProblem l = loadProblem(problem.string());
    PostureResult found;
    std::string how;
    for (const auto strategy : {SearchStrategy::Directed, SearchStrategy::Paper}) {
      for (std::uint64_t seed = 1; seed <= 5 && !found.success; ++seed) {
        NSPGParameters p = l.file.parameters;
        p.strategy = strategy;
        p.seed = seed;
        p.timeout = 0;
        p.max_iterations = 20000;
        PostureGenerator gen(*l.robot, l.environment.get(), p);
        found = gen.generate(l.file.stance, l.q);
        if (found.success) how = std::string(toString(strategy)) + ", seed " + std::to_string(seed);
      }
      if (found.success) break;
    }
    const PostureCheck c =
        checkPosture(*l.robot, l.environment.get(), l.file.stance, l.file.stance, found.q);
    if (!found.success || !c.feasible) {
      std::cout << h.name << ": no witness found (" << found.message << ")\n";
      continue;
    }
    Hard w = h;
    w.comment = "A witness of " + h.name + ".yaml (found by the " + how +
                " search, 20,000 iterations): `nspg check` passes it.";
    std::ofstream(dir / (h.name + ".witness.yaml")) << problemYaml(w, list(found.q));
    std::cout << h.name << ": witness (" << how << ", " << found.iterations << " iterations)\n";
  }
  return 0;
}

int bench(const fs::path& dir, int seeds) {
  std::vector<fs::path> problems;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (e.path().extension() == ".yaml" && n.find(".witness.") == std::string::npos)
      problems.push_back(e.path());
  }
  std::sort(problems.begin(), problems.end());
  std::cout << "| problem | strategy | found (T = 0.5 s) | t̄ (ms, successes) | median t (ms) | "
               "median iterations |\n|---|---|---|---|---|---|\n";
  for (const auto& path : problems) {
    const LoadedProblem l = loadProblem(path.string());
    for (const auto strategy : {SearchStrategy::Paper, SearchStrategy::Directed}) {
      int found = 0;
      double sum = 0;
      std::vector<double> t, it;
      for (int seed = 1; seed <= seeds; ++seed) {
        NSPGParameters p = l.file.parameters;
        p.strategy = strategy;
        p.seed = static_cast<std::uint64_t>(seed);
        p.timeout = 0.5;
        p.max_iterations = -1;
        PostureGenerator gen(*l.robot, l.environment.get(), p);
        const auto t0 = Clock::now();
        const PostureResult r = gen.generate(l.file.stance, l.q);
        const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
        t.push_back(dt);
        it.push_back(static_cast<double>(r.iterations));
        if (r.success) ++found, sum += dt;
      }
      std::cout << "| " << path.stem().string() << " | " << toString(strategy) << " | " << found
                << "/" << seeds << " | " << std::fixed << std::setprecision(1)
                << (found ? 1000 * sum / found : 0.0) << " | " << 1000 * median(t) << " | "
                << std::setprecision(0) << median(it) << " |\n"
                << std::flush;
    }
  }
  std::cout << "\n| witness | feasible | worst joint torque / effort limit |\n|---|---|---|\n";
  for (const auto& path : problems) {
    const fs::path witness = dir / (path.stem().string() + ".witness.yaml");
    if (!fs::exists(witness)) {
      std::cout << "| " << path.stem().string() << " | (no witness) | |\n";
      continue;
    }
    const LoadedProblem l = loadProblem(witness.string());
    PostureCheckOptions o = l.file.parameters.check;
    const PostureCheck c =
        checkPosture(*l.robot, l.environment.get(), l.file.stance, l.file.stance, l.q, o);
    std::cout << "| " << path.stem().string() << " | " << (c.feasible ? "yes" : "NO") << " | "
              << std::setprecision(2) << c.torque_ratio << " (" << c.torque_joint << ") |\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path dir = fs::path(NSPG_SOURCE_DIR) / "examples" / "hard";
  int seeds = 10;
  bool making = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--make")
      making = true;
    else if (a == "--seeds" && i + 1 < argc)
      seeds = std::max(1, std::atoi(argv[++i]));
    else
      dir = a;
  }
  try {
    return making ? make(dir) : bench(dir, seeds);
  } catch (const std::exception& e) {
    std::cerr << "bench_hard: " << e.what() << "\n";
    return 1;
  }
}
