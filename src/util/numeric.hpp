#pragma once

#include <limits>

namespace nspg {

/// An absent bound (an unbounded joint, an inactive QP row).
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// A value not measured, or not defined (a volume of an open mesh).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace nspg
