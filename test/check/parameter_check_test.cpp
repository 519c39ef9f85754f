// Tests of the shared parameter checks (check/parameter_check.hpp): each check's accepted and
// refused values at and around its bound, nan and infinities, and the message naming the field,
// the value and what was expected. Compiled with the standard library only (no Eigen).

#include "check/parameter_check.hpp"

#include <gtest/gtest.h>

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace aerowrench::check {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The message of the ParameterError `check` throws, or "" if it does not throw.
std::string message_of(const std::function<void()>& check) {
  try {
    check();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterCheck, PositiveRefusesZeroNegativeNanAndInfinity) {
  EXPECT_EQ(message_of([] { require_positive("vehicle.mass_kg", 1e-300); }), "");
  EXPECT_EQ(message_of([] { require_positive("vehicle.mass_kg", 0.0); }),
            "vehicle.mass_kg = 0: expected a finite value > 0");
  EXPECT_EQ(message_of([] { require_positive("vehicle.mass_kg", -1.5); }),
            "vehicle.mass_kg = -1.5: expected a finite value > 0");
  EXPECT_EQ(message_of([] { require_positive("m", kNan); }),
            "m = nan: expected a finite value > 0");
  EXPECT_EQ(message_of([] { require_positive("m", kInf); }),
            "m = inf: expected a finite value > 0");
}

TEST(ParameterCheck, MessagesKeepSmallValuesAndNameTheUnit) {
  // std::to_string would print -1e-09 as "-0.000000".
  EXPECT_EQ(message_of([] { require_positive("grasp.grasp_force_N", -1e-9, "N"); }),
            "grasp.grasp_force_N = -1e-09: expected a finite value > 0 [N]");
  EXPECT_EQ(field("grasp", "slip_speed_mps"), "grasp.slip_speed_mps");
  EXPECT_EQ(field("", "slip_speed_mps"), "slip_speed_mps");
}

TEST(ParameterCheck, NonNegativeAcceptsZero) {
  EXPECT_EQ(message_of([] { require_non_negative("d", 0.0); }), "");
  EXPECT_EQ(message_of([] { require_non_negative("d", -0.25); }),
            "d = -0.25: expected a finite value >= 0");
  EXPECT_EQ(message_of([] { require_non_negative("d", kInf); }),
            "d = inf: expected a finite value >= 0");
}

TEST(ParameterCheck, FiniteRefusesNanAndInfinitiesOnly) {
  EXPECT_EQ(message_of([] { require_finite("x", -1e300); }), "");
  EXPECT_EQ(message_of([] { require_finite("x", -kInf); }), "x = -inf: expected a finite value");
  EXPECT_EQ(message_of([] { require_finite("x", kNan); }), "x = nan: expected a finite value");
}

TEST(ParameterCheck, RangesAtTheirBounds) {
  EXPECT_EQ(message_of([] { require_in_closed_range("eta", 0.0, 0.0, 1.0); }), "");
  EXPECT_EQ(message_of([] { require_in_closed_range("eta", 1.0, 0.0, 1.0); }), "");
  EXPECT_EQ(message_of([] { require_in_closed_range("eta", 1.0000001, 0.0, 1.0); }),
            "eta = 1.0000001: expected a value in [0, 1]");
  EXPECT_EQ(message_of([] { require_in_closed_range("eta", kNan, 0.0, 1.0); }),
            "eta = nan: expected a value in [0, 1]");
  EXPECT_EQ(message_of([] { require_in_open_range("zeta", 0.5, 0.0, kInf); }), "");
  EXPECT_EQ(message_of([] { require_in_open_range("zeta", 0.0, 0.0, kInf); }),
            "zeta = 0: expected a value in (0, inf)");
  EXPECT_EQ(message_of([] { require_in_half_open_range("p", 0.0, 0.0, 1.0); }), "");
  EXPECT_EQ(message_of([] { require_in_half_open_range("p", 1.0, 0.0, 1.0); }),
            "p = 1: expected a value in [0, 1)");
  EXPECT_EQ(message_of([] { require_in_half_open_range("p", kNan, 0.0, 1.0); }),
            "p = nan: expected a value in [0, 1)");
  EXPECT_EQ(message_of([] { require_at_least("n", 2.0, 2.0); }), "");
  EXPECT_EQ(message_of([] { require_at_least("n", kInf, 2.0); }), "");
  EXPECT_EQ(message_of([] { require_at_least("n", 1.5, 2.0); }), "n = 1.5: expected a value >= 2");
  EXPECT_EQ(message_of([] { require_greater_than("k", 2.0, 2.0); }), "k = 2: expected a value > 2");
  EXPECT_EQ(message_of([] { require_greater_than("k", kInf, 2.0); }), "");
}

TEST(ParameterCheck, VectorFormsNameTheFailingComponent) {
  const std::array<double, 3> inertia{0.1, 0.0, 0.2};
  EXPECT_EQ(message_of([&] { require_positive("vehicle.inertia", inertia); }),
            "vehicle.inertia[1] = 0: expected a finite value > 0");
  const std::vector<double> offsets{0.0, kNan};
  EXPECT_EQ(message_of([&] { require_finite("offset_m", offsets); }),
            "offset_m[1] = nan: expected a finite value");
  EXPECT_EQ(message_of([&] {
              require_non_negative("size_m", std::vector<double>{0.0, -2.0});
            }),
            "size_m[1] = -2: expected a finite value >= 0");
  EXPECT_EQ(message_of([] {
              require_nonzero("axis", std::array<double, 3>{0.0, 0.0, 1e-200});
            }),
            "");
  EXPECT_EQ(message_of([] {
              require_nonzero("axis", std::array<double, 3>{0.0, 0.0, 0.0});
            }),
            "axis norm = 0: expected a value > 0");
  EXPECT_EQ(message_of([] {
              require_nonzero("axis", std::array<double, 3>{kInf, 0.0, 0.0});
            }),
            "axis[0] = inf: expected a finite value");
}

TEST(ParameterCheck, ErrorsAreInvalidArguments) {
  EXPECT_THROW(require_positive("x", -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::check
