#include "nspg/core/input_limits.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "nspg/core/error.hpp"

namespace nspg::limits {
namespace {

std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  throw Error(what.empty() ? detail : what + ": " + detail);
}

std::string lengthBound() {
  std::ostringstream s;
  s << kMaxLength;
  return s.str();
}

/// Sign and magnitude of a decimal integer's text; false if it is not one. `overflow`: the
/// magnitude is beyond 2^64 − 1.
bool decimal(const std::string& text, bool& negative, std::uint64_t& magnitude, bool& overflow) {
  std::size_t i = 0;
  negative = false;
  overflow = false;
  magnitude = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  if (i == text.size()) return false;
  for (; i < text.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(text[i]))) return false;
    const unsigned digit = static_cast<unsigned>(text[i] - '0');
    if (magnitude > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
      overflow = true;
    else
      magnitude = magnitude * 10 + digit;
  }
  return true;
}

}  // namespace

double checkFinite(double value, const std::string& what) {
  if (!std::isfinite(value)) fail(what, "must be a finite number, got " + show(value));
  return value;
}

double checkPositive(double value, const std::string& what) {
  checkFinite(value, what);
  if (!(value > 0)) fail(what, "must be > 0, got " + show(value));
  return value;
}

double checkLength(double value, const std::string& what) {
  checkFinite(value, what);
  if (std::abs(value) > kMaxLength)
    fail(what, show(value) + " m is beyond the bound of ±" + lengthBound() + " m");
  return value;
}

double checkPositiveLength(double value, const std::string& what) {
  checkFinite(value, what);
  if (!(value > 0)) fail(what, "must be > 0, got " + show(value));
  if (value > kMaxLength)
    fail(what, show(value) + " m is beyond the bound of " + lengthBound() + " m");
  return value;
}

double checkNonNegativeLength(double value, const std::string& what) {
  checkFinite(value, what);
  if (!(value >= 0)) fail(what, "must be >= 0, got " + show(value));
  if (value > kMaxLength)
    fail(what, show(value) + " m is beyond the bound of " + lengthBound() + " m");
  return value;
}

double checkFriction(double value, const std::string& what) {
  checkFinite(value, what);
  if (!(value > 0) || value > kMaxFriction)
    fail(what, "must be > 0 and <= " + show(kMaxFriction) + ", got " + show(value));
  return value;
}

double checkTimeout(double value, const std::string& what) {
  checkFinite(value, what);
  if (!(value >= 0)) fail(what, "must be >= 0 s (0: no timeout), got " + show(value));
  return value;
}

long checkIterationBudget(long long value, const std::string& what) {
  if (value < -1)
    fail(what, "must be >= -1 (-1: no iteration budget), got " + std::to_string(value));
  return static_cast<long>(checkRange(value, -1, std::numeric_limits<long>::max(), what));
}

long long checkRange(long long value, long long min, long long max, const std::string& what) {
  if (value < min || value > max)
    fail(what, std::to_string(value) + " is out of range [" + std::to_string(min) + ", " +
                   std::to_string(max) + "]");
  return value;
}

long long parseInteger(const std::string& text, long long min, long long max,
                       const std::string& what) {
  bool negative = false, overflow = false;
  std::uint64_t magnitude = 0;
  if (!decimal(text, negative, magnitude, overflow)) fail(what, "'" + text + "' is not an integer");
  const std::uint64_t most_negative =
      static_cast<std::uint64_t>(std::numeric_limits<long long>::max()) + 1;
  const bool fits =
      !overflow &&
      (negative ? magnitude <= most_negative
                : magnitude <= static_cast<std::uint64_t>(std::numeric_limits<long long>::max()));
  long long value = 0;
  if (fits)
    value = negative ? (magnitude == most_negative ? std::numeric_limits<long long>::min()
                                                   : -static_cast<long long>(magnitude))
                     : static_cast<long long>(magnitude);
  if (!fits || value < min || value > max)
    fail(what,
         text + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return value;
}

std::uint64_t parseUnsigned(const std::string& text, std::uint64_t max, const std::string& what) {
  bool negative = false, overflow = false;
  std::uint64_t magnitude = 0;
  if (!decimal(text, negative, magnitude, overflow)) fail(what, "'" + text + "' is not an integer");
  if (negative && (magnitude != 0 || overflow)) fail(what, "must be >= 0, got " + text);
  if (overflow || magnitude > max)
    fail(what, text + " is out of range [0, " + std::to_string(max) + "]");
  return magnitude;
}

double parseNumber(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool word = text.find_first_of("nNiI") != std::string::npos;  // nan, inf: not numbers
  if (text.empty() || end != begin + text.size() || word || std::isspace(text[0]))
    fail(what, "'" + text + "' is not a number");
  if (errno == ERANGE && std::abs(v) > 1) fail(what, text + " is beyond the range of a double");
  return checkFinite(v, what);
}

void checkStanceCount(std::size_t count, std::size_t max, const std::string& what) {
  if (count > max)
    fail(what, std::to_string(count) + " stances, more than the maximum " + std::to_string(max));
}

std::optional<std::string> budgetWarning(double timeout, long max_iterations) {
  if (timeout > 0 || max_iterations >= 0) return std::nullopt;
  return "no timeout (timeout 0) and no iteration budget (max_iterations -1): a search that "
         "finds nothing never ends";
}

}  // namespace nspg::limits
