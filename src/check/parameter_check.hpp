#pragma once
// The range checks of every layer's parameter structs, in one place. A failed check throws
// ParameterError whose message names the field, the value and what was expected, e.g.
// "vehicle.mass_kg = -1: expected a finite value > 0" or "grasp.grasp_force_N = nan: expected
// a finite value > 0 [N]". Header-only and the standard library only, so that src/control stays
// Eigen-only and src/sim needs nothing of control. The vector forms take anything with size()
// and operator[] (Eigen vectors, std::vector, std::array) and name the failing component,
// "field[i]".

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace aerowrench::check {

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// "prefix.name", or "name" with an empty prefix.
inline std::string field(std::string_view prefix, std::string_view name) {
  std::string out(prefix);
  if (!out.empty()) out += '.';
  out += name;
  return out;
}

// A number as the messages print it: up to 12 significant digits, nan and inf spelled out.
inline std::string number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

// Throws ParameterError("field = value: expected <expected>[ [unit]]").
[[noreturn]] inline void fail(std::string_view field, double value, std::string_view expected,
                              std::string_view unit = {}) {
  std::string message = std::string(field) + " = " + number(value) + ": expected ";
  message += expected;
  if (!unit.empty()) message += " [" + std::string(unit) + "]";
  throw ParameterError(message);
}

// Throws unless value is finite and > 0.
inline void require_positive(std::string_view field, double value, std::string_view unit = {}) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(field, value, "a finite value > 0", unit);
}
// Throws unless value is finite and >= 0.
inline void require_non_negative(std::string_view field, double value, std::string_view unit = {}) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(field, value, "a finite value >= 0", unit);
}
// Throws unless value is finite.
inline void require_finite(std::string_view field, double value, std::string_view unit = {}) {
  if (!std::isfinite(value)) fail(field, value, "a finite value", unit);
}
// Throws unless lo < value < hi (pass ±infinity for an open side).
inline void require_in_open_range(std::string_view field, double value, double lo, double hi) {
  if (!(value > lo && value < hi)) {
    fail(field, value, "a value in (" + number(lo) + ", " + number(hi) + ")");
  }
}
// Throws unless lo <= value <= hi.
inline void require_in_closed_range(std::string_view field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    fail(field, value, "a value in [" + number(lo) + ", " + number(hi) + "]");
  }
}
// Throws unless lo <= value < hi (a probability that must stay below 1, say).
inline void require_in_half_open_range(std::string_view field, double value, double lo, double hi) {
  if (!(value >= lo && value < hi)) {
    fail(field, value, "a value in [" + number(lo) + ", " + number(hi) + ")");
  }
}
// Throws unless value >= lower (value may be +infinity).
inline void require_at_least(std::string_view field, double value, double lower) {
  if (!(value >= lower)) fail(field, value, "a value >= " + number(lower));
}
// Throws unless value > lower (value may be +infinity).
inline void require_greater_than(std::string_view field, double value, double lower) {
  if (!(value > lower)) fail(field, value, "a value > " + number(lower));
}

template <class Vector>
concept IndexableVector = !std::is_arithmetic_v<Vector> && requires(const Vector& v) {
  v.size();
  static_cast<double>(v[0]);
};

inline std::string component(std::string_view field, std::size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

// Every component finite and > 0.
template <IndexableVector Vector>
void require_positive(std::string_view field, const Vector& value, std::string_view unit = {}) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(value.size()); ++i) {
    require_positive(component(field, i), static_cast<double>(value[i]), unit);
  }
}
// Every component finite and >= 0.
template <IndexableVector Vector>
void require_non_negative(std::string_view field, const Vector& value, std::string_view unit = {}) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(value.size()); ++i) {
    require_non_negative(component(field, i), static_cast<double>(value[i]), unit);
  }
}
// Every component finite.
template <IndexableVector Vector>
void require_finite(std::string_view field, const Vector& value, std::string_view unit = {}) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(value.size()); ++i) {
    require_finite(component(field, i), static_cast<double>(value[i]), unit);
  }
}
// Every component finite and the Euclidean norm > 0.
template <IndexableVector Vector>
void require_nonzero(std::string_view field, const Vector& value) {
  require_finite(field, value);
  bool nonzero = false;  // not the norm itself: a squared 1e-200 underflows
  for (std::size_t i = 0; i < static_cast<std::size_t>(value.size()); ++i) {
    nonzero = nonzero || static_cast<double>(value[i]) != 0.0;
  }
  if (!nonzero) fail(std::string(field) + " norm", 0.0, "a value > 0");
}

}  // namespace aerowrench::check
