#pragma once
// result.json of `nspg run` (docs/result-format.md, docs/result.schema.json): self-contained,
// so that each posture can be re-checked without the scenario.

#include <string>
#include <vector>

#include "json_output.hpp"
#include "nspg/io/scenario.hpp"
#include "nspg/sequence.hpp"

namespace nspg::cli {

inline Json poseJson(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"position", vectorJson(T.translation())}, {"quaternion", vectorJson(q.coeffs())}};
}

inline Json contactJson(const Contact& c) {
  return {{"frame", c.frame},
          {"type", toString(c.type)},
          {"position", vectorJson(c.position)},
          {"quaternion", vectorJson(c.orientation.coeffs())},
          {"friction", c.friction},
          {"half_size", vectorJson(c.half_size)},
          {"min_normal_force", c.min_normal_force},
          {"max_normal_force", number(c.max_normal_force)}};
}

inline Json stanceJson(const Stance& s) {
  auto a = Json::array();
  for (const auto& c : s.contacts) a.push_back(contactJson(c));
  return a;
}

inline Json robotJson(const RobotModel& m) {
  return {{"name", m.name()},
          {"urdf", m.urdfPath()},
          {"srdf", m.srdfPath()},
          {"package_dirs", m.packageDirs()},
          {"root_joint", toString(m.rootJoint())},
          {"joint_names", m.jointNames()},
          {"nq", m.nq()},
          {"nv", m.nv()},
          {"mass", m.mass()}};
}

inline Json environmentJson(const std::vector<Obstacle>& obstacles) {
  auto list = Json::array(), clouds = Json::array();
  for (const auto& o : obstacles) {
    Json j = {{"name", o.name}};
    if (o.type == ObstacleType::PointCloud) {
      j["file"] = o.file;
      j["resolution"] = o.resolution;
      j["pose"] = poseJson(o.pose);
      clouds.push_back(j);
      continue;
    }
    // the scenario format's spelling
    j["type"] = o.type == ObstacleType::Box    ? "box"
                : o.type == ObstacleType::Mesh ? "mesh"
                                               : "halfspace";
    j["pose"] = poseJson(o.pose);
    if (o.type == ObstacleType::Box) j["size"] = vectorJson(o.size);
    if (o.type == ObstacleType::Mesh) {
      j["file"] = o.file;
      j["scale"] = vectorJson(o.scale);
    }
    list.push_back(j);
  }
  return {{"obstacles", list}, {"point_clouds", clouds}};
}

inline Json parametersJson(const NSPGParameters& p) {
  return {{"dt", p.dt},
          {"reset_every", p.reset_every},
          {"timeout", p.timeout},
          {"max_iterations", p.max_iterations},
          {"base_velocity_bound", vectorJson(p.base_velocity_bound)},
          {"ik_backend", toString(p.ik.backend)},
          {"statics_backend", toString(p.check.statics.backend)},
          {"eps_ik_position", p.check.eps_position},
          {"eps_ik_orientation", p.check.eps_orientation},
          {"eps_cs_force", p.check.statics.eps_force},
          {"eps_cs_moment", p.check.statics.eps_moment},
          {"touch_tolerance", p.check.collision.touch_tolerance},
          {"ik_max_iterations", p.ik.max_iterations}};
}

inline Json postureJson(std::size_t index, int repetition, std::uint64_t seed, const Stance& stance,
                        const Stance& stability, const PostureResult& r, double displacement) {
  const PostureCheck& c = r.check;
  auto wrenches = Json::array();
  if (c.statics.solved)
    for (const auto& w : c.statics.wrenches) wrenches.push_back(vectorJson(w));
  auto collisions = Json::array();
  for (const auto& p : c.collisions.pairs)
    collisions.push_back({{"first", p.first}, {"second", p.second}, {"self", p.self}});
  double res_p = 0, res_o = 0;
  for (const auto& cr : c.contacts) {
    res_p = std::max(res_p, cr.position);
    res_o = std::max(res_o, cr.orientation);
  }
  return {{"index", index},
          {"repetition", repetition},
          {"seed", seed},
          {"stance", stanceJson(stance)},
          {"stability_stance", stanceJson(stability)},
          {"success", r.success},
          {"message", r.success ? std::string() : r.message},
          {"q", vectorJson(r.q)},
          {"wrenches", wrenches},
          {"com", vectorJson(c.com)},
          {"time_s", r.time_s},
          {"iterations", r.iterations},
          {"ik_residual", {{"position", res_p}, {"orientation", res_o}}},
          {"statics_residual",
           {{"force", c.statics.force_residual}, {"moment", c.statics.moment_residual}}},
          {"displacement", displacement},
          {"collisions", collisions},
          {"failures",
           {{"collision", r.failures.collision},
            {"stability", r.failures.stability},
            {"ik", r.failures.ik},
            {"failed_candidates", r.failures.failed_candidates}}},
          {"timing",
           {{"ik_calls", r.ik_calls},
            {"cs_calls", r.cs_calls},
            {"cc_calls", r.cc_calls},
            {"ik_time_s", r.ik_time_s},
            {"cs_time_s", r.cs_time_s},
            {"cc_time_s", r.cc_time_s}}}};
}

inline Json statsJson(const SequenceStats& s) {
  return {{"calls", s.calls},
          {"t_mean_s", s.t_mean_s},
          {"t_success_mean_s", s.t_success_mean_s},
          {"t_hik_ms", s.t_hik_ms},
          {"t_cs_ms", s.t_cs_ms},
          {"t_cc_ms", s.t_cc_ms},
          {"iterations_mean", s.iterations_mean},
          {"iterations_eq23", s.iterations_eq23},
          {"iterations_per_s", s.iterations_per_s},
          {"success_rate", s.success_rate},
          {"fail_cc_pct", s.fail_cc_pct},
          {"fail_cs_pct", s.fail_cs_pct}};
}

}  // namespace nspg::cli
