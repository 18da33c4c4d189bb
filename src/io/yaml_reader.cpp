#include "io/yaml_reader.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/record_io.hpp"
#include "nspg/core/error.hpp"
#include "nspg/core/input_limits.hpp"
#include "nspg/io/schema.hpp"
#include "nspg/robot/robot_catalog.hpp"

namespace nspg::yaml {

void Field::fail(const std::string& what) const {
  std::ostringstream msg;
  msg << *file;
  if (line() > 0) msg << ":" << line();
  msg << ": ";
  if (!key.empty()) msg << "key '" << key << "': ";
  msg << what;
  throw Error(msg.str());
}

void Field::rethrow(const Error& e) const {
  std::ostringstream msg;
  msg << *file;
  if (line() > 0) msg << ":" << line();
  msg << ": " << e.what();
  throw Error(msg.str());
}

Field Field::child(const std::string& name) const {
  return {file, node[name], key.empty() ? name : key + "." + name, line()};
}

Field Field::at(std::size_t i) const {
  return {file, node[i], key + "[" + std::to_string(i) + "]", line()};
}

bool Field::has(const std::string& name) const { return node.IsMap() && node[name]; }

void Field::requireUniqueKeys() const {
  if (!node.IsMap()) return;
  // yaml-cpp keeps every pair of a mapping but finds only the first of a key given twice
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const Field k{file, kv.first, key, line()};
    if (!kv.first.IsScalar()) k.fail("a key must be a string");
    const std::string name = kv.first.Scalar();
    const auto [it, added] = first_line.emplace(name, k.line());
    if (!added)
      Field{file, kv.first, key.empty() ? name : key + "." + name, line()}.fail(
          "duplicate key (first given at line " + std::to_string(it->second) + ")");
  }
}

void Field::requireMap(std::initializer_list<const char*> allowed) const {
  requireMap(std::vector<const char*>(allowed));
}

void Field::requireMap(const std::vector<const char*>& allowed) const {
  if (!node.IsDefined()) fail("missing (expected a mapping)");
  if (!node.IsMap()) fail("expected a mapping");
  requireUniqueKeys();
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || k == a;
    if (!ok) {
      std::ostringstream known;
      for (const char* a : allowed) known << " " << a;
      Field{file, kv.first, key.empty() ? k : key + "." + k, line()}.fail(
          "unknown key (known:" + known.str() + ")");
    }
  }
}

void Field::requireSequence() const {
  if (!node.IsDefined()) fail("missing (expected a list)");
  if (!node.IsSequence()) fail("expected a list");
}

double Field::number() const {
  if (!node.IsDefined() || node.IsNull()) fail("missing (expected a number)");
  if (!node.IsScalar()) fail("expected a number");
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    errno = 0;
    char* end = nullptr;
    const std::string& text = node.Scalar();
    std::strtod(text.c_str(), &end);
    if (errno == ERANGE && end == text.c_str() + text.size() && !text.empty())
      fail("'" + text + "' is beyond the range of a double: must be a finite number");
    fail("'" + text + "' is not a number");
  }
  return checked([&](const std::string& w) { return limits::checkFinite(v, w); });
}

double Field::positiveNumber() const {
  const double v = number();
  return checked([&](const std::string& w) { return limits::checkPositive(v, w); });
}

double Field::length() const {
  const double v = number();
  return checked([&](const std::string& w) { return limits::checkLength(v, w); });
}

double Field::positiveLength() const {
  const double v = number();
  return checked([&](const std::string& w) { return limits::checkPositiveLength(v, w); });
}

double Field::nonNegativeLength() const {
  const double v = number();
  return checked([&](const std::string& w) { return limits::checkNonNegativeLength(v, w); });
}

std::string Field::string() const {
  if (!node.IsDefined() || node.IsNull()) fail("missing (expected a string)");
  if (!node.IsScalar()) fail("expected a string");
  return node.Scalar();
}

bool Field::boolean() const {
  if (!node.IsDefined() || !node.IsScalar()) fail("expected true or false");
  try {
    return node.as<bool>();
  } catch (const YAML::Exception&) {
    fail("'" + node.Scalar() + "' is not true or false");
  }
}

int Field::integer() const { return static_cast<int>(integer(INT_MIN, INT_MAX)); }

long long Field::integer(long long min, long long max) const {
  if (!node.IsDefined() || !node.IsScalar()) fail("expected an integer");
  return checked(
      [&](const std::string& w) { return limits::parseInteger(node.Scalar(), min, max, w); });
}

