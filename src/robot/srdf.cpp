#include "robot/srdf.hpp"

#include <tinyxml2.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "nspg/error.hpp"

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
      } else if (tag == "joint") {
        group.joints.push_back(requiredAttribute(path, c, "name"));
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

}  // namespace nspg
