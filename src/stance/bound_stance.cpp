#include "nspg/stance/bound_stance.hpp"

#include <algorithm>

#include "util/hash.hpp"

namespace nspg {

std::uint64_t stanceKey(const Stance& stance) {
  Fnv1a h;
  for (const Contact& c : stance.contacts) {
    h.add(c.frame);
    h.add("\0", 1);
    const int type = static_cast<int>(c.type);
    h.add(&type, sizeof type);
    h.add(c.position.data(), 3 * sizeof(double));
    h.add(c.orientation.coeffs().data(), 4 * sizeof(double));
    h.add(&c.friction, sizeof(double));
    h.add(c.half_size.data(), 2 * sizeof(double));
    h.add(&c.min_normal_force, sizeof(double));
    h.add(&c.max_normal_force, sizeof(double));
  }
  return h.value();
}

BoundStance::BoundStance(const RobotModel& robot, const Stance& stance) : stance_(&stance) {
  validateStance(stance, robot);
  const auto& chains = robot.chains();
  constrained_.assign(chains.size(), 0);
  for (const Contact& contact : stance.contacts) {
    const int f = robot.frameId(contact.frame);
    frame_ids_.push_back(f);
    const std::string a = robot.frameLink(f), b = robot.parentLink(f);
    for (std::size_t c = 0; c < chains.size(); ++c)
      if (std::any_of(chains[c].links.begin(), chains[c].links.end(),
                      [&](const std::string& l) { return l == a || l == b; }))
        constrained_[c] = 1;
  }
  key_ = stanceKey(stance);
}

}  // namespace nspg
