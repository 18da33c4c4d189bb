#pragma once

#include <limits>

namespace nspg {

/// An absent bound (an unbounded joint, an inactive QP row).
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace nspg
