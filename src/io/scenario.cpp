#include "nspg/io/scenario.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "io/input_checks.hpp"
#include "io/planner_reader.hpp"
#include "io/yaml_reader.hpp"
#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/stance/stance_patterns.hpp"

namespace fs = std::filesystem;

namespace nspg {
namespace {

std::vector<Eigen::Vector3d> readPath(const yaml::Field& f) {
  f.requireSequence();
  std::vector<Eigen::Vector3d> out;
  double length = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    out.push_back(f.at(i).lengths(3));
    if (i > 0) length += (out[i] - out[i - 1]).norm();
  }
  if (out.size() < 2) f.fail("a path needs at least two waypoints [x, y, z]");
  f.checked([&](const std::string& w) {
    return limits::checkNonNegativeLength(length, w + ", the path's length");
  });
  return out;
}

/// Runs a generator, its errors (bad path, step, too many stances) reported at `f`.
template <class Generate>
auto expand(const yaml::Field& f, Generate generate) -> decltype(generate()) {
  try {
    return generate();
  } catch (const Error& e) {
    f.fail(e.what());
  }
}

struct Expanded {
  std::vector<Stance> stances;                              ///< the first `keep` of them
  std::size_t count = 0;                                    ///< the generator's whole count
  std::vector<std::pair<std::string, int>> template_lines;  ///< frame → line
};

Expanded readWalk(const yaml::Field& f, const yaml::Field& at, const ScenarioReadOptions& o,
                  std::size_t keep) {
  f.requireMap({"left", "right", "path", "step_length", "step_width", "first", "include_start"});
  WalkPattern w;
  const yaml::Field left = f.child("left"), right = f.child("right");
  w.left = yaml::readContact(left, false);
  w.right = yaml::readContact(right, false);
  if (w.left.frame == w.right.frame) right.child("frame").fail("the same frame as the left foot");
  w.path = readPath(f.child("path"));
  w.step_length = f.child("step_length").positiveLength();
  w.step_width = f.child("step_width").nonNegativeLength();
  if (f.has("first")) {
    const std::string first = f.child("first").string();
    if (first != "left" && first != "right") f.child("first").fail("must be left or right");
    w.left_first = first == "left";
  }
  if (f.has("include_start")) w.include_start = f.child("include_start").boolean();
  Expanded out;
  out.count = expand(at, [&] { return walkStanceCount(w); });
  out.stances = expand(at, [&] { return walkStances(w, o.max_stances, keep); });
  out.template_lines = {{w.left.frame, left.line()}, {w.right.frame, right.line()}};
  return out;
}

/// A roll's or a crawl's keys (the same: contacts in the path frame, a path, a step): at least
/// `min_contacts` contacts, `why` the message when fewer.
template <class Pattern>
Pattern readAlongPath(const yaml::Field& f, Expanded& out, std::size_t min_contacts,
                      const char* why) {
  f.requireMap({"contacts", "path", "step_length", "include_start"});
  Pattern p;
  const yaml::Field contacts = f.child("contacts");
  std::vector<int> lines;
  p.contacts = yaml::readStance(contacts, &lines).contacts;
  if (p.contacts.size() < min_contacts) contacts.fail(why);
  for (std::size_t i = 0; i < p.contacts.size(); ++i)
    out.template_lines.emplace_back(p.contacts[i].frame, lines[i]);
  p.path = readPath(f.child("path"));
  p.step_length = f.child("step_length").positiveLength();
  if (f.has("include_start")) p.include_start = f.child("include_start").boolean();
  return p;
}

Expanded readRoll(const yaml::Field& f, const yaml::Field& at, const ScenarioReadOptions& o,
                  std::size_t keep) {
  Expanded out;
  const auto r = readAlongPath<RollPattern>(f, out, 1, "at least one contact");
  out.count = expand(at, [&] { return rollStanceCount(r); });
  out.stances = expand(at, [&] { return rollStances(r, o.max_stances, keep); });
  return out;
}

Expanded readCrawl(const yaml::Field& f, const yaml::Field& at, const ScenarioReadOptions& o,
                   std::size_t keep) {
  Expanded out;
  const auto c =
      readAlongPath<CrawlPattern>(f, out, 2, "at least two feet: one stands while another steps");
  out.count = expand(at, [&] { return crawlStanceCount(c); });
  out.stances = expand(at, [&] { return crawlStances(c, o.max_stances, keep); });
  return out;
}

void readStances(const yaml::Field& f, Scenario& s, const ScenarioReadOptions& o) {
  if (!f.node.IsDefined()) f.fail("missing (a list of stances and generators)");
  f.requireSequence();
  // every entry is at least one stance: a list too long fails before any is read
  if (f.size() > o.max_stances)
    f.fail(std::to_string(f.size()) + " entries, more than the maximum " +
           std::to_string(o.max_stances) + " stances");
  const std::size_t keep =
      o.stance_limit > 0 ? o.stance_limit : std::numeric_limits<std::size_t>::max();
  std::size_t total = 0;  // stances of the entries read, generators counted whole
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (o.stance_limit > 0 && s.stances.size() >= keep) {
      s.stances_truncated = true;  // the entries after the K-th stance are not read
      break;
    }
    const yaml::Field item = f.at(i);
    if (item.node.IsSequence()) {
      std::vector<int> lines;
      s.stances.push_back(yaml::readStance(item, &lines));
      if (s.stances.back().contacts.empty()) item.fail("a stance needs at least one contact");
      s.stance_keys.push_back(item.key);
      s.stance_contact_lines.push_back(lines);
      ++total;
      yaml::Field{f.file, item.node, f.key, item.line()}.checked([&](const std::string& w) {
        limits::checkStanceCount(total, o.max_stances, w + " up to " + item.key);
        return 0;
      });
      continue;
    }
    item.requireUniqueKeys();
    if (!item.node.IsMap() || item.size() != 1)
      item.fail(
          "expected a stance (a list of contacts) or a generator {walk: ...} / {roll: ...} / "
          "{crawl: ...}");
    const std::string kind = item.node.begin()->first.Scalar();
    const yaml::Field g = item.child(kind);
    // the generator's own errors (its path, its count) at the entry's line
    const yaml::Field at{g.file, item.node, g.key, item.line()};
    Expanded e;
    if (kind == "walk")
      e = readWalk(g, at, o, keep - s.stances.size());
    else if (kind == "roll")
      e = readRoll(g, at, o, keep - s.stances.size());
    else if (kind == "crawl")
      e = readCrawl(g, at, o, keep - s.stances.size());
    else
      item.requireMap({"walk", "roll", "crawl"});
    total = e.count > std::numeric_limits<std::size_t>::max() - total
                ? std::numeric_limits<std::size_t>::max()
                : total + e.count;
    yaml::Field{f.file, item.node, f.key, item.line()}.checked([&](const std::string& w) {
      limits::checkStanceCount(total, o.max_stances, w + " up to " + item.key);
      return 0;
    });
    if (e.stances.size() < e.count) s.stances_truncated = true;
    for (auto& st : e.stances) {
      std::vector<int> lines;
      for (const auto& c : st.contacts)
        for (const auto& [frame, line] : e.template_lines)
          if (frame == c.frame) lines.push_back(line);
      s.stances.push_back(std::move(st));
      s.stance_keys.push_back(g.key);
      s.stance_contact_lines.push_back(lines);
    }
  }
  if (s.stances.empty()) f.fail("no stance");
}

