// `nspg robot info NAME | --urdf U [--srdf S] [--package-dir D]... [--json]`

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "json_output.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace nspg::cli {
namespace {

struct RobotInfoOptions {
  std::string name, urdf, srdf;
  std::vector<std::string> package_dirs;
  bool json = false;
  bool no_cache = false;
  std::vector<std::string> collision;  ///< LINK=hull|decomposition|mesh
  std::vector<std::string> ball_feet;  ///< FRAME=RADIUS
};

nlohmann::ordered_json volumeJson(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

/// The contact frames at the default posture, and the warnings about them.
struct Candidates {
  std::string posture;
  std::vector<ContactCandidate> list;
  std::vector<std::string> warnings;
};

Candidates findCandidates(const Robot& m) {
  Candidates c;
  c.posture = m.defaultPostureName();
  c.list = contactCandidates(m, m.defaultPosture());
  c.warnings = contactCandidateWarnings(m, c.list, c.posture);
  return c;
}

nlohmann::ordered_json infoJson(const Robot& m, const Candidates& cand) {
  nlohmann::ordered_json j;
  j["name"] = m.name();
  j["urdf"] = m.urdfPath();
  j["srdf"] = m.srdfPath();
  j["package_dirs"] = m.packageDirs();
  j["root_joint"] = toString(m.rootJoint());
  j["base_link"] = m.rootLink();
  j["nq"] = m.nq();
  j["nv"] = m.nv();
  j["mass"] = m.mass();
  j["joint_names"] = m.jointNames();
  j["lower_position_limits"] = vectorJson(m.lowerPositionLimits());
  j["upper_position_limits"] = vectorJson(m.upperPositionLimits());
  j["velocity_limits"] = vectorJson(m.velocityLimits());
  j["unbounded_revolute_joints"] = m.unboundedRevoluteJoints();
  j["chains_source"] = m.chainsFromSrdf() ? "srdf" : "tree";
  auto chains = nlohmann::ordered_json::array();
  for (const auto& c : m.chains())
    chains.push_back({{"name", c.name},
                      {"base_link", c.base_link},
                      {"joints", c.joints},
                      {"tip", c.tip},
                      {"joints_to_base", c.joints_to_base}});
  j["chains"] = chains;
  auto postures = nlohmann::ordered_json::array();
  for (const auto& p : m.referencePostures())
    postures.push_back({{"name", p.name}, {"q", vectorJson(p.q)}});
  j["reference_postures"] = postures;
  j["collision_links"] = m.collision().links();
  auto pairs = nlohmann::ordered_json::array();
  for (const auto& p : m.collision().pairs()) pairs.push_back({p.first, p.second});
  j["collision_pairs"] = pairs;
  auto disabled = nlohmann::ordered_json::array();
  for (const auto& d : m.collision().disabledPairs())
    disabled.push_back({{"links", {d.links.first, d.links.second}}, {"reason", d.reason}});
  j["disabled_pairs"] = disabled;
  j["disabled_pairs_source"] = m.collision().disabledPairsSource();
  auto geometry = nlohmann::ordered_json::array();
  for (const auto& g : m.collision().geometryInfo())
    geometry.push_back({{"link", g.link},
                        {"mesh", g.mesh},
                        {"kind", toString(g.kind)},
                        {"parts", g.parts},
                        {"reason", g.reason},
                        {"mesh_volume", volumeJson(g.mesh_volume)},
                        {"hull_volume", volumeJson(g.hull_volume)}});
  j["collision_geometry"] = geometry;
  auto collisions = nlohmann::ordered_json::array();
  for (const auto& c : m.collision().referencePostureCollisions())
    collisions.push_back({{"posture", c.posture},
                          {"links", {c.links.first, c.links.second}},
                          {"meshes_collide", c.meshes_collide},
                          {"checked", c.checked},
                          {"resolution", c.resolution}});
  j["reference_posture_collisions"] = collisions;
  auto candidates = nlohmann::ordered_json::array();
  for (const auto& c : cand.list)
    candidates.push_back({{"frame", c.frame},
                          {"link", c.link},
                          {"chain", m.chains()[static_cast<std::size_t>(c.chain)].name},
                          {"kind", toString(c.kind)},
                          {"type", toString(c.type)},
                          {"upright", c.upright},
                          {"half_size", vectorJson(c.half_size)},
                          {"position", vectorJson(c.position)},
                          {"clearance", c.clearance},
                          {"ball_radius", c.ball_radius}});
  j["contact_candidates"] = {{"posture", cand.posture}, {"frames", candidates}};
  auto balls = nlohmann::ordered_json::array();
  for (const auto& b : m.ballFeet())
    balls.push_back({{"frame", b.frame},
                     {"radius", b.radius},
                     {"centre", vectorJson(b.centre)},
                     {"origin", b.origin}});
  j["ball_feet"] = balls;
  auto warnings = nlohmann::ordered_json(m.warnings());
  for (const auto& w : cand.warnings) warnings.push_back(w);
  j["warnings"] = warnings;
  return j;
}

void printText(const Robot& m, const Candidates& cand) {
  std::cout << "robot        " << m.name() << "\n"
            << "urdf         " << m.urdfPath() << "\n"
            << "srdf         " << (m.srdfPath().empty() ? "(none)" : m.srdfPath()) << "\n"
            << "root joint   " << toString(m.rootJoint()) << " (base link " << m.rootLink() << ")\n"
            << "nq / nv      " << m.nq() << " / " << m.nv() << "\n"
            << "mass         " << std::fixed << std::setprecision(3) << m.mass() << " kg\n";
  if (!m.unboundedRevoluteJoints().empty()) {
    std::cout << "unbounded    revolute joints without URDF limits:";
    for (const auto& j : m.unboundedRevoluteJoints()) std::cout << " " << j;
    std::cout << "\n";
  }
  std::cout << "chains       " << m.chains().size() << " (from "
            << (m.chainsFromSrdf() ? "the SRDF" : "the kinematic tree") << ")\n";
  for (const auto& c : m.chains()) {
    std::cout << "  " << std::left << std::setw(18) << c.name << " tip " << std::setw(16) << c.tip
              << " joints";
    for (const auto& j : c.joints) std::cout << " " << j;
    if (c.joints_to_base.size() > c.joints.size()) {
      std::cout << " (tip to base:";
      for (const auto& j : c.joints_to_base)
        if (std::find(c.joints.begin(), c.joints.end(), j) == c.joints.end()) std::cout << " " << j;
      std::cout << " too)";
    }
    std::cout << "\n";
  }
  std::cout << "postures     " << m.referencePostures().size();
  for (const auto& p : m.referencePostures()) std::cout << " " << p.name;
  std::cout << "\n";
  std::size_t n_reason = 0;
  std::map<std::string, int> by_reason;
  for (const auto& d : m.collision().disabledPairs()) {
    const std::string key = d.reason.rfind("srdf", 0) == 0 ? "srdf" : d.reason;
    ++by_reason[key];
    ++n_reason;
  }
  std::cout << "collision    " << m.collision().links().size() << " links with geometry, "
            << m.collision().numGeometries() << " shapes\n"
            << "  pairs checked   " << m.collision().pairs().size() << "\n"
            << "  pairs disabled  " << n_reason << " (";
  bool first = true;
  for (const auto& [k, n] : by_reason) {
    std::cout << (first ? "" : ", ") << k << " " << n;
    first = false;
  }
  std::cout << "; source: " << m.collision().disabledPairsSource() << ")\n";
  std::map<std::string, int> kinds;
  for (const auto& g : m.collision().geometryInfo()) ++kinds[toString(g.kind)];
  std::cout << "geometry    ";
  for (const auto& [k, n] : kinds) std::cout << " " << k << " " << n;
  std::cout << " (collision elements)\n";
  for (const auto& g : m.collision().geometryInfo()) {
    if (g.kind == CollisionGeometryKind::Primitive) continue;
    std::cout << "  " << std::left << std::setw(24) << g.link << " " << toString(g.kind);
    if (g.kind == CollisionGeometryKind::Decomposition) std::cout << " (" << g.parts << " parts)";
    std::cout << ": " << g.reason << "\n";
  }
  if (!m.collision().referencePostureCollisions().empty()) {
    std::cout << "reference postures in collision (adjacent pairs left out)\n";
    for (const auto& c : m.collision().referencePostureCollisions())
      std::cout << "  " << c.posture << ": " << c.links.first << " / " << c.links.second
                << (c.meshes_collide ? " (meshes too)" : " (not the meshes)") << ": "
                << c.resolution << "\n";
  }
  std::cout << "contacts     " << cand.list.size() << " candidate frames at " << cand.posture
            << "\n";
  for (const auto& c : cand.list) {
    std::cout << "  " << std::left << std::setw(18) << c.frame << " " << std::setw(5)
              << toString(c.kind) << " " << toString(c.type) << (c.upright ? " upright" : "");
    if (c.type == ContactType::Surface)
      std::cout << " " << std::setprecision(3) << 2 * c.half_size.x() << " x "
                << 2 * c.half_size.y() << " m";
    if (c.ball_radius > 0)
      std::cout << " ball r " << std::setprecision(1) << 1000 * c.ball_radius << " mm";
    std::cout << ", link " << c.link << ", " << std::setprecision(1) << 1000 * c.clearance
              << " mm above its lowest point\n";
  }
  std::cout << "ball feet    " << m.ballFeet().size() << "\n";
  for (const auto& b : m.ballFeet())
    std::cout << "  " << std::left << std::setw(18) << b.frame << " r " << std::setprecision(1)
              << 1000 * b.radius << " mm, centre [" << std::setprecision(4) << b.centre.x() << ", "
              << b.centre.y() << ", " << b.centre.z() << "] in the frame: " << b.origin << "\n";
  const std::size_t nw = m.warnings().size() + cand.warnings.size();
  std::cout << "warnings     " << nw << (nw == 0 ? "" : " (on stderr)") << "\n";
}

}  // namespace

void addRobotCommand(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "Inspect robot models");
  robot->require_subcommand(1);
  auto opts = std::make_shared<RobotInfoOptions>();
  auto* info = robot->add_subcommand("info", "Print a robot's model facts");
  info->add_option("name", opts->name, "a robot by name (e.g. centauro, talos)");
  info->add_option("--urdf", opts->urdf, "URDF file (instead of a name)");
  info->add_option("--srdf", opts->srdf, "SRDF file");
  info->add_option("--package-dir", opts->package_dirs, "directory resolving package:// URIs");
  info->add_flag("--json", opts->json, "print one JSON object");
  info->add_flag("--no-cache", opts->no_cache,
                 "recompute the self-collision matrix, hulls and decompositions");
  info->add_option("--collision", opts->collision,
                   "LINK=hull|decomposition|mesh: a link's collision geometry (repeatable)");
  info->add_option("--ball-foot", opts->ball_feet,
                   "FRAME=RADIUS: a ball foot's radius in m, 0 for an ordinary point (repeatable)");
  info->callback([opts]() {
    RobotSource src;
    if (!opts->urdf.empty()) {
      src.name = opts->name;
      src.urdf = opts->urdf;
      src.srdf = opts->srdf;
      src.package_dirs = opts->package_dirs;
    } else if (!opts->name.empty()) {
      src = robotSource(opts->name);
      if (!opts->srdf.empty()) src.srdf = opts->srdf;
      for (const auto& d : opts->package_dirs) src.package_dirs.push_back(d);
    } else {
      throw CLI::ValidationError("robot info", "give a robot NAME or --urdf");
    }
    for (const auto& c : opts->collision) {
      const auto eq = c.find('=');
      if (eq == std::string::npos || eq == 0)
        throw CLI::ValidationError("--collision",
                                   "expected LINK=hull|decomposition|mesh, got '" + c + "'");
      try {
        src.collision[c.substr(0, eq)] = collisionGeometryKindFromString(c.substr(eq + 1));
      } catch (const std::exception& e) {
        throw CLI::ValidationError("--collision", e.what());
      }
    }
    for (const auto& b : opts->ball_feet) {
      const auto eq = b.find('=');
      char* end = nullptr;
      const double r = eq == std::string::npos ? 0 : std::strtod(b.c_str() + eq + 1, &end);
      if (eq == std::string::npos || eq == 0 || end == b.c_str() + eq + 1 || *end != '\0')
        throw CLI::ValidationError("--ball-foot", "expected FRAME=RADIUS (m), got '" + b + "'");
      src.ball_feet[b.substr(0, eq)] = r;
    }
    CollisionModelOptions mo;
    mo.self_collision.use_cache = !opts->no_cache;
    const Robot model(src, mo);
    const Candidates candidates = findCandidates(model);
    if (!opts->json) {
      for (const auto& w : model.warnings()) std::cerr << "nspg: warning: " << w << "\n";
      for (const auto& w : candidates.warnings) std::cerr << "nspg: warning: " << w << "\n";
    }
    if (opts->json)
      std::cout << infoJson(model, candidates).dump(2) << "\n";
    else
      printText(model, candidates);
  });
}

}  // namespace nspg::cli
