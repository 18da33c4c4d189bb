// `nspg run SCENARIO --out DIR [--method nspg|constrained-ik] [--repetitions R] [--seed S]
// [--timeout T] [--max-iterations N] [--strict] [--quiet]`: one posture per stance of a
// scenario, repeated; a summary like the paper's Table 3; DIR/result.json written atomically.

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "atomic_file.hpp"
#include "commands.hpp"
#include "nspg/constrained_ik_generator.hpp"
#include "nspg/error.hpp"
#include "nspg/io/scenario.hpp"
#include "nspg/sequence.hpp"
#include "progress.hpp"
#include "result_json.hpp"
#include "viewer_output.hpp"

namespace fs = std::filesystem;

namespace nspg::cli {
namespace {

std::atomic<int> g_signal{0};
extern "C" void onSignal(int s) { g_signal = s; }

struct RunOptions {
  std::string scenario, out, method = "nspg";
  int repetitions = 0, limit = 0;
  long seed = -1, max_iterations = -2;
  double timeout = -1;
  bool strict = false, quiet = false;
};

std::string isoNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

void printSummary(const Scenario& sc, const RobotModel& robot, const std::string& method,
                  const NSPGParameters& p, const SequenceStats& s, int failed) {
  std::cout << std::fixed << "\n"
            << sc.name << ": " << robot.name() << ", " << sc.stances.size() << " stances x "
            << sc.repetitions << " repetition(s), method " << method << "\n\n"
            << "   dt     N    T [s]   t [s]     t_HIK [ms]  t_CS [ms]  t_CC [ms]  i       "
               "% success  %CC    %CS\n"
            << std::setprecision(3) << std::setw(7) << p.dt << std::setw(5) << p.reset_every
            << std::setw(8) << std::setprecision(2) << p.timeout << std::setprecision(4)
            << std::setw(10) << s.t_mean_s << std::setw(12) << s.t_hik_ms << std::setw(11)
            << s.t_cs_ms << std::setw(11) << s.t_cc_ms << std::setprecision(1) << std::setw(8)
            << s.iterations_mean << std::setw(11) << s.success_rate << std::setw(7) << s.fail_cc_pct
            << std::setw(7) << s.fail_cs_pct << "\n\n"
            << std::defaultfloat;
  std::cout << "t: mean time per call (Eq. 22); i: mean NSPG iterations per call; %CC / %CS: "
               "collision / stability failures per failed candidate (Table 2)\n";
  if (failed > 0)
    std::cout << failed << " posture(s) not found (see result.json 'message')\n";
  else
    std::cout << "every posture found\n";
}

int run(const RunOptions& o) {
  const Scenario sc = [&] {
    Scenario s = readScenarioFile(o.scenario);
    if (o.repetitions > 0) s.repetitions = o.repetitions;
    if (o.seed >= 0) s.seed = static_cast<std::uint64_t>(o.seed);
    if (o.max_iterations > -2) s.parameters.max_iterations = o.max_iterations;
    if (o.timeout >= 0) s.parameters.timeout = o.timeout;
    if (o.limit > 0 && static_cast<std::size_t>(o.limit) < s.stances.size()) {
      s.stances.resize(o.limit);
      s.stance_keys.resize(o.limit);
      s.stance_contact_lines.resize(o.limit);
    }
    return s;
  }();
  const RobotModel robot(sc.robot);
  for (const auto& w : robot.warnings()) std::cerr << "nspg: warning: " << w << "\n";
  const Eigen::VectorXd q_start = scenarioStart(sc, robot);
  validateScenarioStances(sc, robot);
  const Environment env = scenarioEnvironment(sc);
  const fs::path out_dir(o.out);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (!fs::is_directory(out_dir))
    throw Error(o.out + ": cannot create the output folder" + (ec ? ": " + ec.message() : ""));

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  Progress progress(sc.stances.size() * static_cast<std::size_t>(sc.repetitions), o.quiet);
  Json postures = Json::array();
  std::vector<PostureResult> all;
  int failed = 0;
  for (int rep = 0; rep < sc.repetitions; ++rep) {
    NSPGParameters p = sc.parameters;
    p.seed = sc.seed + static_cast<std::uint64_t>(rep);
    std::unique_ptr<PostureGenerator> nspg;
    std::unique_ptr<ConstrainedIKGenerator> cik;
    GenerateFunction generate;
    if (o.method == "nspg") {
      nspg = std::make_unique<PostureGenerator>(robot, &env, p);
      generate = [&](const Stance& st, const Eigen::VectorXd& q, const Stance* stab) {
        return nspg->generate(st, q, stab);
      };
    } else {
      cik = std::make_unique<ConstrainedIKGenerator>(robot, &env, p);
      generate = [&](const Stance& st, const Eigen::VectorXd& q, const Stance* stab) {
        return cik->generate(st, q, stab);
      };
    }
    const SequenceResult seq = generateSequence(
        robot, generate, sc.stances, q_start, [&](std::size_t i, const PostureResult& r) {
          progress.update(rep, sc.repetitions, i, sc.stances.size(), r.success, r.time_s,
                          r.iterations, r.message);
          if (g_signal)
            throw Error("interrupted (signal " + std::to_string(g_signal.load()) +
                        "): nothing written to " + o.out);
        });
    for (std::size_t i = 0; i < seq.postures.size(); ++i) {
      postures.push_back(postureJson(i, rep, p.seed, sc.stances[i], seq.stability_stances[i],
                                     seq.postures[i], seq.displacement[i]));
      if (!seq.postures[i].success) ++failed;
      all.push_back(seq.postures[i]);
    }
  }
  const SequenceStats stats = computeStats(all);

  Json j;
  j["nspg_version"] = NSPG_VERSION;
  j["scenario"] = {{"name", sc.name}, {"file", sc.path}, {"description", sc.description}};
  j["method"] = o.method;
  j["robot"] = robotJson(robot);
  j["environment"] = environmentJson(sc.obstacles);
  j["start"] = vectorJson(q_start);
  j["parameters"] = parametersJson(sc.parameters);
  j["seed"] = sc.seed;
  j["repetitions"] = sc.repetitions;
  j["postures"] = std::move(postures);
  j["stats"] = statsJson(stats);
  j["success"] = failed == 0;
  j["created"] = isoNow();
  writeFileAtomically(out_dir / "result.json", j.dump(1) + "\n");

  if (!o.quiet) printSummary(sc, robot, o.method, sc.parameters, stats, failed);
  std::cout << "wrote " << (fs::absolute(out_dir) / "result.json").lexically_normal().string()
            << "\n";
  writeRunViewer(j, robot, env, out_dir, std::cout);
  return failed > 0 && o.strict ? 1 : 0;
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Generate the postures of a scenario (a stance sequence)");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("scenario", o->scenario, "scenario file (YAML, docs/scenarios.md)")->required();
  cmd->add_option("--out", o->out, "output folder (result.json)")->required();
  cmd->add_option("--method", o->method, "posture generator")
      ->check(CLI::IsMember({"nspg", "constrained-ik"}));
  cmd->add_option("--repetitions", o->repetitions, "overrides the file's repetitions")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", o->seed, "seed of the first repetition (overrides the file)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--timeout", o->timeout, "timeout T in seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-iterations", o->max_iterations, "iteration budget per call (-1: none)");
  cmd->add_option("--limit", o->limit, "only the first N stances")->check(CLI::PositiveNumber);
  cmd->add_flag("--strict", o->strict, "exit with status 1 when a posture is not found");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary");
  cmd->callback([o]() {
    const int status = run(*o);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace nspg::cli
