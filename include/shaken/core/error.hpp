#pragma once
// One error type for invalid parameters. Its message names the parameter, the value
// given and the allowed range, e.g.
//   "shaken: invalid parameter Gamma = -1: allowed range (0, inf)"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace shaken {

class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(std::string name, std::string value, std::string allowed)
      : std::invalid_argument("shaken: invalid parameter " + name + " = " + value +
                              ": allowed " + allowed),
        name_(std::move(name)), value_(std::move(value)), allowed_(std::move(allowed)) {}

  InvalidParameter(std::string name, double value, std::string allowed)
      : InvalidParameter(std::move(name), format(value), std::move(allowed)) {}

  const std::string& name() const noexcept { return name_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

  /// Shortest text that reads back as the same double ("0.1", "inf", "nan").
  static std::string format(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

 private:
  std::string name_, value_, allowed_;
};

namespace detail {
inline std::string bound(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "inf";
  if (v == -std::numeric_limits<double>::infinity()) return "-inf";
  return InvalidParameter::format(v);
}
}  // namespace detail

/// Interval kinds for range checks.
enum class Bounds { open, closed, open_closed, closed_open };

/// Throws InvalidParameter unless `value` is finite and lies in the interval (lo, hi)
/// of the given kind. Returns value, so it can be used in initialiser lists.
inline double require_range(const std::string& name, double value, double lo, double hi,
                            Bounds b = Bounds::open) {
  const bool lo_ok = (b == Bounds::closed || b == Bounds::closed_open) ? value >= lo : value > lo;
  const bool hi_ok = (b == Bounds::closed || b == Bounds::open_closed) ? value <= hi : value < hi;
  if (!std::isfinite(value) || !lo_ok || !hi_ok) {
    const char* l = (b == Bounds::closed || b == Bounds::closed_open) ? "[" : "(";
    const char* r = (b == Bounds::closed || b == Bounds::open_closed) ? "]" : ")";
    throw InvalidParameter(name, value,
                           std::string(l) + detail::bound(lo) + ", " + detail::bound(hi) + r);
  }
  return value;
}

/// Finite and strictly positive.
inline double require_positive(const std::string& name, double value) {
  return require_range(name, value, 0.0, std::numeric_limits<double>::infinity());
}

/// Finite and >= 0.
inline double require_non_negative(const std::string& name, double value) {
  return require_range(name, value, 0.0, std::numeric_limits<double>::infinity(),
                       Bounds::closed_open);
}

/// Finite (any sign).
inline double require_finite(const std::string& name, double value) {
  if (!std::isfinite(value)) throw InvalidParameter(name, value, "finite values");
  return value;
}

}  // namespace shaken
