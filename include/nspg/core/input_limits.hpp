#pragma once
/// \file core/input_limits.hpp
/// One rule for each kind of number in nspg's input. The problem and scenario readers apply
/// them to their keys, and a command line can apply the same rules to its options. Each check
/// returns the value when it is valid and otherwise throws nspg::Error "WHAT: ..." where WHAT
/// is the caller's name for the value ("key 'parameters.timeout'", "--timeout"); the file
/// readers prefix that with FILE:LINE. docs/problem-format.md lists the rules.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace nspg::limits {

/// m: the bound of every position coordinate, size, step and path length (±1e4 m).
inline constexpr double kMaxLength = 1e4;
/// The largest friction coefficient μ accepted: μ ∈ (0, 10].
inline constexpr double kMaxFriction = 10;
/// The default maximum number of stances of a scenario, generators expanded.
inline constexpr std::size_t kDefaultMaxStances = 100000;

/// Any real number: finite.
double checkFinite(double value, const std::string& what);
/// Finite and > 0 (time steps, tolerances, forces).
double checkPositive(double value, const std::string& what);
/// A coordinate or offset, m: finite, within ±1e4.
double checkLength(double value, const std::string& what);
/// A size, step or resolution, m: in (0, 1e4].
double checkPositiveLength(double value, const std::string& what);
/// A distance that may be zero, m: in [0, 1e4].
double checkNonNegativeLength(double value, const std::string& what);
/// A friction coefficient μ: in (0, 10].
double checkFriction(double value, const std::string& what);
/// A timeout T, s: finite and ≥ 0, 0 meaning none.
double checkTimeout(double value, const std::string& what);
/// An iteration budget: ≥ −1, −1 meaning none (any other negative value is an error).
long checkIterationBudget(long long value, const std::string& what);
/// An integer within [min, max].
long long checkRange(long long value, long long min, long long max, const std::string& what);

/// A decimal integer's text (optional sign) within [min, max]: text that is not an integer,
/// or one beyond the range (also beyond the range of long long), is an error naming both.
long long parseInteger(const std::string& text, long long min, long long max,
                       const std::string& what);
/// A non-negative decimal integer's text within [0, max] (seeds: the whole uint64 range).
std::uint64_t parseUnsigned(const std::string& text, std::uint64_t max, const std::string& what);

/// A real number's text (decimal or scientific notation, nothing after it), finite: "nan",
/// "inf", "1e999" and "3x" are errors naming `what`.
double parseNumber(const std::string& text, const std::string& what);

/// The number of stances of a sequence against its maximum: more is an error "WHAT: COUNT
/// stances, more than the maximum MAX".
void checkStanceCount(std::size_t count, std::size_t max, const std::string& what);

/// The warning for a search that never ends when nothing is found: no timeout (T = 0) and
/// no iteration budget (−1); otherwise nothing.
std::optional<std::string> budgetWarning(double timeout, long max_iterations);

}  // namespace nspg::limits
