// Fuzz-style: a few hundred mutations of the shipped scenarios and problem files (numbers
// at the edges, types changed, keys deleted and duplicated, lines swapped, files cut short),
// deterministic from a seed. Each must read, or be refused with nspg::Error (the CLI's exit
// 2); never another exception. A share of those that read is loaded and run on a small
// budget, and every posture reported feasible must pass an afresh checkPosture.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "nspg/generator/posture_check.hpp"
#include "nspg/io/problem.hpp"
#include "nspg/run/run_scenario.hpp"
#include "test_support.hpp"

namespace nspg {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& ls) {
  std::string s;
  for (const auto& l : ls) s += l + "\n";
  return s;
}

/// One random change of a YAML text.
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  std::string mutate(const std::string& text) {
    std::vector<std::string> ls = lines(text);
    if (ls.empty()) return text;
    const std::size_t i = pick(ls.size());
    switch (pick(6)) {
      case 0:
        return join(withNumber(ls, i));
      case 1:
        ls.erase(ls.begin() + static_cast<long>(i));
        return join(ls);
      case 2:
        ls.insert(ls.begin() + static_cast<long>(i), ls[i]);
        return join(ls);
      case 3:
        return join(withType(ls, i));
      case 4:
        std::swap(ls[i], ls[pick(ls.size())]);
        return join(ls);
      default:
        return text.substr(0, pick(text.size()));
    }
  }

 private:
  std::size_t pick(std::size_t n) { return n ? static_cast<std::size_t>(rng_() % n) : 0; }

  /// A number of line i (or of the nearest line with one) replaced by an edge value.
  std::vector<std::string> withNumber(std::vector<std::string> ls, std::size_t i) {
    static const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
    static const char* const kEdges[] = {
        "0",        "-1",    "-5",    "1e308",      "-1e308",
        ".nan",     ".inf",  "-.inf", "1e-320",     "99999999999999999999",
        "1e4",      "10001", "-0",    "2147483648", "1e12",
        "0.0000001"};
    for (std::size_t k = 0; k < ls.size(); ++k) {
      std::string& l = ls[(i + k) % ls.size()];
      std::vector<std::smatch> found;
      for (auto it = std::sregex_iterator(l.begin(), l.end(), number); it != std::sregex_iterator();
           ++it)
        found.push_back(*it);
      if (found.empty()) continue;
      const std::smatch& m = found[pick(found.size())];
      l = l.substr(0, static_cast<std::size_t>(m.position())) +
          kEdges[pick(sizeof kEdges / sizeof *kEdges)] +
          l.substr(static_cast<std::size_t>(m.position() + m.length()));
      break;
    }
    return ls;
  }

  /// The value after the first ':' of line i replaced by one of another type.
  std::vector<std::string> withType(std::vector<std::string> ls, std::size_t i) {
    static const char* const kValues[] = {"[1, 2]", "{a: 1}", "\"text\"", "true",        "~",
                                          "[]",     "{}",     "-1",       "[.nan, 0, 0]"};
    const std::size_t colon = ls[i].find(':');
    if (colon != std::string::npos)
      ls[i] = ls[i].substr(0, colon + 1) + " " + kValues[pick(sizeof kValues / sizeof *kValues)];
    return ls;
  }

  std::mt19937_64 rng_;
};

struct Outcome {
  int refused = 0, read = 0, refused_at_load = 0, ran = 0, feasible = 0;
};

/// The postures a small run reports feasible, each re-checked afresh.
void runAndRecheck(const std::string& file, Outcome& o) {
  ScenarioReadOptions read;
  read.stance_limit = 2;
  LoadedScenario sc = loadScenario(file, read);
  RunOptions options;
  options.parameters.set("max_iterations", 30);
  options.parameters.set("timeout", 0.5);
  options.repetitions = 1;
  const RunResult r = runScenario(sc, options);
  ++o.ran;
  for (const auto& p : r.postures) {
    if (!p.result.success) continue;
    ++o.feasible;
    const PostureCheck c = checkPosture(sc.robot, &sc.environment, p.stance, p.stability_stance,
                                        p.result.q, r.parameters.check);
    EXPECT_TRUE(c.feasible) << file << " posture " << p.index << ": " << c.reasons << "\n"
                            << test::readFile(file);
  }
}

void generateAndRecheck(const std::string& file, Outcome& o) {
  const ProblemFile pf = readProblemFile(file);
  const Robot robot(pf.robot);
  const Eigen::VectorXd q = problemConfiguration(pf, robot);
  validateProblemStance(pf, robot);
  const Environment env = problemEnvironment(pf);
  NSPGParameters p = pf.parameters;
  p.max_iterations = 30;
  p.timeout = 0.5;
  PostureGenerator g(robot, &env, p);
  const PostureResult r = g.generate(pf.stance, q);
  ++o.ran;
  if (!r.success) return;
  ++o.feasible;
  const PostureCheck c = checkPosture(robot, &env, pf.stance, pf.stance, r.q, p.check);
  EXPECT_TRUE(c.feasible) << file << ": " << c.reasons << "\n" << test::readFile(file);
}

TEST(Fuzz, MutatedScenariosAndProblemsAreReadOrRefusedNeverWorse) {
  struct Source {
    std::string path;
    bool scenario;
  };
  std::vector<Source> sources;
  for (const char* name :
       {"centauro_corridor", "talos_corridor", "talos_stairs", "centauro_corridor_cloud"})
    sources.push_back({test::sourceDir() + "/scenarios/" + name + ".yaml", true});
  for (const char* name : {"centauro_wheels", "talos_feet", "centauro_corridor"})
    sources.push_back({test::sourceDir() + "/examples/" + name + ".yaml", false});

  // The mutated files live in a temporary folder whose data/ is the scenarios' (the scan).
  const test::TempDir tmp;
  fs::create_directory_symlink(test::sourceDir() + "/scenarios/data", tmp.path() + "/data");
  Mutator mutator(20261215);
  Outcome o;
  constexpr int kMutations = 300, kRuns = 16;
  for (int k = 0; k < kMutations; ++k) {
    const Source& src = sources[static_cast<std::size_t>(k) % sources.size()];
    const std::string text = mutator.mutate(test::readFile(src.path));
    const std::string file = tmp.write("mutation.yaml", text);
    bool read = false;
    try {
      if (src.scenario) {
        ScenarioReadOptions read;
        read.stance_limit = 2;
        readScenarioFile(file, read);
      } else {
        readProblemFile(file);
      }
      ++o.read;
      read = true;
      // Run every few that read (the robot load dominates), cycling over the sources.
      if (o.ran < kRuns && o.read % 6 == 1) {
        if (src.scenario)
          runAndRecheck(file, o);
        else
          generateAndRecheck(file, o);
      }
    } catch (const Error&) {
      ++(read ? o.refused_at_load : o.refused);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "mutation " << k << " of " << src.path << ": " << e.what()
                    << " (not an nspg::Error)\n"
                    << text;
    }
  }
  std::cout << "mutations " << kMutations << ": refused " << o.refused << ", read " << o.read
            << " (refused when loaded " << o.refused_at_load << "), run " << o.ran
            << ", postures found " << o.feasible << "\n";
  EXPECT_EQ(o.refused + o.read, kMutations);
  EXPECT_GT(o.refused, kMutations / 10);  // the mutations do reach the checks
  EXPECT_GT(o.ran, 3);
}

}  // namespace
}  // namespace nspg
