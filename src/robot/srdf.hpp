#pragma once
// Private: a plain reading of an SRDF file (groups, chains, group states, disabled
// collision pairs), with the line of every element for error messages. Names are checked
// against the robot by RobotModel.

#include <string>
#include <vector>

#include "nspg/robot/robot_model.hpp"

namespace nspg {

struct SrdfChain {
  std::string base_link, tip_link;
  int line = 0;
};

struct SrdfGroup {
  std::string name;
  std::vector<SrdfChain> chains;
  std::vector<std::string> links, joints, subgroups;
  std::vector<int> link_lines, joint_lines;  ///< the line of each of `links`, `joints`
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

/// Checks the groups against the robot's tree (r.model built) and settles what each group
/// of one <chain> stands for, appending a warning "FILE:LINE: group 'NAME': ..." to
/// r.warnings for each finding (docs/robots.md, "SRDF groups: chain or joints"):
///  - a group <link> or <joint> the URDF lacks is ignored (fixed joints are known);
///  - a group whose moving <joint>s are not the joints its <chain> moves: when the joints
///    form one connected path (each the parent of the next), the chain is rewritten to them:
///    base the link the first joint hangs on (the chain's base_link when it is that link or
///    rigidly attached to it), tip the chain's tip_link when the last joint moves it, else the
///    last joint's link farthest from it through fixed joints (the first in URDF order on a
///    tie); otherwise the chain is kept;
///  - two groups whose chains end at the same tip link.
/// Groups whose chain names a link the URDF lacks are left to the chain reader (an error, or
/// a warning when lenient).
void reconcileSrdfGroups(SrdfDocument& srdf, RobotModel::Impl& r);

}  // namespace nspg
