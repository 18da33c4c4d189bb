#pragma once
// JSON of a PostureCheck, shared by `nspg check` and `nspg generate`.

#include "json_output.hpp"
#include "nspg/generator/posture_check.hpp"

namespace nspg::cli {

inline Json wrenchesJson(const Stance& stability_stance, const StaticsResult& st) {
  auto list = Json::array();
  for (std::size_t i = 0; i < stability_stance.contacts.size(); ++i)
    list.push_back({{"frame", stability_stance.contacts[i].frame},
                    {"wrench", st.solved ? vectorJson(st.wrenches[i]) : Json(nullptr)}});
  return list;
}

inline Json collisionsJson(const CollisionReport& report) {
  auto list = Json::array();
  for (const auto& p : report.pairs) list.push_back({p.first, p.second});
  return list;
}

/// The worst actuated joint's |τ_j|/τ_max,j under the statics' wrenches (null when the QP was
/// not solved), its joint (null when none has an effort limit) and whether the limits are
/// constraints (parameters.torque_limits). `nspg check` only: the result formats do not carry
/// it yet.
inline void addTorqueJson(Json& j, const PostureCheck& c, bool constraint) {
  j["torque_ratio"] = number(c.torque_ratio);
  j["torque_ratio_joint"] = c.torque_joint.empty() ? Json(nullptr) : Json(c.torque_joint);
  j["torque_limits"] = constraint;
}

/// `contacts` (errors, and the wrench where the contact is in the stability stance),
/// limits, statics and collisions.
inline void addCheckJson(Json& j, const Stance& stance, const Stance& stability_stance,
                         const PostureCheck& c) {
  auto list = Json::array();
  for (std::size_t i = 0; i < c.contacts.size(); ++i) {
    const auto& r = c.contacts[i];
    Json w = nullptr;
    for (std::size_t k = 0; k < stability_stance.contacts.size(); ++k)
      if (stability_stance.contacts[k].frame == r.frame && c.statics.solved)
        w = vectorJson(c.statics.wrenches[k]);
    list.push_back({{"frame", r.frame},
                    {"type", toString(stance.contacts[i].type)},
                    {"position_error", r.position},
                    {"orientation_error", r.orientation},
                    {"wrench", w}});
  }
  j["contacts"] = list;
  j["contacts_met"] = c.contacts_met;
  j["joint_limits_ok"] = c.joint_limits_ok;
  j["joint_limit_margin"] = number(c.joint_limit_margin);
  j["joint_limit_worst_joint"] = c.worst_joint.empty() ? Json(nullptr) : Json(c.worst_joint);
  j["com"] = vectorJson(c.com);
  j["stable"] = c.statics.stable;
  j["statics_residual"] = {{"force", c.statics.force_residual},
                           {"moment", c.statics.moment_residual}};
  j["statics_reason"] = c.statics.reason;
  j["collision_free"] = c.collision_free;
  j["collisions"] = collisionsJson(c.collisions);
  j["feasible"] = c.feasible;
  j["reasons"] = c.reasons;
}

}  // namespace nspg::cli
