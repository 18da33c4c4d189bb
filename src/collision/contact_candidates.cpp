// The frames a robot stands on, found from its geometry in a posture (docs/robots.md,
// "Contact frames").

#include "nspg/collision/contact_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/geometry.hpp>
#include <pinocchio/algorithm/jacobian.hpp>

#include "collision/collision_model_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"

namespace nspg {

const char* toString(ContactCandidateKind kind) {
  switch (kind) {
    case ContactCandidateKind::Sole:
      return "sole";
    case ContactCandidateKind::Foot:
      return "foot";
    case ContactCandidateKind::Wheel:
      return "wheel";
  }
  return "?";
}

namespace {

/// The world-aligned Jacobian of joint j's placement (6 × nv: linear, then angular).
Eigen::Matrix<double, 6, Eigen::Dynamic> jointJacobianWorld(const RobotModel& model,
                                                            RobotData& data, std::size_t j) {
  const auto& m = pinocchioModel(model);
  auto& d = pinocchioData(data);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, m.nv);
  J.setZero();
  pinocchio::computeJointJacobians(m, d);
  pinocchio::getJointJacobian(m, d, static_cast<pinocchio::JointIndex>(j),
                              pinocchio::LOCAL_WORLD_ALIGNED, J);
  return J;
}

constexpr double kTilt =
    0.05;  // rad: support directions about -z that find a flat bottom's corners
constexpr int kDirections = 16;
constexpr double kNear = 0.005;     // m: frames this close to the best count as equally close
constexpr double kVertical = 0.99;  // cos of the largest tilt of a frame's z axis taken as vertical
constexpr double kSoleTilt = 0.966;  // cos 15°: the largest tilt of a sole frame in the posture

/// Points of geometry g farthest along `down` and along directions tilted by kTilt about it: a
/// flat bottom's corners, or a rounded bottom's lowest point and its near neighbours. A shape
/// the GJK can't take (a mesh) gives its placed box's corners.
void bottomPoints(const RobotGeometry& geometry, NarrowPhase& narrow, int g,
                  const Eigen::Vector3d& down, std::vector<Eigen::Vector3d>& out) {
  const PreparedGeometry& p = geometry.prepared(g);
  const GeometryWorld& w = geometry.world(g);
  if (p.convex == nullptr) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      out.push_back(w.obb.c + w.obb.R * s.cwiseProduct(w.obb.h));
    }
    return;
  }
  const Eigen::Vector3d u = down.unitOrthogonal(), v = down.cross(u);
  out.push_back(narrow.support(*p.convex, w.tf, down));
  for (int k = 0; k < kDirections; ++k) {
    const double a = 2 * M_PI * k / kDirections;
    out.push_back(narrow.support(
        *p.convex, w.tf,
        std::cos(kTilt) * down + std::sin(kTilt) * (std::cos(a) * u + std::sin(a) * v)));
  }
}

/// The points of `points` within `tolerance` of the lowest along -`up`, and that lowest height.
std::vector<Eigen::Vector3d> footprint(const std::vector<Eigen::Vector3d>& points,
                                       const Eigen::Vector3d& up, double tolerance,
                                       double& lowest) {
  lowest = std::numeric_limits<double>::infinity();
  for (const auto& p : points) lowest = std::min(lowest, up.dot(p));
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points)
    if (up.dot(p) <= lowest + tolerance) out.push_back(p);
  return out;
}

/// The footprint's box in frame M's x, y coordinates.
void extents(const std::vector<Eigen::Vector3d>& foot, const pinocchio::SE3& M, Eigen::Vector2d& lo,
             Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const auto& p : foot) {
    const Eigen::Vector2d r = (M.rotation().transpose() * (p - M.translation())).head<2>();
    lo = lo.cwiseMin(r);
    hi = hi.cwiseMax(r);
  }
}

/// A wheel turns on an unbounded joint about a horizontal axis through its geometry's centre.
bool isWheel(const Robot& model, RobotData& data, const RobotGeometry& geometry, int link) {
  const CollisionModel::Impl& rm = CollisionModelAccess::impl(model.collision());
  const auto joint = static_cast<std::size_t>(
      jointOfLink(rm.model(), rm.collision_links[static_cast<std::size_t>(link)]));
  const auto& unbounded = model.unboundedRevoluteJoints();
  if (rm.model().joints[joint].nv() != 1) return false;
  if (rm.model().joints[joint].nq() != 2 &&
      std::find(unbounded.begin(), unbounded.end(), rm.model().names[joint]) == unbounded.end())
    return false;
  const Eigen::Matrix<double, 6, Eigen::Dynamic> J = jointJacobianWorld(model, data, joint);
  const Eigen::Vector3d axis = J.block<3, 1>(3, rm.model().joints[joint].idx_v()).normalized();
  const Eigen::Vector3d origin = pinocchioData(data).oMi[joint].translation();
  const auto& gs = geometry.linkGeometries(link);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  for (int g : gs) {
    centre += geometry.world(g).sphere / static_cast<double>(gs.size());
    radius = std::max(radius, geometry.prepared(g).sphere_radius);
  }
  const Eigen::Vector3d off = centre - origin;
  return std::abs(axis.z()) < 0.3 && (off - axis.dot(off) * axis).norm() < 0.25 * radius;
}

}  // namespace

