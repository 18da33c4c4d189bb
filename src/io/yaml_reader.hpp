#pragma once
// Private: typed reading of YAML nodes with errors "FILE:LINE: key 'a.b[2].c': ...".

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "nspg/collision/environment.hpp"
#include "nspg/core/error.hpp"
#include "nspg/generator/posture_generator.hpp"
#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/contact.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg::yaml {

/// A node with the file it came from and its key path, for messages.
struct Field {
  const std::string* file;
  YAML::Node node;
  std::string key;
  int parent_line = 0;  ///< the enclosing mapping's line, for a missing key

  int line() const {
    return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : parent_line;
  }
  [[noreturn]] void fail(const std::string& what) const;
  /// "key 'KEY'" (empty for the root), the name the checks of input_limits.hpp take.
  std::string where() const { return key.empty() ? std::string() : "key '" + key + "'"; }
  /// `check(where())`, its nspg::Error prefixed by "FILE:LINE: ".
  template <class Check>
  auto checked(Check&& check) const -> decltype(check(std::string())) {
    try {
      return check(where());
    } catch (const Error& e) {
      rethrow(e);
    }
  }
  Field child(const std::string& name) const;  ///< map entry (may be undefined)
  Field at(std::size_t i) const;               ///< sequence item
  bool has(const std::string& name) const;
  /// A mapping with only `allowed` keys, none twice (the error names both lines).
  void requireMap(std::initializer_list<const char*> allowed) const;
  void requireMap(const std::vector<const char*>& allowed) const;
  void requireUniqueKeys() const;  ///< a key given twice: error naming both lines
  void requireSequence() const;
  std::size_t size() const { return node.size(); }

  double number() const;          ///< finite
  double positiveNumber() const;  ///< finite, > 0
  double length() const;          ///< m, within ±1e4
  double positiveLength() const;  ///< m, in (0, 1e4]
  double nonNegativeLength() const;
  std::string string() const;
  bool boolean() const;
  int integer() const;  ///< within int
  long long integer(long long min, long long max) const;
  std::uint64_t unsignedInteger(std::uint64_t max) const;
  Eigen::VectorXd vector(int size = -1) const;   ///< a list of numbers; size -1: any
  Eigen::VectorXd lengths(int size = -1) const;  ///< a list of numbers within ±1e4 m
  Eigen::Quaterniond quaternion() const;         ///< [x, y, z, w], unit within 1e-6
  std::vector<std::string> strings() const;

 private:
  [[noreturn]] void rethrow(const Error& e) const;
};

/// Loads a YAML file; throws nspg::Error naming the file (and the line of a syntax error).
Field loadFile(const std::string& path, std::string* storage);

/// `p` against `base_dir` unless absolute.
std::string pathFrom(const std::string& base_dir, const std::string& p);

/// A pose mapping {position: [x, y, z], quaternion: [x, y, z, w]}, each optional.
Eigen::Isometry3d readPose(const Field& f);

/// `robot`: a name, or {urdf, srdf, package_dirs, name}, and {collision, frames}; paths
/// relative to the file.
RobotSource readRobot(const Field& f);

/// One obstacle of an `environment` list; files relative to `base_dir`.
Obstacle readObstacle(const Field& f, const std::string& base_dir);
std::vector<Obstacle> readEnvironment(const Field& f, const std::string& base_dir);
/// The `parameters` mapping onto `p` (keys absent keep their values).
void readParameters(const Field& f, NSPGParameters& p);
/// The warning "FILE:LINE: key 'parameters': ..." when `p` has neither timeout nor budget.
std::vector<std::string> budgetWarnings(const Field& parameters, const NSPGParameters& p);

/// One contact of a stance (the problem and scenario format); without `position` for the
/// templates of stance generators (the key is then an error); `extra`: keys the caller reads.
Contact readContact(const Field& f, bool with_position = true,
                    std::initializer_list<const char*> extra = {});
/// A stance: a sequence of contacts (an empty one is read); their lines go to `lines`.
Stance readStance(const Field& f, std::vector<int>* lines = nullptr);

}  // namespace nspg::yaml