void readStart(const yaml::Field& f, Scenario& s) {
  if (!f.node.IsDefined()) f.fail("missing (an SRDF posture name, nq numbers, or {posture, ...})");
  s.start_line = f.line();
  if (f.node.IsScalar()) {
    s.start_posture = f.string();
  } else if (f.node.IsSequence()) {
    s.start_values = f.lengths();
  } else {
    f.requireMap({"posture", "q", "base_position", "base_quaternion"});
    if (f.has("posture") == f.has("q")) f.fail("give exactly one of 'posture' and 'q'");
    if (f.has("posture")) s.start_posture = f.child("posture").string();
    if (f.has("q")) s.start_values = f.child("q").lengths();
    if (f.has("base_position")) s.start_base_position = f.child("base_position").lengths(3);
    if (f.has("base_quaternion"))
      s.start_base_orientation = f.child("base_quaternion").quaternion();
  }
}

}  // namespace

Scenario readScenarioFile(const std::string& path) {
  return readScenarioFile(path, ScenarioReadOptions{});
}

Scenario readScenarioFile(const std::string& path, const ScenarioReadOptions& options) {
  Scenario s;
  s.path = fs::absolute(path).lexically_normal().string();
  std::string file;
  const yaml::Field root = yaml::loadFile(s.path, &file);
  root.requireMap({"name", "description", "robot", "start", "environment", "stances", "planner",
                   "goal", "parameters", "seed", "repetitions"});
  s.name = root.has("name") ? root.child("name").string() : fs::path(s.path).stem().string();
  if (root.has("description")) s.description = root.child("description").string();
  s.robot = yaml::readRobot(root.child("robot"));
  readStart(root.child("start"), s);
  const std::string dir = fs::path(s.path).parent_path().string();
  if (root.has("environment")) s.obstacles = yaml::readEnvironment(root.child("environment"), dir);
  if (root.has("planner")) {
    s.planner_line = root.child("planner").line();
    s.planner = yaml::readPlanner(root.child("planner"), root.child("goal"), s.obstacles);
  } else if (root.has("goal")) {
    root.child("goal").fail("a goal needs a 'planner' (docs/planning.md)");
  }
  if (root.has("stances") || !s.planner) readStances(root.child("stances"), s, options);
  if (root.has("parameters")) {
    yaml::readParameters(root.child("parameters"), s.parameters);
    s.warnings = yaml::budgetWarnings(root.child("parameters"), s.parameters);
  }
  s.seed = s.parameters.seed;
  if (root.has("seed")) s.seed = root.child("seed").unsignedInteger(UINT64_MAX);
  s.parameters.seed = s.seed;
  if (root.has("repetitions"))
    s.repetitions = static_cast<int>(root.child("repetitions").integer(1, INT_MAX));
  return s;
}

Environment scenarioEnvironment(const Scenario& s) {
  return io::buildEnvironment(s.path, s.obstacles);
}

Eigen::VectorXd scenarioStart(const Scenario& s, const RobotModel& robot) {
  const std::string where = s.path + ":" + std::to_string(s.start_line) + ": key 'start'";
  Eigen::VectorXd q = io::configuration(where, s.start_posture, s.start_values, robot);
  if (s.start_base_position) q.head<3>() = *s.start_base_position;
  if (s.start_base_orientation) q.segment<4>(3) = s.start_base_orientation->coeffs();
  return q;
}

void validateScenarioStances(const Scenario& s, const RobotModel& robot) {
  for (std::size_t i = 0; i < s.stances.size(); ++i)
    io::validateStanceAt(s.stances[i], robot, s.path, s.stance_keys[i], s.stance_contact_lines[i],
                         " (stance " + std::to_string(i) + ")");
}

}  // namespace nspg
