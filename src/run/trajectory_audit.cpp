#include "nspg/run/trajectory_audit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "nspg/core/error.hpp"
#include "nspg/ik/contact_task.hpp"
#include "nspg/robot/kinematics.hpp"

namespace nspg {
namespace {

const Stance& keyframeStance(const RunResult& r, int repetition, const TrajectoryKeyframe& k,
                             const Stance* first) {
  if (k.posture < 0) {
    if (!first) throw Error("trajectory audit: a start keyframe before any posture");
    return *first;  // q_start, taken on the first stance
  }
  if (k.posture >= static_cast<long>(r.postures.size()))
    throw Error("trajectory audit: keyframe posture " + std::to_string(k.posture) +
                " is not in the result");
  if (k.waypoint < 0) return r.postures[static_cast<std::size_t>(k.posture)].stance;
  for (const auto& t : r.transitions)
    if (t.repetition == repetition && t.to == k.posture &&
        k.waypoint < static_cast<int>(t.waypoints.size()))
      return t.waypoints[static_cast<std::size_t>(k.waypoint)].stance;
  throw Error("trajectory audit: posture " + std::to_string(k.posture) + " has no waypoint " +
              std::to_string(k.waypoint));
}

/// The distance from p to the segment [a, b].
double toSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

TrajectoryAudit auditTrajectory(const RobotModel& robot, const RunResult& r, const RunTrajectory& t,
                                double max_drift) {
  TrajectoryAudit out;
  RobotData data(robot);
  std::vector<Eigen::Vector3d> origins(static_cast<std::size_t>(robot.numFrames())), before;
  const Eigen::VectorXd &lo = robot.lowerPositionLimits(), &hi = robot.upperPositionLimits(),
                        &vmax = robot.velocityLimits();
  const Stance* first = nullptr;
  for (const auto& tr : r.transitions)
    if (tr.repetition == t.repetition && tr.interpolated) {
      first = &r.postures.at(static_cast<std::size_t>(tr.to)).stance;
      break;
    }
  Eigen::VectorXd d;
  for (std::size_t p = 0; p < t.pieces.size(); ++p) {
    const TrajectoryPiece& piece = t.pieces[p];
    const Trajectory& tr = piece.trajectory;
    std::vector<const Stance*> stances;  // each keyframe's
    for (const auto& k : piece.keyframes)
      stances.push_back(&keyframeStance(r, t.repetition, k, first));
    std::size_t key = 0;  // samples after keyframe `key`, up to key + 1
    for (std::size_t i = 0; i < tr.times.size(); ++i) {
      const Eigen::VectorXd& q = tr.q[i];
      const auto at = [&] {
        return "piece " + std::to_string(p) + ", t = " + std::to_string(tr.times[i]) + " s, ";
      };
      ++out.samples;
      forwardKinematics(robot, data, q);
      for (int k = 0; k < q.size(); ++k)
        if (std::max(lo[k] - q[k], q[k] - hi[k]) > out.worst_limit) {
          out.worst_limit = std::max(lo[k] - q[k], q[k] - hi[k]);
          out.worst_limit_at = at() + "q index " + std::to_string(k);
        }
      while (key + 1 < piece.keyframes.size() && piece.keyframes[key + 1].time < tr.times[i]) ++key;
      if (i > 0 && key + 1 < piece.keyframes.size()) {
        const Stance &a = *stances[key], &b = *stances[key + 1];
        double worst = 0;
        std::string frame;
        for (const auto& ca : a.contacts)
          for (const auto& cb : b.contacts) {
            if (ca.frame != cb.frame) continue;
            const Eigen::Vector3d x = contactPoint(robot, data, robot.frameId(ca.frame), ca);
            const double e = toSegment(x, ca.position, cb.position);
            if (e > worst) worst = e, frame = ca.frame;
          }
        if (worst > max_drift) ++out.drift_over;
        if (worst > out.worst_drift) {
          out.worst_drift = worst;
          out.worst_drift_at = at() + "frame " + frame;
        }
      }
      if (i > 0) {
        const double dt = tr.times[i] - tr.times[i - 1];
        difference(robot, tr.q[i - 1], q, d);
        double ratio = 0;
        std::string joint;
        for (int k = 0; k < robot.nv(); ++k)
          if (std::isfinite(vmax[k]) && vmax[k] > 0 && std::abs(d[k]) / dt / vmax[k] > ratio)
            ratio = std::abs(d[k]) / dt / vmax[k], joint = "v index " + std::to_string(k);
        if (robot.rootJoint() == RootJoint::FreeFlyer) {
          const double lin = d.head<3>().norm() / dt / t.options.base_linear_velocity,
                       ang = d.segment<3>(3).norm() / dt / t.options.base_angular_velocity;
          if (std::max(lin, ang) > ratio) ratio = std::max(lin, ang), joint = "the base";
        }
        if (ratio > out.worst_velocity_ratio) {
          out.worst_velocity_ratio = ratio;
          out.worst_velocity_at = at() + joint;
        }
      }
      std::swap(before, origins);
      origins.resize(before.size());
      for (std::size_t f = 0; f < origins.size(); ++f) {
        origins[f] = framePlacement(robot, data, static_cast<int>(f)).translation();
        if (i > 0) out.worst_step = std::max(out.worst_step, (origins[f] - before[f]).norm());
      }
    }
  }
  return out;
}

}  // namespace nspg