std::uint64_t Field::unsignedInteger(std::uint64_t max) const {
  if (!node.IsDefined() || !node.IsScalar()) fail("expected an integer");
  return checked(
      [&](const std::string& w) { return limits::parseUnsigned(node.Scalar(), max, w); });
}

Eigen::VectorXd Field::vector(int size) const {
  if (!node.IsDefined() || node.IsNull()) fail("missing (expected a list of numbers)");
  if (!node.IsSequence()) fail("expected a list of numbers");
  if (size >= 0 && static_cast<int>(node.size()) != size)
    fail("expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
  Eigen::VectorXd v(static_cast<int>(node.size()));
  for (std::size_t i = 0; i < node.size(); ++i) v[static_cast<int>(i)] = at(i).number();
  return v;
}

Eigen::VectorXd Field::lengths(int size) const {
  Eigen::VectorXd v = vector(size);
  for (std::size_t i = 0; i < node.size(); ++i) at(i).length();
  return v;
}

Eigen::Quaterniond Field::quaternion() const {
  const Eigen::VectorXd v = vector(4);
  const double n = v.norm();
  if (std::abs(n - 1.0) > 1e-6)
    fail("quaternion [x, y, z, w] must have norm 1, has norm " + std::to_string(n));
  return Eigen::Quaterniond(v[3], v[0], v[1], v[2]);
}

std::vector<std::string> Field::strings() const {
  requireSequence();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(at(i).string());
  return out;
}

Field loadFile(const std::string& path, std::string* storage) {
  *storage = path;
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": file not found");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(path + ": cannot read: " + e.what());
  }
  return {storage, root, "", 0};
}

std::string pathFrom(const std::string& base_dir, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_absolute() ? p
                            : (std::filesystem::path(base_dir) / path).lexically_normal().string();
}

RobotSource readRobot(const Field& f) {
  if (!f.node.IsDefined()) f.fail("missing (a robot name, or {urdf: ..., srdf: ...})");
  const std::string dir = std::filesystem::path(*f.file).parent_path().string();
  if (f.node.IsScalar()) {
    try {
      return robotSource(f.string());
    } catch (const Error& e) {
      f.fail(e.what());
    }
  }
  f.requireMap({"name", "urdf", "srdf", "package_dirs", "collision", "frames", "ball_feet"});
  RobotSource s;
  if (!f.has("urdf") && f.has("name")) {  // {name: NAME, collision: ...}: a robot by name
    try {
      s = robotSource(f.child("name").string());
    } catch (const Error& e) {
      f.child("name").fail(e.what());
    }
  } else {
    s.urdf = pathFrom(dir, f.child("urdf").string());
    if (f.has("srdf")) s.srdf = pathFrom(dir, f.child("srdf").string());
    if (f.has("package_dirs"))
      for (const auto& d : f.child("package_dirs").strings())
        s.package_dirs.push_back(pathFrom(dir, d));
    if (f.has("name")) s.name = f.child("name").string();
  }
  if (f.has("collision")) {  // {LINK: hull | decomposition | mesh}, per link
    const Field c = f.child("collision");
    if (!c.node.IsMap()) c.fail("expected a mapping {LINK: hull | decomposition | mesh}");
    c.requireUniqueKeys();
    for (const auto& kv : c.node) {
      const Field k = c.child(kv.first.Scalar());
      try {
        s.collision[kv.first.Scalar()] = collisionGeometryKindFromString(k.string());
      } catch (const Error& e) {
        k.fail(e.what());
      }
    }
  }
  if (f.has("frames")) {  // {NAME: {parent: LINK, position: [x, y, z], quaternion: [...]}}
    const Field fr = f.child("frames");
    if (!fr.node.IsMap()) fr.fail("expected a mapping {NAME: {parent: LINK, position: ...}}");
    fr.requireUniqueKeys();
    for (const auto& kv : fr.node) {
      const Field k = fr.child(kv.first.Scalar());
      k.requireMap({"parent", "position", "quaternion"});
      FrameSpec spec;
      spec.name = kv.first.Scalar();
      spec.parent = k.child("parent").string();
      spec.placement = readPose(k);
      s.frames.push_back(spec);
    }
  }
  if (f.has("ball_feet")) {  // {FRAME: RADIUS}: a ball foot's radius, 0 for an ordinary point
    const Field b = f.child("ball_feet");
    if (!b.node.IsMap()) b.fail("expected a mapping {FRAME: RADIUS}, the radius in m (0: no ball)");
    b.requireUniqueKeys();
    for (const auto& kv : b.node) {
      const Field k = b.child(kv.first.Scalar());
      const double r = k.number();
      if (!(r >= 0)) k.fail("a ball foot's radius must be >= 0 (0: an ordinary point)");
      s.ball_feet[kv.first.Scalar()] = r;
    }
  }
  return s;
}

