#include "nspg/viewer/viewer_page.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "nspg/core/error.hpp"
#include "nspg/io/atomic_file.hpp"
#include "nspg/io/result_file.hpp"
#include "nspg/run/run_trajectory.hpp"
#include "nspg/viewer/scene_export.hpp"
#include "nspg/viewer/trajectory_scene.hpp"
#include "viewer/scene_json.hpp"
#include "viewer/trajectory_json.hpp"

namespace fs = std::filesystem;

namespace nspg::viewer {
namespace {

using json::Json;
using json::vector;

// The viewer bundle (viewer/dist/nspg-viewer.js), as raw string literals written by
// viewer/scripts/build.mjs next to it.
const char* const kViewerBundle[] = {
#include "../../viewer/dist/nspg-viewer.js.inc"
};

std::string viewerBundle() {
  std::string js;
  for (const char* part : kViewerBundle) js += part;
  return js;
}

Json shapeJson(const Shape& s) {
  Json j = {{"type", toString(s.type)}};
  if (s.type == ShapeType::Mesh || s.type == ShapeType::ConvexHull) {
    j["vertices"] = base64(s.vertices);
    if (s.type == ShapeType::Mesh) j["triangles"] = base64(s.triangles);
  } else {
    j["size"] = vector(s.size);
  }
  return j;
}

Json geometryJson(const SceneGeometry& g) {
  return {{"name", g.name}, {"link", g.link},       {"color", vector(g.color)},
          {"uri", g.uri},   {"missing", g.missing}, {"shape", shapeJson(g.shape)}};
}

Json poseJsonOf(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vector(T.translation())}, {"quaternion", vector(q.coeffs())}};
}

Json environmentSceneJson(const Environment& env) {
  auto list = Json::array();
  for (const auto& o : exportEnvironmentScene(env)) {
    Json j = {{"name", o.name}, {"type", toString(o.type)}, {"pose", poseJsonOf(o.pose)}};
    if (o.type == ObstacleType::Box) j["size"] = vector(o.size);
    if (o.type == ObstacleType::Mesh) j["mesh"] = shapeJson(o.mesh);
    if (o.type == ObstacleType::PointCloud) {
      j["points"] = base64(o.points);
      j["total_points"] = o.total_points;
    }
    list.push_back(std::move(j));
  }
  return list;
}

/// The keyframes: the start, then each posture; a repetition after the first starts anew.
std::vector<SceneKeyframe> keyframesOf(const RunResult& result, Json& labels) {
  std::vector<SceneKeyframe> keys{{result.startPosture(), false}};
  labels.push_back({{"label", "start"}, {"posture", -1}});
  long k = 0;
  for (const auto& p : result.postures) {
    keys.push_back({p.result.q, !(p.index == 0 && p.repetition > 0)});
    labels.push_back({{"label", postureLabel(result, p)}, {"posture", k++}});
  }
  return keys;
}

/// The posture timeline (a run without transitions): the start and each posture, with
/// interpolated steps between consecutive ones; sets s["keyframes"] and returns `steps`.
Json postureSteps(const RunResult& result, const Robot& robot, const SceneOptions& options, Json& s,
                  RobotScene& scene) {
  Json labels = Json::array();
  const std::vector<SceneKeyframe> keys = keyframesOf(result, labels);
  scene = exportRobotScene(robot, keys, options);
  for (std::size_t k = 0; k < labels.size(); ++k) labels[k]["step"] = scene.keyframe_steps[k];
  s["keyframes"] = std::move(labels);
  std::vector<std::int32_t> step_key;
  std::vector<float> step_t;
  for (const auto& st : scene.steps) {
    step_key.push_back(st.keyframe);
    step_t.push_back(static_cast<float>(st.t));
  }
  Json steps = placementsJson(scene);
  steps["keyframe"] = base64(step_key);
  steps["t"] = base64(step_t);
  return steps;
}

