#pragma once
/// \file bound_stance.hpp
/// A stance checked against a robot once and bound to it: the frame id of each contact, the
/// chains it constrains (those holding the link a contact frame hangs on, §5.2.1) and a key
/// that identifies its contents for per-stance caches. The generators bind σ_i and the
/// stability stance once per call; the IK and the statics then take it unchecked.

#include <cstdint>
#include <vector>

#include "nspg/robot/robot_model.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {

class BoundStance {
 public:
  /// Validates `stance` against `robot` (validateStance; throws nspg::Error) and binds it.
  /// `stance` is referenced, not copied: it must outlive the bound stance.
  BoundStance(const RobotModel& robot, const Stance& stance);

  const Stance& stance() const { return *stance_; }
  int size() const { return stance_->size(); }
  /// RobotModel::frameId of each contact's frame, in the stance's order.
  const std::vector<int>& frameIds() const { return frame_ids_; }
  /// Per chain of RobotModel::chains(): 1 when a contact of the stance constrains it.
  const std::vector<char>& constrainedChains() const { return constrained_; }
  /// FNV-1a of every field of every contact: equal keys, equal stances.
  std::uint64_t key() const { return key_; }

 private:
  const Stance* stance_;
  std::vector<int> frame_ids_;
  std::vector<char> constrained_;
  std::uint64_t key_ = 0;
};

/// The key BoundStance::key() gives `stance` (no validation).
std::uint64_t stanceKey(const Stance& stance);

}  // namespace nspg