Eigen::Isometry3d readPose(const Field& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (f.has("position")) T.translation() = f.child("position").lengths(3);
  if (f.has("quaternion")) T.linear() = f.child("quaternion").quaternion().toRotationMatrix();
  return T;
}

Obstacle readObstacle(const Field& f, const std::string& base_dir) {
  if (!f.node.IsDefined() || !f.node.IsMap()) f.fail("expected an obstacle mapping");
  Obstacle o;
  o.name = f.child("name").string();
  const Field type = f.child("type");
  try {
    o.type = obstacleTypeFromString(type.string());
  } catch (const Error& e) {
    type.fail(e.what());
  }
  switch (o.type) {
    case ObstacleType::Box: {
      f.requireMap({"name", "type", "position", "quaternion", "size"});
      const Field size = f.child("size");
      o.size = size.vector(3);
      if (!(o.size.minCoeff() > 0)) size.fail("a box's size (full edge lengths) must be > 0");
      for (std::size_t i = 0; i < 3; ++i) size.at(i).positiveLength();
      break;
    }
    case ObstacleType::HalfSpace:
      f.requireMap({"name", "type", "position", "quaternion"});
      break;
    case ObstacleType::Mesh:
      f.requireMap({"name", "type", "position", "quaternion", "file", "scale"});
      o.file = pathFrom(base_dir, f.child("file").string());
      if (f.has("scale")) o.scale = f.child("scale").lengths(3);
      break;
    case ObstacleType::PointCloud:
      f.requireMap({"name", "type", "position", "quaternion", "file", "resolution"});
      o.file = pathFrom(base_dir, f.child("file").string());
      o.resolution = f.child("resolution").positiveLength();
      break;
  }
  o.pose = readPose(f);
  if ((o.type == ObstacleType::Mesh || o.type == ObstacleType::PointCloud) &&
      !std::filesystem::is_regular_file(o.file))
    f.child("file").fail("file '" + o.file + "' not found");
  return o;
}

std::vector<Obstacle> readEnvironment(const Field& f, const std::string& base_dir) {
  f.requireSequence();
  std::vector<Obstacle> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    out.push_back(readObstacle(f.at(i), base_dir));
    for (std::size_t j = 0; j + 1 < out.size(); ++j)
      if (out[j].name == out.back().name)
        f.at(i).child("name").fail("obstacle name '" + out.back().name + "' used twice");
  }
  return out;
}

void readParameters(const Field& f, NSPGParameters& p) {
  f.requireMap(schema::allowedKeys(schema::parameters()));
  schema::readYaml(f, schema::parameters(), p);
}

std::vector<std::string> budgetWarnings(const Field& parameters, const NSPGParameters& p) {
  const auto w = limits::budgetWarning(p.timeout, p.max_iterations);
  if (!w) return {};
  const Field at = parameters.has("timeout") ? parameters.child("timeout") : parameters;
  return {*at.file + ":" + std::to_string(at.line()) + ": key '" +
          (at.key.empty() ? std::string("parameters") : at.key) + "': " + *w};
}

Contact readContact(const Field& f, bool with_position, std::initializer_list<const char*> extra) {
  const std::vector<std::string> skip =
      with_position ? std::vector<std::string>{} : std::vector<std::string>{"position"};
  f.requireMap(schema::allowedKeys(schema::contact(), skip, extra));
  Contact c;
  schema::readYaml(f, schema::contact(), c, skip);
  // The rules between keys.
  if (c.type == ContactType::Surface) {
    const Field hs = f.child("half_size");
    if (!hs.node.IsDefined()) hs.fail("missing (expected a list of numbers)");
    if (!(c.half_size.minCoeff() > 0)) hs.fail("half-sizes of a surface contact must be > 0");
  } else if (!c.half_size.isZero()) {
    // [0, 0] is accepted: result.json writes it for point contacts
    f.child("half_size").fail("only a surface contact has a half_size");
  }
  if (c.upright && c.type != ContactType::Point)
    f.child("upright").fail(
        "only a point contact can be upright (a surface contact holds its whole orientation)");
  return c;
}

Stance readStance(const Field& f, std::vector<int>* lines) {
  if (!f.node.IsDefined()) f.fail("missing (expected a list of contacts)");
  f.requireSequence();
  Stance s;
  for (std::size_t i = 0; i < f.size(); ++i) {
    s.contacts.push_back(readContact(f.at(i)));
    if (lines) lines->push_back(f.at(i).line());
  }
  return s;
}

}  // namespace nspg::yaml
