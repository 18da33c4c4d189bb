#include "io/planner_reader.hpp"

#include <algorithm>
#include <climits>

#include "io/record_io.hpp"
#include "nspg/io/schema.hpp"

namespace nspg::yaml {
namespace {

/// [min, max] with min <= max.
Eigen::Vector2d readInterval(const Field& f) {
  const Eigen::VectorXd v = f.vector(2);
  if (v[0] > v[1]) f.fail("expected [min, max] with min <= max");
  return v;
}

/// {min: [x, y], max: [x, y]}, min <= max.
void readBox(const Field& f, Eigen::Vector2d& min, Eigen::Vector2d& max, bool own_keys = true) {
  if (own_keys) f.requireMap({"min", "max"});
  min = f.child("min").lengths(2);
  max = f.child("max").lengths(2);
  if ((min.array() > max.array()).any()) f.child("max").fail("each coordinate must be >= min's");
}

/// `[dx, dy]` (±) or `{min: [dx, dy], max: [dx, dy]}` with min <= 0 <= max.
void readReach(const Field& f, Eigen::Vector2d& min, Eigen::Vector2d& max) {
  if (f.node.IsSequence()) {
    max = f.lengths(2).cwiseAbs();
    min = -max;
    return;
  }
  readBox(f, min, max);
  if ((min.array() > 0).any()) f.child("min").fail("must be <= 0 (the start placement is inside)");
  if ((max.array() < 0).any()) f.child("max").fail("must be >= 0 (the start placement is inside)");
}

SupportSurface readSupport(const Field& f, const std::vector<Obstacle>& obstacles) {
  f.requireMap({"obstacle", "name", "point", "normal", "region"});
  SupportSurface s;
  if (f.has("obstacle")) {
    if (f.has("point") || f.has("normal"))
      f.fail("give either 'obstacle' or 'point' and 'normal', not both");
    const Field o = f.child("obstacle");
    const std::string name = o.string();
    const auto it = std::find_if(obstacles.begin(), obstacles.end(),
                                 [&](const Obstacle& ob) { return ob.name == name; });
    if (it == obstacles.end()) o.fail("no obstacle '" + name + "' in 'environment'");
    try {
      s = supportFromObstacle(*it);
    } catch (const Error& e) {
      o.fail(e.what());
    }
    if (f.has("name")) s.name = f.child("name").string();
  } else {
    s.name = f.has("name") ? f.child("name").string() : "support";
    s.point = f.child("point").lengths(3);
    const Field n = f.child("normal");
    const Eigen::Vector3d normal = n.vector(3);
    if (!(normal.norm() > 1e-9)) n.fail("a zero normal");
    s.normal = normal.normalized();
    if (s.normal.z() < kMinSupportNormalZ)
      n.fail("more than 60 degrees from +z: can't support a contact");
  }
  if (f.has("region")) {
    Eigen::Vector2d min, max;
    readBox(f.child("region"), min, max);
    s.min = s.min.cwiseMax(min);
    s.max = s.max.cwiseMin(max);
    if ((s.min.array() > s.max.array()).any())
      f.child("region").fail("the region leaves nothing of the surface");
  }
  return s;
}

}  // namespace

PlannerSpec readPlanner(const Field& f, const Field& goal, const std::vector<Obstacle>& obstacles) {
  // The keys of one value each by the record's schema; the structured ones here.
  f.requireMap(schema::allowedKeys(
      schema::planner(), {}, {"contacts", "reach", "supports", "bounds", "heading", "mirror"}));
  PlannerSpec s;
  schema::readYaml(f, schema::planner(), s);
  Eigen::Vector2d reach_min = Eigen::Vector2d::Zero(), reach_max = Eigen::Vector2d::Zero();
  if (f.has("reach")) readReach(f.child("reach"), reach_min, reach_max);
  const Field contacts = f.child("contacts");
  contacts.requireSequence();
  if (contacts.size() == 0) contacts.fail("at least one contact");
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Field c = contacts.at(i);
    PlannerContact pc;
    pc.contact = readContact(c, false, {"reach"});
    pc.reach_min = reach_min;
    pc.reach_max = reach_max;
    if (c.has("reach")) readReach(c.child("reach"), pc.reach_min, pc.reach_max);
    for (const auto& other : s.contacts)
      if (other.contact.frame == pc.contact.frame)
        c.child("frame").fail("the frame is given twice");
    s.contacts.push_back(std::move(pc));
  }
  if (f.has("supports")) {
    const Field sup = f.child("supports");
    sup.requireSequence();
    if (sup.size() == 0) sup.fail("at least one support surface");
    for (std::size_t i = 0; i < sup.size(); ++i)
      s.supports.push_back(readSupport(sup.at(i), obstacles));
  } else {
    for (const auto& o : obstacles)
      if (o.type == ObstacleType::HalfSpace) s.supports.push_back(supportFromObstacle(o));
    if (s.supports.empty()) f.fail("no 'supports' and no half-space in 'environment' to stand on");
  }
  if (f.has("mirror")) {
    const Field m = f.child("mirror");
    m.requireSequence();
    for (std::size_t i = 0; i < m.size(); ++i) {
      const Field pair = m.at(i);
      pair.requireSequence();
      if (pair.size() != 2) pair.fail("a pair of the planner's contact frames, [a, b]");
      s.mirror.emplace_back(pair.at(0).string(), pair.at(1).string());
      try {
        mirrorPartners(s);
      } catch (const Error& e) {
        pair.fail(std::string(e.what()).substr(std::string("planner: ").size()));
      }
    }
  }
  readBox(f.child("bounds"), s.bounds_min, s.bounds_max);
  if (f.has("heading")) {
    const Eigen::Vector2d h = readInterval(f.child("heading"));
    s.heading_min = h[0];
    s.heading_max = h[1];
  }

  if (!goal.node.IsDefined()) goal.fail("missing (the planner's goal region: {of, min, max})");
  goal.requireMap({"of", "min", "max"});
  if (goal.has("of")) {
    const Field of = goal.child("of");
    const std::string v = of.string();
    if (v == "contacts")
      s.goal.of = PlanGoal::Of::Contacts;
    else if (v == "base")
      s.goal.of = PlanGoal::Of::Base;
    else
      of.fail("'" + v + "' is not a goal (contacts, base)");
  }
  readBox(goal, s.goal.min, s.goal.max, false);
  return s;
}

}  // namespace nspg::yaml
