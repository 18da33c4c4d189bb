#include "nspg/trajectory/transition_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "nspg/collision/clearance.hpp"
#include "nspg/collision/collision_checker.hpp"
#include "nspg/core/error.hpp"
#include "nspg/generator/sequence.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/trajectory/wheel.hpp"

namespace nspg {

struct TransitionChecker::Impl {
  const Robot& robot;
  TransitionCheckOptions options;
  Environment none;
  CollisionChecker geometry;                    // only for the links' world boxes
  std::unique_ptr<CollisionChecker> clearance;  // the samples' distances to the obstacles
  PostureChecker checker;
  ContactProjection projection;
  RobotData data;
  std::vector<int> link_frames;

  static PostureCheckOptions checkOptions(const TransitionCheckOptions& o) {
    PostureCheckOptions c = o.check;
    c.eps_position = o.max_contact_drift;
    return c;
  }

  Impl(const Robot& r, const Environment* env, const TransitionCheckOptions& o)
      : robot(r),
        options(o),
        geometry(r, none),
        checker(r, env, checkOptions(o)),
        projection(r, o.projection),
        data(r) {
    if (!(o.resolution > 0) || !std::isfinite(o.resolution))
      throw Error("transition check: resolution must be positive, got " +
                  std::to_string(o.resolution));
    if (!(o.max_contact_drift > 0) || !std::isfinite(o.max_contact_drift))
      throw Error("transition check: max_contact_drift must be positive, got " +
                  std::to_string(o.max_contact_drift));
    for (const auto& link : r.collision().links()) link_frames.push_back(r.frameId(link));
    if (o.clearance_stride < 1)
      throw Error("transition check: clearance_stride must be at least 1, got " +
                  std::to_string(o.clearance_stride));
    if (env && o.clearance_range > 0) clearance = std::make_unique<CollisionChecker>(r, *env);
  }

  struct LinkPose {
    Eigen::Vector3d origin;
    Eigen::Matrix3d rotation;
    double reach;  // the farthest point of the link's geometry from its frame's origin
  };

  void poses(const Eigen::VectorXd& q, std::vector<LinkPose>& out) {
    forwardKinematics(robot, data, q);
    out.resize(link_frames.size());
    for (std::size_t l = 0; l < link_frames.size(); ++l) {
      const Eigen::Isometry3d T = framePlacement(robot, data, link_frames[l]);
      const Eigen::AlignedBox3d box = geometry.linkBounds(data, static_cast<int>(l));
      double reach = 0;
      if (!box.isEmpty())
        for (int c = 0; c < 8; ++c)
          reach = std::max(
              reach, (box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)) - T.translation())
                         .norm());
      out[l] = {T.translation(), T.linear(), reach};
    }
  }

  /// An upper bound on any link point's displacement from pose a to pose b.
  static double moved(const std::vector<LinkPose>& a, const std::vector<LinkPose>& b) {
    double worst = 0;
    for (std::size_t l = 0; l < a.size(); ++l) {
      const double angle = Eigen::AngleAxisd(a[l].rotation.transpose() * b[l].rotation).angle();
      worst = std::max(worst, (b[l].origin - a[l].origin).norm() + angle * a[l].reach);
    }
    return worst;
  }
};

Stance commonStance(const Stance& from, const Stance& to) {
  Stance common;
  for (const auto& a : from.contacts)
    for (const auto& b : to.contacts)
      if (a.frame == b.frame && (a.position - b.position).norm() < 1e-9 &&
          a.orientation.angularDistance(b.orientation) < 1e-9)
        common.contacts.push_back(a);
  return common;
}

TransitionChecker::TransitionChecker(const Robot& robot, const Environment* environment,
                                     const TransitionCheckOptions& options)
    : impl_(std::make_unique<Impl>(robot, environment, options)) {}

TransitionChecker::~TransitionChecker() = default;

std::vector<double> TransitionChecker::sampleTimes(const CubicSegment& segment) {
  Impl& s = *impl_;
  const double T = segment.duration();
  if (T <= 0) return {0.0};
  std::vector<Impl::LinkPose> previous, current;
  Eigen::VectorXd q;
  for (int n = 8;; n *= 2) {
    if (n > s.options.max_samples)
      throw Error("transition check: the segment needs more than " +
                  std::to_string(s.options.max_samples) + " samples at a resolution of " +
                  std::to_string(s.options.resolution) + " m");
    segment.configuration(0, q);
    s.poses(q, previous);
    bool fine = true;
    for (int i = 1; i <= n && fine; ++i) {
      segment.configuration(T * i / n, q);
      s.poses(q, current);
      fine = Impl::moved(previous, current) <= s.options.resolution;
      std::swap(previous, current);
    }
    if (fine) {
      std::vector<double> t(static_cast<std::size_t>(n) + 1);
      for (int i = 0; i <= n; ++i) t[static_cast<std::size_t>(i)] = T * i / n;
      return t;
    }
  }
}

