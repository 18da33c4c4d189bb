#include "nspg/planning/support_surface.hpp"

#include <cmath>

#include "nspg/core/error.hpp"

namespace nspg {

std::optional<Eigen::Vector3d> SupportSurface::pointAt(double x, double y) const {
  if (x < min.x() || x > max.x() || y < min.y() || y > max.y()) return std::nullopt;
  const double z =
      point.z() - (normal.x() * (x - point.x()) + normal.y() * (y - point.y())) / normal.z();
  return Eigen::Vector3d(x, y, z);
}

SupportSurface supportFromObstacle(const Obstacle& o) {
  SupportSurface s;
  s.name = o.name;
  const Eigen::Matrix3d R = o.pose.linear();
  if (o.type == ObstacleType::HalfSpace) {
    s.normal = R.col(2).normalized();
    s.point = o.pose.translation();
    if (s.normal.z() < kMinSupportNormalZ)
      throw Error("obstacle '" + o.name + "': a half-space steeper than 60 degrees (normal " +
                  std::to_string(s.normal.z()) + " along z) can't support a contact");
    return s;
  }
  if (o.type != ObstacleType::Box)
    throw Error("obstacle '" + o.name +
                "': only a half-space or a box top can be a support (give a plane for a mesh "
                "or a point cloud: {name, point, normal, region})");
  if (std::abs(R(2, 2)) < 1 - 1e-9)
    throw Error("obstacle '" + o.name + "': a box whose z axis is not vertical has no top face");
  s.normal = Eigen::Vector3d::UnitZ();
  s.point = o.pose.translation() + Eigen::Vector3d(0, 0, o.size.z() / 2);
  // the top face's corners, in x, y
  const Eigen::Vector2d h = o.size.head<2>() / 2;
  s.min.setConstant(std::numeric_limits<double>::infinity());
  s.max = -s.min;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Eigen::Vector3d c = o.pose * Eigen::Vector3d(sx * h.x(), sy * h.y(), 0);
      s.min = s.min.cwiseMin(c.head<2>());
      s.max = s.max.cwiseMax(c.head<2>());
    }
  return s;
}

int supportAt(const std::vector<SupportSurface>& supports, double x, double y,
              Eigen::Vector3d* point) {
  int best = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < supports.size(); ++i) {
    const auto p = supports[i].pointAt(x, y);
    if (p && (best < 0 || p->z() > best_point.z())) {
      best = static_cast<int>(i);
      best_point = *p;
    }
  }
  if (point && best >= 0) *point = best_point;
  return best;
}

Eigen::Quaterniond supportOrientation(const SupportSurface& s, double yaw) {
  const Eigen::Vector3d n = s.normal.normalized();
  Eigen::Vector3d x(std::cos(yaw), std::sin(yaw), 0);
  x = (x - x.dot(n) * n).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = n.cross(x);
  R.col(2) = n;
  return Eigen::Quaterniond(R);
}

}  // namespace nspg
