#include "robot/srdf.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "nspg/core/error.hpp"
#include "robot/robot_model_impl.hpp"

namespace nspg {
namespace {

std::string where(const std::string& path, const tinyxml2::XMLElement* e) {
  return path + ":" + std::to_string(e->GetLineNum());
}

std::string requiredAttribute(const std::string& path, const tinyxml2::XMLElement* e,
                              const char* attr) {
  const char* v = e->Attribute(attr);
  if (!v || !*v)
    throw Error(where(path, e) + ": <" + e->Name() + "> has no '" + attr + "' attribute");
  return v;
}

std::vector<double> parseNumbers(const std::string& path, const tinyxml2::XMLElement* e,
                                 const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string tok;
  while (in >> tok) {
    char* end = nullptr;
    const double v = std::strtod(tok.c_str(), &end);
    if (end == tok.c_str() || *end != '\0')
      throw Error(where(path, e) + ": <" + e->Name() + "> value '" + tok + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw Error(where(path, e) + ": <" + e->Name() + "> has an empty 'value'");
  return out;
}

}  // namespace

SrdfDocument readSrdf(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": SRDF file not found");
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error(path + ":" + std::to_string(doc.ErrorLineNum()) +
                ": SRDF is not valid XML: " + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw Error(path + ": SRDF has no <robot> root element");

  SrdfDocument srdf;
  srdf.path = path;
  if (const char* n = robot->Attribute("name")) srdf.robot_name = n;

  for (auto* g = robot->FirstChildElement("group"); g; g = g->NextSiblingElement("group")) {
    SrdfGroup group;
    group.name = requiredAttribute(path, g, "name");
    group.line = g->GetLineNum();
    for (auto* c = g->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "chain") {
        group.chains.push_back({requiredAttribute(path, c, "base_link"),
                                requiredAttribute(path, c, "tip_link"), c->GetLineNum()});
      } else if (tag == "link") {
        group.links.push_back(requiredAttribute(path, c, "name"));
        group.link_lines.push_back(c->GetLineNum());
      } else if (tag == "joint") {
        group.joints.push_back(requiredAttribute(path, c, "name"));
        group.joint_lines.push_back(c->GetLineNum());
      } else if (tag == "group") {
        group.subgroups.push_back(requiredAttribute(path, c, "name"));
      }
    }
    srdf.groups.push_back(std::move(group));
  }

  for (auto* s = robot->FirstChildElement("group_state"); s;
       s = s->NextSiblingElement("group_state")) {
    SrdfGroupState state;
    state.name = requiredAttribute(path, s, "name");
    state.group = requiredAttribute(path, s, "group");
    state.line = s->GetLineNum();
    for (auto* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      SrdfJointValue jv;
      jv.joint = requiredAttribute(path, j, "name");
      jv.values = parseNumbers(path, j, requiredAttribute(path, j, "value"));
      jv.line = j->GetLineNum();
      state.joints.push_back(std::move(jv));
    }
    srdf.states.push_back(std::move(state));
  }

  for (auto* d = robot->FirstChildElement("disable_collisions"); d;
       d = d->NextSiblingElement("disable_collisions")) {
    SrdfDisabledPair p;
    p.link1 = requiredAttribute(path, d, "link1");
    p.link2 = requiredAttribute(path, d, "link2");
    if (const char* r = d->Attribute("reason")) p.reason = r;
    p.line = d->GetLineNum();
    srdf.disabled.push_back(std::move(p));
  }
  return srdf;
}

namespace {

bool isLink(const pinocchio::Model& m, const std::string& name) {
  return m.existFrame(name, pinocchio::BODY);
}

/// The moving joints a chain base -> tip moves, as the chain reader builds them: down from
/// the base to the tip, through their lowest common ancestor when the base is not an
/// ancestor of the tip; the root joint (1) left out.
std::vector<int> chainJoints(const pinocchio::Model& m, int base, int tip) {
  std::vector<int> up;
  for (int j = base; j != 0; j = static_cast<int>(m.parents[j])) up.push_back(j);
  std::vector<int> down;
  int lca = tip;
  while (lca != 0 && std::find(up.begin(), up.end(), lca) == up.end()) {
    down.push_back(lca);
    lca = static_cast<int>(m.parents[lca]);
  }
  std::vector<int> path;
  for (int j = base; j != lca; j = static_cast<int>(m.parents[j])) path.push_back(j);
  path.insert(path.end(), down.rbegin(), down.rend());
  path.erase(std::remove(path.begin(), path.end(), 1), path.end());
  return path;
}

int depth(const pinocchio::Model& m, int joint) {
  int d = 0;
  for (int j = joint; j != 0; j = static_cast<int>(m.parents[j])) ++d;
  return d;
}

/// Whether the joints, sorted by depth in place, form one path (each the parent of the next).
bool connectedPath(const pinocchio::Model& m, std::vector<int>& joints) {
  std::sort(joints.begin(), joints.end(), [&](int a, int b) { return depth(m, a) < depth(m, b); });
  for (std::size_t k = 1; k < joints.size(); ++k)
    if (static_cast<int>(m.parents[joints[k]]) != joints[k - 1]) return false;
  return !joints.empty();
}

/// Fixed joints between a body frame and the moving joint it hangs on.
int fixedDepth(const pinocchio::Model& m, std::size_t frame) {
  int d = 0;
  std::size_t f = m.frames[frame].parentFrame;
  while (m.frames[f].type != pinocchio::JOINT && f != m.frames[f].parentFrame) {
    if (m.frames[f].type == pinocchio::FIXED_JOINT) ++d;
    f = m.frames[f].parentFrame;
  }
  return d;
}

std::string names(const pinocchio::Model& m, const std::vector<int>& joints) {
  std::string out;
  for (int j : joints) out += (out.empty() ? "" : ", ") + m.names[static_cast<std::size_t>(j)];
  return out.empty() ? "none" : out;
}

}  // namespace

void reconcileSrdfGroups(SrdfDocument& srdf, RobotModel::Impl& r) {
  const pinocchio::Model& m = r.model;
  auto where = [&](int line) { return srdf.path + ":" + std::to_string(line) + ": group '"; };
  for (auto& g : srdf.groups) {
    // Names the URDF lacks.
    for (std::size_t i = 0; i < g.links.size(); ++i)
      if (!isLink(m, g.links[i]))
        r.warnings.push_back(where(g.link_lines[i]) + g.name + "': link '" + g.links[i] +
                             "' is not a link of the URDF " + r.urdf + "; ignored");
    std::vector<int> listed;
    for (std::size_t i = 0; i < g.joints.size(); ++i) {
      const std::string& name = g.joints[i];
      if (m.existJointName(name)) {
        const int j = static_cast<int>(m.getJointId(name));
        if (std::find(listed.begin(), listed.end(), j) != listed.end())
          r.warnings.push_back(where(g.joint_lines[i]) + g.name + "': joint '" + name +
                               "' is listed twice");
        else if (j != 1)  // the root joint is on no chain
          listed.push_back(j);
      } else if (!m.existFrame(name, pinocchio::FIXED_JOINT)) {
        r.warnings.push_back(where(g.joint_lines[i]) + g.name + "': joint '" + name +
                             "' is not a joint of the URDF " + r.urdf + "; ignored");
      }
    }

    // The chain against the joints.
    if (g.chains.size() != 1 || listed.empty()) continue;
    SrdfChain& c = g.chains[0];
    if (!isLink(m, c.base_link) || !isLink(m, c.tip_link)) continue;  // the chain reader's
    const std::vector<int> moved =
        chainJoints(m, jointOfLink(m, c.base_link), jointOfLink(m, c.tip_link));
    std::vector<int> a = listed, b = moved;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    if (a == b) continue;  // the two descriptions agree
    const std::string head = where(g.line) + g.name + "': its <chain> " + c.base_link + " -> " +
                             c.tip_link + " moves " + names(m, moved) + " but its <joint>s are " +
                             names(m, listed) + ": ";
    std::vector<int> path = listed;
    if (!connectedPath(m, path)) {
      r.warnings.push_back(head + "the joints do not form one connected path: the chain is used");
      continue;
    }
    // Base: the link the first joint hangs on (the chain's own base link when rigidly
    // attached to it); tip: the chain's own tip link when the last joint moves it, else the
    // last joint's link farthest from it through fixed joints.
    const int first = path.front(), last = path.back();
    std::string base = c.base_link;
    if (jointOfLink(m, base) != static_cast<int>(m.parents[first])) {
      const auto jf = m.getFrameId(m.names[static_cast<std::size_t>(first)], pinocchio::JOINT);
      std::size_t f = m.frames[jf].parentFrame;
      while (m.frames[f].type != pinocchio::BODY && f != m.frames[f].parentFrame)
        f = m.frames[f].parentFrame;
      base = m.frames[f].name;
    }
    std::string tip = c.tip_link;
    if (jointOfLink(m, tip) != last) {
      int tip_depth = -1;
      for (std::size_t f = 0; f < m.frames.size(); ++f)
        if (m.frames[f].type == pinocchio::BODY &&
            static_cast<int>(m.frames[f].parentJoint) == last) {
          const int d = fixedDepth(m, f);
          if (d > tip_depth) {
            tip_depth = d;
            tip = m.frames[f].name;
          }
        }
    }
    r.warnings.push_back(head + "the joints form one connected path, so they are used: chain " +
                         base + " -> " + tip);
    c.base_link = base;
    c.tip_link = tip;
  }

  // Chains sharing a tip (after the above).
  std::map<std::string, const SrdfGroup*> by_tip;
  for (const auto& g : srdf.groups) {
    if (g.chains.size() != 1) continue;
    const SrdfChain& c = g.chains[0];
    if (!isLink(m, c.base_link) || !isLink(m, c.tip_link)) continue;
    const auto [it, fresh] = by_tip.emplace(c.tip_link, &g);
    if (fresh) continue;
    r.warnings.push_back(where(g.line) + g.name + "': its chain ends at link '" + c.tip_link +
                         "', as the chain of group '" + it->second->name + "' (line " +
                         std::to_string(it->second->line) +
                         ") does: two chains share a tip, one of them is likely wrong");
  }
}

}  // namespace nspg
