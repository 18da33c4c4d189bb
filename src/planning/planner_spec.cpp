#include "nspg/planning/planner_spec.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "nspg/core/error.hpp"
#include "planning/stance_search.hpp"

namespace nspg {
namespace {

void checkFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw Error("planner: " + what + " must be finite");
}

}  // namespace

const char* toString(ContactMotion motion) {
  return motion == ContactMotion::Roll ? "roll" : "step";
}

ContactMotion contactMotionFromString(const std::string& name) {
  if (name == "roll") return ContactMotion::Roll;
  if (name == "step") return ContactMotion::Step;
  throw Error("'" + name + "' is not a contact motion (roll, step)");
}

const char* toString(PlanGoal::Of of) { return of == PlanGoal::Of::Contacts ? "contacts" : "base"; }

double PlanGoal::distance(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d d = (min - xy).cwiseMax(xy - max).cwiseMax(0.0);
  return d.norm();
}

std::vector<std::string> contactPlannerNames() { return planning::omplPlannerNames(); }

const char* toString(PlannerSpec::GoalOffsets offsets) {
  return offsets == PlannerSpec::GoalOffsets::Start ? "start" : "nearest";
}

PlannerSpec::GoalOffsets goalOffsetsFromString(const std::string& name) {
  if (name == "start") return PlannerSpec::GoalOffsets::Start;
  if (name == "nearest") return PlannerSpec::GoalOffsets::Nearest;
  throw Error("'" + name + "' is not a goal sample's offsets (start, nearest)");
}

std::vector<int> mirrorPartners(const PlannerSpec& s) {
  std::vector<int> partner(s.contacts.size(), -1);
  const auto index = [&](const std::string& frame, std::size_t pair) {
    for (std::size_t k = 0; k < s.contacts.size(); ++k)
      if (s.contacts[k].contact.frame == frame) return static_cast<int>(k);
    throw Error("planner: mirror[" + std::to_string(pair) + "]: '" + frame +
                "' is not one of the planner's contacts");
  };
  for (std::size_t i = 0; i < s.mirror.size(); ++i) {
    const int a = index(s.mirror[i].first, i), b = index(s.mirror[i].second, i);
    const std::string where = "planner: mirror[" + std::to_string(i) + "]: ";
    if (a == b) throw Error(where + "a contact can't mirror itself");
    for (int k : {a, b})
      if (partner[static_cast<std::size_t>(k)] >= 0)
        throw Error(where + "'" + s.contacts[static_cast<std::size_t>(k)].contact.frame +
                    "' is in two pairs");
    const PlannerContact &ca = s.contacts[static_cast<std::size_t>(a)],
                         &cb = s.contacts[static_cast<std::size_t>(b)];
    // The mirror image of a's box [x0, x1] × [y0, y1] is [x0, x1] × [−y1, −y0].
    if (std::abs(ca.reach_min.x() - cb.reach_min.x()) > 1e-9 ||
        std::abs(ca.reach_max.x() - cb.reach_max.x()) > 1e-9 ||
        std::abs(ca.reach_min.y() + cb.reach_max.y()) > 1e-9 ||
        std::abs(ca.reach_max.y() + cb.reach_min.y()) > 1e-9)
      throw Error(where + "the reach boxes of '" + ca.contact.frame + "' and '" + cb.contact.frame +
                  "' are not mirror images about the stance frame's x axis");
    partner[static_cast<std::size_t>(a)] = b;
    partner[static_cast<std::size_t>(b)] = a;
  }
  return partner;
}

void validatePlannerSpec(const PlannerSpec& s, const RobotModel& robot) {
  const auto names = contactPlannerNames();
  if (std::find(names.begin(), names.end(), s.planner) == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error("planner: '" + s.planner + "' is not a contact planner (" + list + ")");
  }
  if (s.contacts.empty()) throw Error("planner: contacts: at least one contact");
  std::set<std::string> frames;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const PlannerContact& c = s.contacts[k];
    const std::string where =
        "planner: contacts[" + std::to_string(k) + "] (frame '" + c.contact.frame + "')";
    if (!robot.hasFrame(c.contact.frame))
      throw Error(where + ": robot '" + robot.name() + "' has no such frame");
    if (!frames.insert(c.contact.frame).second) throw Error(where + ": the frame is given twice");
    if (!(c.reach_min.array() <= 0).all() || !(c.reach_max.array() >= 0).all() ||
        !c.reach_min.allFinite() || !c.reach_max.allFinite())
      throw Error(where + ": reach must be finite, min <= 0 <= max");
  }
  if (s.supports.empty()) throw Error("planner: supports: at least one support surface");
  for (const auto& sup : s.supports)
    if (std::abs(sup.normal.norm() - 1) > 1e-6 || sup.normal.z() < kMinSupportNormalZ)
      throw Error("planner: support '" + sup.name +
                  "': the normal must be a unit vector within 60 degrees of +z");
  for (int i = 0; i < 2; ++i) {
    checkFinite(s.bounds_min[i], "bounds");
    checkFinite(s.bounds_max[i], "bounds");
    if (s.bounds_min[i] > s.bounds_max[i]) throw Error("planner: bounds: min > max");
    if (s.goal.min[i] > s.goal.max[i]) throw Error("planner: goal: min > max");
  }
  if (std::isnan(s.heading_min) != std::isnan(s.heading_max))
    throw Error("planner: heading: give both bounds, or neither (the start's heading)");
  if (!std::isnan(s.heading_min)) {
    checkFinite(s.heading_min, "heading");
    checkFinite(s.heading_max, "heading");
    if (s.heading_min > s.heading_max) throw Error("planner: heading: min > max");
  }
  if (!(s.range > 0) || !std::isfinite(s.range)) throw Error("planner: range must be > 0");
  if (!(s.heading_weight > 0) || !std::isfinite(s.heading_weight))
    throw Error("planner: heading_weight must be > 0");
  if (!(s.goal_bias >= 0 && s.goal_bias <= 1)) throw Error("planner: goal_bias must be in [0, 1]");
  if (!(s.min_contact_distance >= 0) || !std::isfinite(s.min_contact_distance))
    throw Error("planner: min_contact_distance must be >= 0");
  if (!(s.yaw_reach >= 0 && s.yaw_reach < M_PI / 2))
    throw Error("planner: yaw_reach must be in [0, pi/2) rad");
  mirrorPartners(s);
  if (s.max_calls < 1) throw Error("planner: max_calls must be >= 1");
  if (std::isnan(s.time_limit)) throw Error("planner: time_limit must be a number");
}

}  // namespace nspg