std::vector<RollingContact> rollingContacts(const RobotModel& robot, const Stance& from,
                                            const Stance& to, const Eigen::VectorXd& q) {
  std::vector<RollingContact> out;
  const std::vector<WheelJoints> wheels = findWheels(robot, from, q);
  for (const auto& a : from.contacts)
    for (const auto& w : wheels) {
      if (w.contact_frame != a.frame) continue;
      for (const auto& b : to.contacts)
        if (b.frame == a.frame && (a.position - b.position).norm() >= 1e-9 &&
            a.rotation().col(2).dot(b.rotation().col(2)) > 1 - 1e-9)
          out.push_back({a, b, w});
    }
  return out;
}

/// The samples of one segment as the check takes them: the held stance (the contacts kept,
/// the rolling ones where they are along their straight lines) and the exemptions (a lifting
/// foot touches the floor at its contact until it is off, a placed one from when it is down:
/// their exemptions hold for the whole segment; a rolling wheel's where it is).
struct TransitionChecker::Walk {
  Walk(Impl& s, const CubicSegment& segment, const Stance& from, const Stance& to)
      : s(s),
        segment(segment),
        stability(stabilityStance(from, to)),
        common(commonStance(from, to)) {
    segment.configuration(0, q);
    rolling = rollingContacts(s.robot, from, to, q);
    held = common;
    for (const auto& r : rolling) held.contacts.push_back(r.from);
    exempt = from;
    for (const auto& b : to.contacts) {
      bool kept = false;
      for (const auto& a : common.contacts) kept = kept || a.frame == b.frame;
      if (!kept) exempt.contacts.push_back(b);
    }
    exempt_rolling = exempt.contacts.size();
    for (const auto& r : rolling) exempt.contacts.push_back(r.from);
  }

  /// Sample i of n + 1 at time t: `checked` the q the check takes (the ends as they are, the
  /// samples between projected onto the held contacts).
  void at(std::size_t i, std::size_t count, double t) {
    segment.configuration(t, q);
    checked = q;
    if (i == 0 || i + 1 == count) return;
    // The rolling contacts as far along their lines as the segment is along Δ.
    const double sigma = segment.progress(t);
    for (std::size_t k = 0; k < rolling.size(); ++k) {
      Contact& c_k = held.contacts[common.size() + k];
      c_k.position = (1 - sigma) * rolling[k].from.position + sigma * rolling[k].to.position;
      c_k.orientation = rolling[k].from.orientation.slerp(sigma, rolling[k].to.orientation);
      exempt.contacts[exempt_rolling + k] = c_k;
    }
    if (!held.contacts.empty()) {
      worst_drift_before = std::max(worst_drift_before, s.projection.drift(held, q));
      checked = s.projection.project(held, q).q;
    }
  }

  Impl& s;
  const CubicSegment& segment;
  const Stance stability, common;
  std::vector<RollingContact> rolling;
  Stance held, exempt;
  std::size_t exempt_rolling = 0;
  Eigen::VectorXd q, checked;
  double worst_drift_before = 0;
};

TransitionSamples TransitionChecker::samples(const CubicSegment& segment, const Stance& from,
                                             const Stance& to) {
  Walk w(*impl_, segment, from, to);
  TransitionSamples out;
  out.times = sampleTimes(segment);
  for (std::size_t i = 0; i < out.times.size(); ++i) {
    w.at(i, out.times.size(), out.times[i]);
    out.q.push_back(w.checked);
  }
  return out;
}

TransitionCheck TransitionChecker::check(const CubicSegment& segment, const Stance& from,
                                         const Stance& to, const CancellationToken* cancel) {
  Impl& s = *impl_;
  TransitionCheck out;
  Walk w(s, segment, from, to);
  const std::vector<double> times = sampleTimes(segment);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (cancel && cancel->cancelled()) throw Cancelled(cancel->signal());
    const double t = times[i];
    w.at(i, times.size(), t);
    PostureCheck c;
    const Stance* on = &from;
    if (i == 0) {
      c = s.checker.check(from, from, w.checked);  // q_from
    } else if (i + 1 == times.size()) {
      c = s.checker.check(to, w.stability, w.checked);  // q_to, as the NSPG made it
      on = &to;
    } else {
      c = s.checker.check(w.held, w.held, w.checked, &w.exempt);
      out.worst_drift = std::max(out.worst_drift, c.worst_position);
      on = &w.exempt;
    }
    out.worst_drift_before = w.worst_drift_before;
    const bool measured =
        i % static_cast<std::size_t>(s.options.clearance_stride) == 0 || i + 1 == times.size();
    if (s.clearance && c.feasible && measured) {
      forwardKinematics(s.robot, s.data, w.checked);
      out.min_clearance =
          std::min(out.min_clearance,
                   environmentClearance(*s.clearance, s.data, *on, s.options.clearance_range));
    }
    out.times.push_back(t);
    out.q.push_back(w.checked);
    ++out.samples;
    if (!c.feasible) {
      out.first_failure = out.samples - 1;
      out.first_failure_time = t;
      out.reason = c.reasons;
      return out;
    }
  }
  out.feasible = true;
  return out;
}

}  // namespace nspg
