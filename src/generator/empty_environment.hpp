#pragma once
// Private: the environment of a check given none (self-collisions only).

#include "nspg/collision/environment.hpp"

namespace nspg {

inline const Environment& emptyEnvironment() {
  static const Environment empty;
  return empty;
}

}  // namespace nspg