/// The figures `python -m nspg.plot` writes (table3, call_times, iterations, failures_*), found
/// in DIR or DIR/plots: links relative to the page, sorted.
Json plotLinks(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const char* sub : {"", "plots"}) {
    const std::filesystem::path d = dir / sub;
    std::error_code ec;
    if (!std::filesystem::is_directory(d, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(d, ec)) {
      const std::string stem = e.path().stem().string();
      if (e.path().extension() != ".png") continue;
      if (stem == "table3" || stem == "call_times" || stem == "iterations" ||
          stem.rfind("failures_", 0) == 0)
        found.push_back((std::string(sub).empty() ? "" : std::string(sub) + "/") +
                        e.path().filename().string());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// The contact frames of every stance (postures' and waypoints'), in order of appearance.
std::vector<std::string> contactFrames(const RunResult& result, const Robot& robot) {
  std::vector<std::string> frames;
  auto add = [&](const Stance& s) {
    for (const auto& c : s.contacts)
      if (robot.hasFrame(c.frame) &&
          std::find(frames.begin(), frames.end(), c.frame) == frames.end())
        frames.push_back(c.frame);
  };
  for (const auto& p : result.postures) {
    add(p.stance);
    add(p.stability_stance);
  }
  for (const auto& t : result.transitions)
    for (const auto& w : t.waypoints) add(w.stance);
  return frames;
}

/// What the page can't draw: a non-finite or absurd number (|x| > 1e6) in q or the start,
/// named by posture and field.
void checkDrawable(const RunResult& result) {
  auto check = [](const Eigen::VectorXd& q, const std::string& what) {
    for (Eigen::Index i = 0; i < q.size(); ++i)
      if (!std::isfinite(q[i]) || std::abs(q[i]) > 1e6)
        throw Error("viewer: " + what + " q[" + std::to_string(i) + "] = " + std::to_string(q[i]) +
                    " cannot be drawn (beyond ±1e6)");
  };
  check(result.start, "the start posture's");
  for (std::size_t k = 0; k < result.postures.size(); ++k)
    check(result.postures[k].result.q,
          "posture " + std::to_string(k) + " (postures[" + std::to_string(k) + "].q):");
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string indexHtml(const std::string& title) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<link rel=\"icon\" href=\"data:,\">\n"
         "<title>" +
         htmlEscape(title) +
         "</title>\n</head>\n<body>\n"
         "<div id=\"nspg-viewer\"><p id=\"nspg-loading\">Loading the nspg viewer (scene.js, "
         "nspg-viewer.js)&hellip; If this stays, JavaScript is off or a file of this folder is "
         "missing.</p></div>\n"
         "<script src=\"scene.js\"></script>\n<script src=\"nspg-viewer.js\"></script>\n"
         "</body>\n</html>\n";
}

}  // namespace

std::string fileUrl(const fs::path& path) {
  std::ostringstream out;
  out << "file://";
  for (const unsigned char c : fs::absolute(path).lexically_normal().string()) {
    if (std::isalnum(c) || std::strchr("/-._~", c))
      out << c;
    else
      out << '%' << std::uppercase << std::hex << std::setw(2) << std::setfill('0') << int(c)
          << std::dec;
  }
  return out.str();
}

ViewerFiles writeViewer(const RunResult& result, const Robot& robot, const Environment& env,
                        const fs::path& dir) {
  checkDrawable(result);
  SceneOptions options;
  options.frames = contactFrames(result, robot);
  Json s;
  RobotScene scene;
  Json steps;
  ViewerFiles files;
  bool drawn = false;
  if (result.transition_repetitions > 0) {
    // Repetition 0's trajectory, played in real time; the postures when it can't be drawn.
    try {
      TrajectorySceneOptions t;
      t.scene = options;
      const RunTrajectory trajectory = runTrajectory(robot, result, 0);
      TrajectoryScene ts = exportTrajectoryScene(robot, trajectory, t);
      TrajectorySceneJson j = trajectorySceneJson(result, trajectory, ts);
      s["keyframes"] = std::move(j.keyframes);
      s["trajectory"] = std::move(j.trajectory);
      steps = std::move(j.steps);
      scene = std::move(ts.robot);
      drawn = true;
    } catch (const Error& e) {
      files.warnings.push_back(std::string("the trajectory is not drawn, the postures are: ") +
                               e.what());
    }
  }
  if (!drawn) steps = postureSteps(result, robot, options, s, scene);
  s["warnings"] = files.warnings;
  s["plots"] = plotLinks(dir);

  s["format"] = 1;
  const std::string title = "nspg: " + result.scenario_name;
  s["title"] = title;
  s["result"] = {{"scenario",
                  {{"name", result.scenario_name},
                   {"file", result.scenario_file},
                   {"description", result.scenario_description}}},
                 {"method", result.method},
                 {"robot", {{"name", robot.name()}, {"nq", robot.nq()}, {"mass", robot.mass()}}},
                 {"success", result.success},
                 {"stats", Json::parse(statsJson(result.stats))},
                 {"created", result.created},
                 {"nspg_version", result.nspg_version}};
  auto visual = Json::array(), collision = Json::array(), missing = Json::array();
  for (const auto& g : scene.visual) visual.push_back(geometryJson(g));
  for (const auto& g : scene.collision) collision.push_back(geometryJson(g));
  for (const auto& m : scene.missing_meshes) {
    missing.push_back({{"link", m.link}, {"uri", m.uri}, {"tried", m.tried}});
    std::string line = m.uri + " (link " + m.link + "; tried";
    for (const auto& t : m.tried) line += " " + t;
    files.missing_meshes.push_back(line + ")");
  }
  s["visual"] = std::move(visual);
  s["collision"] = std::move(collision);
  s["missing_meshes"] = std::move(missing);
  s["frames"] = scene.frames;
  s["steps"] = std::move(steps);
  auto postures = Json::array();
  for (const auto& p : result.postures) {
    Json j = Json::parse(postureJson(p));
    j.erase("q");
    j["label"] = postureLabel(result, p);
    postures.push_back(std::move(j));
  }
  s["postures"] = std::move(postures);
  s["environment"] = environmentSceneJson(env);
  s["sizes"] = {{"visual_triangles", scene.visual_triangles},
                {"visual_triangles_loaded", scene.visual_triangles_loaded}};

  const std::string scene_js =
      "window.NSPG_SCENE = " + s.dump(-1, ' ', false, Json::error_handler_t::replace) + ";\n";
  const std::string bundle = viewerBundle();
  const std::string html = indexHtml(title);
  writeFileAtomically((dir / "scene.js").string(), scene_js, false);
  writeFileAtomically((dir / "nspg-viewer.js").string(), bundle, false);
  writeFileAtomically((dir / "index.html").string(), html, false);
  files.index = fs::absolute(dir / "index.html").lexically_normal();
  files.bytes = scene_js.size() + bundle.size() + html.size();
  files.visual_triangles = scene.visual_triangles;
  files.visual_triangles_loaded = scene.visual_triangles_loaded;
  return files;
}

}  // namespace nspg::viewer