std::vector<ContactCandidate> contactCandidates(const Robot& model, const Eigen::VectorXd& q,
                                                const ContactCandidateOptions& options) {
  if (q.size() != model.nq())
    throw Error("contact candidates: q has " + std::to_string(q.size()) + " entries, robot '" +
                model.name() + "' has nq = " + std::to_string(model.nq()));
  if (!q.allFinite()) throw Error("contact candidates: q has a non-finite entry");
  const CollisionModel::Impl& rm = CollisionModelAccess::impl(model.collision());
  PlacedGeometry placed(model, q);
  RobotData& data = placed.data;
  const RobotGeometry& geometry = placed.geometry;
  NarrowPhase& narrow = placed.narrow;

  // Each collision link's lowest points and lowest height.
  const std::size_t nlinks = rm.collision_links.size();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  std::vector<std::vector<Eigen::Vector3d>> bottom(nlinks);
  std::vector<double> low(nlinks, std::numeric_limits<double>::infinity());
  double robot_low = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < nlinks; ++l) {
    for (int g : geometry.linkGeometries(static_cast<int>(l)))
      bottomPoints(geometry, narrow, g, -up, bottom[l]);
    footprint(bottom[l], up, 0, low[l]);
    robot_low = std::min(robot_low, low[l]);
  }
  auto linkIndex = [&](const std::string& name) {
    const auto it = std::find(rm.collision_links.begin(), rm.collision_links.end(), name);
    return it == rm.collision_links.end() ? -1 : static_cast<int>(it - rm.collision_links.begin());
  };
  const auto& oMf = pinocchioData(data).oMf;

  std::vector<ContactCandidate> out;
  const auto& chains = model.chains();
  for (std::size_t c = 0; c < chains.size(); ++c) {
    const auto& links = chains[c].links;
    int best = -1;
    for (const auto& name : links) {
      const int l = linkIndex(name);
      if (l >= 0 &&
          (best < 0 || low[static_cast<std::size_t>(l)] < low[static_cast<std::size_t>(best)]))
        best = l;
    }
    if (best < 0 || low[static_cast<std::size_t>(best)] > robot_low + options.leg_height) continue;
    std::vector<int> frames;  // the frames on the chain's links
    for (int f = 0; f < model.numFrames(); ++f)
      if (std::find(links.begin(), links.end(), model.frameLink(f)) != links.end())
        frames.push_back(f);
    auto isBody = [&](int f) {
      return rm.model().frames[static_cast<std::size_t>(f)].type == pinocchio::BODY;
    };

    ContactCandidate cc;
    cc.link = rm.collision_links[static_cast<std::size_t>(best)];
    cc.chain = static_cast<int>(c);
    auto place = [&](int f, const Eigen::Vector3d& ground) {
      const auto& M = oMf[static_cast<std::size_t>(f)];
      cc.frame = model.frameName(f);
      cc.position = M.translation();
      cc.ground_point = M.rotation().transpose() * (ground - M.translation());
      cc.clearance = -cc.ground_point.z();
      const Eigen::Vector3d x = M.rotation().col(0);
      cc.yaw = std::atan2(x.y(), x.x());
    };

    // A sole: a frame near vertical on the bottom of the link's footprint along the frame's
    // own -z (a foot pitched in the posture still has its sole), wide both ways; the frame
    // closest to the footprint's centre, a link's own frame preferred within kNear.
    double best_score = std::numeric_limits<double>::infinity();
    for (int f : frames) {
      const auto& M = oMf[static_cast<std::size_t>(f)];
      const Eigen::Vector3d z = M.rotation().col(2);
      if (z.z() < kSoleTilt) continue;
      std::vector<Eigen::Vector3d> points;
      for (int g : geometry.linkGeometries(best)) bottomPoints(geometry, narrow, g, -z, points);
      double h0 = 0;
      const auto foot = footprint(points, z, options.footprint_tolerance, h0);
      if (std::abs(z.dot(M.translation()) - h0) > options.footprint_tolerance) continue;
      Eigen::Vector2d lo, hi;
      extents(foot, M, lo, hi);
      if ((hi - lo).minCoeff() < options.min_sole_size) continue;
      const Eigen::Vector2d mid = 0.5 * (lo + hi);
      const double score = mid.norm() + (isBody(f) ? 0.0 : kNear);
      if (score >= best_score) continue;
      best_score = score;
      place(f, M.act(Eigen::Vector3d(mid.x(), mid.y(), h0 - z.dot(M.translation()))));
      cc.kind = ContactCandidateKind::Sole;
      cc.type = ContactType::Surface;
      cc.half_size = hi.cwiseMin(-lo).cwiseMax(0.0);
    }
    if (cc.kind != ContactCandidateKind::Sole) {
      // A foot or a wheel: the frame closest to the centre of the world footprint; within
      // kNear, one whose z axis is vertical (the normal of an upright wheel), then a link's own.
      double z0 = 0;
      const auto foot =
          footprint(bottom[static_cast<std::size_t>(best)], up, options.footprint_tolerance, z0);
      Eigen::Vector3d lo = foot.front(), hi = foot.front();
      for (const auto& p : foot) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const Eigen::Vector3d centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), z0);
      int frame = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (int f : frames) {
        const auto& Mf = oMf[static_cast<std::size_t>(f)];
        const double d = (Mf.translation() - centre).norm() +
                         (Mf.rotation()(2, 2) > kVertical ? 0.0 : 2 * kNear) +
                         (isBody(f) ? 0.0 : kNear);
        if (d < best_d) {
          best_d = d;
          frame = f;
        }
      }
      if (frame < 0) continue;
      place(frame, centre);
      cc.clearance = cc.position.z() - z0;
      if (isWheel(model, data, geometry, best)) {
        cc.kind = ContactCandidateKind::Wheel;
        cc.upright = true;
      } else if (const BallFoot* ball = model.ballFoot(frame)) {
        // the contact is where the ball touches: its lowest point
        cc.ball_radius = ball->radius;
        cc.position = oMf[static_cast<std::size_t>(frame)].act(ball->centre) -
                      ball->radius * Eigen::Vector3d::UnitZ();
        cc.clearance = cc.position.z() - z0;
      }
    }
    out.push_back(std::move(cc));
  }
  return out;
}

