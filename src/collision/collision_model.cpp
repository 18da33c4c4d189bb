#include "nspg/collision/collision_model.hpp"

#include <coal/BVH/BVH_model.h>
#include <coal/shape/convex.h>
#include <coal/shape/geometric_shapes.h>

#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "collision/collision_geometry.hpp"
#include "collision/collision_model_impl.hpp"
#include "collision/mesh_analysis.hpp"
#include "collision/self_collision_matrix.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/pinocchio.hpp"
#include "util/file_cache.hpp"

namespace nspg {

CollisionModel::CollisionModel(const RobotModel& robot, const CollisionModelOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.kinematics = &pinocchioModel(robot);
  r.urdf = robot.urdfPath();
  r.postures = robot.referencePostures();
  try {
    pinocchio::urdf::buildGeom(r.model(), r.urdf, pinocchio::COLLISION, r.geom,
                               robot.packageDirs());
  } catch (const std::exception& e) {
    throw Error(r.urdf + ": loading the collision geometry failed: " + e.what());
  }
  const FileCache cache(options.self_collision.use_cache
                            ? selfCollisionCacheDir(options.self_collision)
                            : std::string());
  auto elements =
      chooseCollisionGeometry(r, robot.source().collision, options.max_hull_volume_ratio, cache);
  buildSelfCollisionPairs(robot, r, options.self_collision);
  applyReferencePostureRule(r, elements, cache);
  buildGeometryPairs(r);
}

CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

const std::vector<std::string>& CollisionModel::links() const { return impl_->collision_links; }
int CollisionModel::numGeometries() const { return static_cast<int>(impl_->geom.ngeoms); }
const std::vector<LinkPair>& CollisionModel::pairs() const { return impl_->pairs; }
const std::vector<DisabledPair>& CollisionModel::disabledPairs() const { return impl_->disabled; }
const std::string& CollisionModel::disabledPairsSource() const { return impl_->disabled_source; }
const std::vector<CollisionGeometryInfo>& CollisionModel::geometryInfo() const {
  return impl_->geometry_info;
}
const std::vector<PostureCollision>& CollisionModel::referencePostureCollisions() const {
  return impl_->posture_collisions;
}
const std::vector<std::string>& CollisionModel::warnings() const { return impl_->warnings; }

Eigen::Vector3d CollisionModel::boundingCentre(int g) const {
  return impl_->geom_center.at(static_cast<std::size_t>(g));
}
double CollisionModel::boundingRadius(int g) const {
  return impl_->geom_radius.at(static_cast<std::size_t>(g));
}
int CollisionModel::geometryLink(int g) const {
  return impl_->geom_link.at(static_cast<std::size_t>(g));
}

namespace {

/// A Coal shape as a CollisionShape (an unknown kind: its local bounding box).
void describeShape(const coal::CollisionGeometry& g, CollisionShape& s) {
  using Type = CollisionShape::Type;
  if (const auto* c = dynamic_cast<const coal::ConvexBase*>(&g)) {
    s.type = Type::Convex;
    if (c->points)
      s.vertices.assign(c->points->begin(),
                        c->points->begin() + static_cast<std::ptrdiff_t>(c->num_points));
  } else if (const auto* b = dynamic_cast<const coal::Box*>(&g)) {
    s.type = Type::Box;
    s.size = 2 * b->halfSide;
  } else if (const auto* cy = dynamic_cast<const coal::Cylinder*>(&g)) {
    s.type = Type::Cylinder;
    s.size = Eigen::Vector3d(cy->radius, cy->radius, 2 * cy->halfLength);
  } else if (const auto* ca = dynamic_cast<const coal::Capsule*>(&g)) {
    s.type = Type::Capsule;
    s.size = Eigen::Vector3d(ca->radius, ca->radius, 2 * ca->halfLength);
  } else if (const auto* sp = dynamic_cast<const coal::Sphere*>(&g)) {
    s.type = Type::Sphere;
    s.size = Eigen::Vector3d::Constant(sp->radius);
  } else if (const auto* m = dynamic_cast<const coal::BVHModelBase*>(&g); m && m->vertices) {
    s.type = Type::Mesh;
    s.vertices = meshVertices(*m);
    s.triangles = meshTriangles(*m);
  } else {
    s.type = Type::Box;
    s.size = 2 * g.aabb_local.max_.cwiseAbs().cwiseMax(g.aabb_local.min_.cwiseAbs());
  }
}

}  // namespace

std::vector<CollisionShape> CollisionModel::shapes() const {
  std::vector<CollisionShape> out;
  for (const auto& go : impl_->geom.geometryObjects) {
    CollisionShape s;
    s.name = go.name;
    s.link = impl_->model().frames[go.parentFrame].name;
    describeShape(*go.geometry, s);
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<Eigen::Isometry3d> CollisionModel::placements(const RobotModel& robot,
                                                          const RobotData& data) const {
  const pinocchio::Data& d = pinocchioData(data);
  if (&pinocchioModel(robot) != impl_->kinematics || d.oMi.size() != impl_->model().joints.size())
    throw Error("collision model: placements asked with another robot than its own");
  std::vector<Eigen::Isometry3d> out;
  for (const auto& go : impl_->geom.geometryObjects) {
    const pinocchio::SE3 M =
        go.parentJoint > 0 ? d.oMi[go.parentJoint] * go.placement : go.placement;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = M.rotation();
    T.translation() = M.translation();
    out.push_back(T);
  }
  return out;
}

CollisionData::CollisionData(const CollisionModel& model)
    : impl_(std::make_unique<Impl>(CollisionModelAccess::impl(model))) {}
CollisionData::~CollisionData() = default;
CollisionData::CollisionData(CollisionData&&) noexcept = default;
CollisionData& CollisionData::operator=(CollisionData&&) noexcept = default;

bool adjacentLinks(const CollisionModel::Impl& r, int la, int lb) {
  const int ja = r.link_joint[static_cast<std::size_t>(la)];
  const int jb = r.link_joint[static_cast<std::size_t>(lb)];
  return ja == jb || static_cast<int>(r.model().parents[static_cast<std::size_t>(ja)]) == jb ||
         static_cast<int>(r.model().parents[static_cast<std::size_t>(jb)]) == ja;
}

CollisionModel::Impl meshView(const CollisionModel::Impl& r) {
  CollisionModel::Impl v = r;
  v.geom = r.mesh_geom;
  v.geom_source.resize(v.geom.geometryObjects.size());
  for (std::size_t g = 0; g < v.geom_source.size(); ++g) v.geom_source[g] = static_cast<int>(g);
  computeGeometryBounds(v);
  v.geom_pairs.clear();
  return v;
}

}  // namespace nspg
