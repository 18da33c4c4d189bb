#include "collision/ball_feet.hpp"

#include <coal/shape/geometric_shapes.h>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "collision/collision_model_impl.hpp"
#include "collision/narrow_phase.hpp"
#include "collision/robot_geometry.hpp"
#include "nspg/collision/contact_candidates.hpp"
#include "nspg/robot/kinematics.hpp"
#include "nspg/robot/pinocchio.hpp"

namespace nspg {
namespace {

constexpr double kCone = M_PI / 4;        // rad: the directions' half-angle about the axis
constexpr int kRings = 3, kAzimuths = 8;  // directions: the axis and 3 rings of 8
// The largest support error of a ball: 0.5 mm, or a tenth of its radius for a round end that
// is not a sphere (Solo's and Bolt's feet: discs with a rounded rim, their least-squares ball).
constexpr double kFit = 5e-4, kFitShare = 0.1;
constexpr double kMinRadius = 0.002, kMaxRadius = 0.05;  // m
// m: a frame this close to its ball's surface is a contact point as it is (a ground frame)
constexpr double kSurface = 0.005;

}  // namespace

std::vector<BallFoot> findBallFeet(const Robot& model, PlacedGeometry& placed) {
  std::vector<std::string> feet;  // the links a leg touches the ground with
  for (const auto& c : contactCandidates(model, model.defaultPosture()))
    if (c.kind == ContactCandidateKind::Foot) feet.push_back(c.link);
  const CollisionModel::Impl& rm = CollisionModelAccess::impl(model.collision());
  const pinocchio::Model& pm = rm.model();
  const auto& pd = pinocchioData(placed.data);
  const RobotGeometry& geometry = placed.geometry;
  NarrowPhase& narrow = placed.narrow;

  std::vector<BallFoot> out;
  std::vector<Eigen::Vector3d> dirs;
  Eigen::MatrixXd A(1 + kRings * kAzimuths, 4);
  Eigen::VectorXd b(A.rows());
  for (std::size_t l = 0; l < rm.collision_links.size(); ++l) {
    if (std::find(feet.begin(), feet.end(), rm.collision_links[l]) == feet.end()) continue;
    const auto& gs = geometry.linkGeometries(static_cast<int>(l));
    bool convex = !gs.empty();
    for (int g : gs) convex = convex && geometry.prepared(g).convex != nullptr;
    if (!convex) continue;  // a mesh kept as a mesh has no support mapping
    for (int f = 0; f < model.numFrames(); ++f) {
      if (model.frameLink(f) != rm.collision_links[l]) continue;
      const pinocchio::SE3& M = pd.oMf[static_cast<std::size_t>(f)];
      const Eigen::Vector3d o = M.translation();
      const auto joint = pm.frames[static_cast<std::size_t>(f)].parentJoint;
      Eigen::Vector3d axis = o - pd.oMi[joint].translation();
      axis = axis.norm() > 1e-6 ? axis.normalized() : Eigen::Vector3d(-M.rotation().col(2));
      const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
      dirs.assign(1, axis);
      for (int k = 1; k <= kRings; ++k)
        for (int a = 0; a < kAzimuths; ++a) {
          const double t = kCone * k / kRings, phi = 2 * M_PI * a / kAzimuths;
          dirs.push_back(std::cos(t) * axis +
                         std::sin(t) * (std::cos(phi) * u + std::sin(phi) * v));
        }
      // h(d_i) = d_i·c + r, least squares in (c, r)
      for (std::size_t i = 0; i < dirs.size(); ++i) {
        double h = -INFINITY;
        for (int g : gs)
          h = std::max(h, dirs[i].dot(narrow.support(*geometry.prepared(g).convex,
                                                     geometry.world(g).tf, dirs[i])));
        A.row(static_cast<Eigen::Index>(i)) << dirs[i].transpose(), 1.0;
        b[static_cast<Eigen::Index>(i)] = h;
      }
      const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
      const Eigen::Vector3d c = x.head<3>();
      const double r = x[3], error = (A * x - b).cwiseAbs().maxCoeff();
      if (!(error <= std::max(kFit, kFitShare * r)) || r < kMinRadius || r > kMaxRadius ||
          (o - c).norm() > r - kSurface)
        continue;
      BallFoot ball;
      ball.frame = model.frameName(f);
      ball.centre = M.actInv(c);
      ball.radius = r;
      const bool sphere =
          gs.size() == 1 && dynamic_cast<const coal::Sphere*>(geometry.prepared(gs[0]).geometry);
      char fit[64];
      std::snprintf(fit, sizeof fit, " (fit to %.2f mm)", 1e3 * error);
      ball.origin = std::string(sphere ? "sphere" : "geometry") + " of link " +
                    rm.collision_links[l] + (sphere ? "" : fit);
      out.push_back(ball);
    }
  }
  return out;
}

std::vector<double> frameDepths(const Robot& model, PlacedGeometry& placed) {
  const CollisionModel::Impl& rm = CollisionModelAccess::impl(model.collision());
  const auto& pd = pinocchioData(placed.data);
  const RobotGeometry& geometry = placed.geometry;
  NarrowPhase& narrow = placed.narrow;
  coal::Sphere point(1e-9);
  point.computeLocalAABB();
  std::vector<double> out(static_cast<std::size_t>(model.numFrames()), 0.0);
  for (int f = 0; f < model.numFrames(); ++f) {
    const auto it =
        std::find(rm.collision_links.begin(), rm.collision_links.end(), model.frameLink(f));
    if (it == rm.collision_links.end()) continue;
    const coal::Transform3s at(Eigen::Matrix3d::Identity(),
                               pd.oMf[static_cast<std::size_t>(f)].translation());
    Eigen::Vector3d pa, pb;
    for (int g : geometry.linkGeometries(static_cast<int>(it - rm.collision_links.begin()))) {
      const double d =
          narrow.distance(&point, at, geometry.prepared(g).geometry, geometry.world(g).tf, pa, pb);
      out[static_cast<std::size_t>(f)] = std::max(out[static_cast<std::size_t>(f)], -d);
    }
  }
  return out;
}

}  // namespace nspg