Contact toContact(const ContactCandidate& candidate, double friction) {
  Contact c;
  c.frame = candidate.frame;
  c.type = candidate.type;
  c.position = candidate.position;
  c.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(candidate.yaw, Eigen::Vector3d::UnitZ()));
  c.friction = friction;
  c.half_size = candidate.half_size;
  c.upright = candidate.upright;
  return c;
}

std::vector<FrameSpec> groundFrames(const std::vector<ContactCandidate>& candidates,
                                    double max_clearance) {
  std::vector<FrameSpec> out;
  for (const auto& c : candidates)
    if (c.clearance > max_clearance) {
      FrameSpec f;
      f.name = c.frame + "_ground";
      f.parent = c.frame;
      f.placement.translation() = c.ground_point;
      out.push_back(f);
    }
  return out;
}

std::vector<std::string> contactCandidateWarnings(const RobotModel& model,
                                                  const std::vector<ContactCandidate>& candidates,
                                                  const std::string& posture,
                                                  double max_clearance) {
  std::vector<std::string> out;
  if (candidates.empty())
    out.push_back("no contact frames found at posture '" + posture +
                  "': no chain's collision geometry reaches within " + "5 cm" +
                  " of the robot's lowest point (links without collision geometry are not seen)");
  const auto frames = groundFrames(candidates, max_clearance);
  char mm[32], xyz[128];
  std::size_t k = 0;
  for (const auto& c : candidates) {
    if (c.clearance <= max_clearance) continue;
    const FrameSpec& f = frames[k++];
    std::snprintf(mm, sizeof mm, "%.1f", 1000 * c.clearance);
    const Eigen::Vector3d& g = f.placement.translation();
    std::snprintf(xyz, sizeof xyz, "[%.4f, %.4f, %.4f]", g.x(), g.y(), g.z());
    out.push_back(
        "contact frame '" + c.frame + "' (chain '" +
        model.chains()[static_cast<std::size_t>(c.chain)].name + "') is " + mm +
        " mm above the lowest point of link '" + c.link + "' at posture '" + posture +
        "': a contact at it starts the link that far below the contact's plane (1 cm may sink) "
        "or off the contact point (1 cm may touch); "
        "give a frame on the ground, in the robot mapping: 'frames: {" +
        f.name + ": {parent: " + f.parent + ", position: " + xyz + "}}'");
  }
  return out;
}

FlatGroundStance flatGroundStance(const std::vector<ContactCandidate>& candidates,
                                  double friction) {
  FlatGroundStance s;
  s.floor_height = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates)
    s.floor_height = std::min(s.floor_height, c.position.z() - c.clearance);
  if (candidates.empty()) s.floor_height = 0;
  for (const auto& c : candidates) {
    Contact k = toContact(c, friction);
    k.position.z() = s.floor_height + c.clearance;
    s.stance.contacts.push_back(k);
  }
  return s;
}

}  // namespace nspg
