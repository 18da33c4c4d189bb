// The robot (by name or by paths), contacts and stances, obstacles and the environment.

#include <nanobind/eigen/dense.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#include "nspg/collision/environment.hpp"
#include "nspg/collision/robot.hpp"
#include "nspg/io/point_cloud.hpp"
#include "nspg/robot/robot_catalog.hpp"
#include "nspg/stance/contact.hpp"
#include "nspg/stance/stance.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace nspg::python {
namespace {

// Small vectors from Python: any sequence of numbers (a list, a tuple, a numpy array).
template <int N>
using Numbers = std::array<double, N>;
template <int N>
Eigen::Matrix<double, N, 1> vec(const Numbers<N>& a) {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data());
}

// A quaternion as Python sees it: [x, y, z, w] (Pinocchio's and the files' order).
Eigen::Vector4d xyzw(const Eigen::Quaterniond& q) { return q.coeffs(); }
Eigen::Quaterniond quaternion(const Numbers<4>& xyzw) {
  return Eigen::Quaterniond(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

RobotSource sourceFromPaths(const std::string& urdf, const std::string& srdf,
                            const std::vector<std::string>& package_dirs, const std::string& name) {
  RobotSource s;
  s.name = name;
  s.urdf = urdf;
  s.srdf = srdf;
  s.package_dirs = package_dirs;
  return s;
}

}  // namespace

void bindRobot(nb::module_& m) {
  m.def("robot_names", &knownRobots, "The robots known by name (example-robot-data).");

  nb::class_<Robot>(m, "Robot",
                    "A robot: URDF + SRDF, chains, limits, reference postures, collision "
                    "geometry. q is in Pinocchio's order (a free-flyer first: x y z qx qy "
                    "qz qw).")
      .def(
          "__init__",
          [](Robot* self, const std::string& name, const std::map<std::string, double>& balls) {
            RobotSource src = robotSource(name);
            src.ball_feet = balls;
            nb::gil_scoped_release release;
            new (self) Robot(src);
          },
          "name"_a, nb::kw_only(), "ball_feet"_a = std::map<std::string, double>{},
          "A robot of the catalog by name (robot_names()); ball_feet {FRAME: RADIUS} overrides "
          "the ball feet its geometry shows (0: an ordinary point).")
      .def(
          "__init__",
          [](Robot* self, const std::string& urdf, const std::string& srdf,
             const std::vector<std::string>& package_dirs, const std::string& name,
             const std::map<std::string, double>& balls) {
            RobotSource src = sourceFromPaths(urdf, srdf, package_dirs, name);
            src.ball_feet = balls;
            nb::gil_scoped_release release;
            new (self) Robot(src);
          },
          nb::kw_only(), "urdf"_a, "srdf"_a = "", "package_dirs"_a = std::vector<std::string>{},
          "name"_a = "", "ball_feet"_a = std::map<std::string, double>{},
          "A robot from its files (package://NAME/ resolved in package_dirs).")
      .def_prop_ro("name", [](const Robot& r) { return r.name(); })
      .def_prop_ro("urdf", [](const Robot& r) { return r.urdfPath(); })
      .def_prop_ro("srdf", [](const Robot& r) { return r.srdfPath(); })
      .def_prop_ro("package_dirs", [](const Robot& r) { return r.packageDirs(); })
      .def_prop_ro("nq", [](const Robot& r) { return r.nq(); })
      .def_prop_ro("nv", [](const Robot& r) { return r.nv(); })
      .def_prop_ro("mass", [](const Robot& r) { return r.mass(); })
      .def_prop_ro("joint_names", [](const Robot& r) { return r.jointNames(); })
      .def_prop_ro("warnings", &Robot::warnings)
      .def_prop_ro(
          "reference_postures",
          [](const Robot& r) {
            std::map<std::string, Eigen::VectorXd> out;
            for (const auto& p : r.referencePostures()) out[p.name] = p.q;
            return out;
          },
          "The SRDF's group states as {name: q}.")
      .def(
          "reference_posture",
          [](const Robot& r, const std::string& name) { return r.referencePosture(name); },
          "name"_a)
      .def("has_frame", [](const Robot& r, const std::string& f) { return r.hasFrame(f); })
      .def_prop_ro(
          "ball_feet",
          [](const Robot& r) {
            std::map<std::string, double> out;
            for (const auto& b : r.ballFeet()) out[b.frame] = b.radius;
            return out;
          },
          "The ball feet as {frame: radius in m}: a point contact there holds the ball's centre "
          "one radius above the contact point (docs/robots.md, Ball feet).")
      .def_prop_ro(
          "collision_links", [](const Robot& r) { return r.collision().links(); },
          "The links that carry collision geometry (the collision model's).")
      .def_prop_ro(
          "collision_pairs",
          [](const Robot& r) {
            std::vector<std::pair<std::string, std::string>> out;
            for (const auto& p : r.collision().pairs()) out.emplace_back(p.first, p.second);
            return out;
          },
          "The link pairs checked for self-collision.")
      .def("__repr__", [](const Robot& r) {
        return "<nspg.Robot " + r.name() + " nq=" + std::to_string(r.nq()) + ">";
      });

  nb::enum_<ContactType>(m, "ContactType")
      .value("Point", ContactType::Point)
      .value("Surface", ContactType::Surface);

  nb::class_<Contact>(m, "Contact",
                      "A contact: a robot frame, its type, its pose in the world (z: the "
                      "normal), friction μ, a surface's half-sizes X, Y.")
      .def(
          "__init__",
          [](Contact* c, const std::string& frame, ContactType type, const Numbers<3>& p,
             const Numbers<4>& q, double mu, const Numbers<2>& half_size, bool upright) {
            new (c) Contact();
            c->frame = frame;
            c->type = type;
            c->position = vec<3>(p);
            c->orientation = quaternion(q);
            c->friction = mu;
            c->half_size = vec<2>(half_size);
            c->upright = upright;
          },
          "frame"_a, "type"_a = ContactType::Point, "position"_a = Numbers<3>{0, 0, 0},
          "orientation"_a = Numbers<4>{0, 0, 0, 1}, "friction"_a = 0.5,
          "half_size"_a = Numbers<2>{0, 0}, "upright"_a = false)
      .def_rw("frame", &Contact::frame)
      .def_rw("type", &Contact::type)
      .def_prop_rw(
          "position", [](const Contact& c) { return c.position; },
          [](Contact& c, const Numbers<3>& p) { c.position = vec<3>(p); })
      .def_prop_rw(
          "orientation", [](const Contact& c) { return xyzw(c.orientation); },
          [](Contact& c, const Numbers<4>& q) { c.orientation = quaternion(q); }, "[x, y, z, w]")
      .def_rw("friction", &Contact::friction)
      .def_prop_rw(
          "half_size", [](const Contact& c) { return c.half_size; },
          [](Contact& c, const Numbers<2>& h) { c.half_size = vec<2>(h); })
      .def_rw("min_normal_force", &Contact::min_normal_force)
      .def_rw("max_normal_force", &Contact::max_normal_force)
      .def_rw("upright", &Contact::upright)
      .def("__repr__", [](const Contact& c) {
        return "<nspg.Contact " + c.frame + " " + toString(c.type) + ">";
      });

  nb::class_<Stance>(m, "Stance", "A stance σ: the active contacts.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Stance* s, const std::vector<Contact>& contacts) { new (s) Stance{contacts}; },
          "contacts"_a)
      .def_rw("contacts", &Stance::contacts, "the contacts (a copy: assign a new list)")
      .def("__len__", &Stance::size)
      .def(
          "validate", [](const Stance& s, const Robot& r) { validateStance(s, r); }, "robot"_a,
          "Raises nspg.Error naming the contact and field at fault.");

  nb::enum_<ObstacleType>(m, "ObstacleType")
      .value("Box", ObstacleType::Box)
      .value("HalfSpace", ObstacleType::HalfSpace)
      .value("Mesh", ObstacleType::Mesh)
      .value("PointCloud", ObstacleType::PointCloud);

  nb::class_<Obstacle>(m, "Obstacle")
      .def(
          "__init__",
          [](Obstacle* o, const std::string& name, ObstacleType type, const Numbers<3>& p,
             const Numbers<4>& q, const Numbers<3>& size, const std::string& file,
             const Numbers<3>& scale, double resolution) {
            new (o) Obstacle();
            o->name = name;
            o->type = type;
            o->pose.linear() = quaternion(q).normalized().toRotationMatrix();
            o->pose.translation() = vec<3>(p);
            o->size = vec<3>(size);
            o->file = file;
            o->scale = vec<3>(scale);
            o->resolution = resolution;
          },
          "name"_a, "type"_a = ObstacleType::Box, "position"_a = Numbers<3>{0, 0, 0},
          "orientation"_a = Numbers<4>{0, 0, 0, 1}, "size"_a = Numbers<3>{0, 0, 0}, "file"_a = "",
          "scale"_a = Numbers<3>{1, 1, 1}, "resolution"_a = 0.0)
      .def_rw("name", &Obstacle::name)
      .def_rw("type", &Obstacle::type)
      .def_prop_ro("position",
                   [](const Obstacle& o) { return Eigen::Vector3d(o.pose.translation()); })
      .def_prop_ro("orientation",
                   [](const Obstacle& o) { return xyzw(Eigen::Quaterniond(o.pose.linear())); })
      .def_prop_ro("size", [](const Obstacle& o) { return o.size; })
      .def_rw("file", &Obstacle::file);

  nb::class_<Environment>(m, "Environment", "Obstacles with their collision geometry.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Environment* e, const std::vector<Obstacle>& obstacles) {
            new (e) Environment();
            for (const auto& o : obstacles) e->add(withPointCloud(o));
          },
          "obstacles"_a)
      .def(
          "add", [](Environment& e, const Obstacle& o) { e.add(withPointCloud(o)); }, "obstacle"_a,
          "Adds an obstacle (geometry built now, a point cloud read from its file; nspg.Error "
          "for a bad file or name).")
      .def_prop_ro("obstacles", &Environment::obstacles)
      .def("__len__", &Environment::size);
}

}  // namespace nspg::python
