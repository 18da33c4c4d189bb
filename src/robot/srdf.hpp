#pragma once
// Private: a plain reading of an SRDF file (groups, chains, group states, disabled
// collision pairs), with the line of every element for error messages. Names are checked
// against the robot by RobotModel.

#include <string>
#include <vector>

namespace nspg {

struct SrdfChain {
  std::string base_link, tip_link;
  int line = 0;
};

struct SrdfGroup {
  std::string name;
  std::vector<SrdfChain> chains;
  std::vector<std::string> links, joints, subgroups;
  int line = 0;
};

struct SrdfJointValue {
  std::string joint;
  std::vector<double> values;
  int line = 0;
};

struct SrdfGroupState {
  std::string name, group;
  std::vector<SrdfJointValue> joints;
  int line = 0;
};

struct SrdfDisabledPair {
  std::string link1, link2, reason;
  int line = 0;
};

struct SrdfDocument {
  std::string path;
  std::string robot_name;
  std::vector<SrdfGroup> groups;
  std::vector<SrdfGroupState> states;
  std::vector<SrdfDisabledPair> disabled;
};

/// Reads an SRDF file; throws nspg::Error "FILE:LINE: ..." on a missing file, bad XML or a
/// malformed element (missing attribute, non-numeric value).
SrdfDocument readSrdf(const std::string& path);

}  // namespace nspg
