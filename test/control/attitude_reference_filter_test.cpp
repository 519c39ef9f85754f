// Tests of control/attitude_reference_filter: exact discretization (samples equal the analytic
// second-order step response for under-, critically and over-damped filters, at small and large
// ω_n T), derivatives consistent with the filtered angle (finite differences of a finer filter
// run on the same held input), yaw unwrapping across ±π, and the planner pass-through.

#include "control/attitude_reference_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "check/parameter_check.hpp"
#include "control/angle_wrap.hpp"

namespace aerowrench::control {
namespace {

constexpr double kPi = std::numbers::pi;

// Explicit parameters: the tests do not depend on the library defaults.
AttitudeReferenceFilterParams filter_params(bool yaw_from_planner) {
  AttitudeReferenceFilterParams params;
  params.natural_frequency_radps = 30.0;
  params.damping_ratio = 1.0;
  params.yaw_from_planner = yaw_from_planner;
  return params;
}

// Unit-step response x(t), ẋ(t) of ẍ = ω²(1 − x) − 2ζωẋ from rest.
struct StepResponse {
  double x, x_dot;
};
StepResponse analytic_step(double wn, double zeta, double t) {
  if (std::abs(zeta - 1.0) < 1e-12) {
    const double e = std::exp(-wn * t);
    return {1.0 - (1.0 + wn * t) * e, wn * wn * t * e};
  }
  if (zeta < 1.0) {
    const double wd = wn * std::sqrt(1.0 - zeta * zeta), e = std::exp(-zeta * wn * t);
    return {1.0 - e * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)),
            wn * wn / wd * e * std::sin(wd * t)};
  }
  const double root = wn * std::sqrt(zeta * zeta - 1.0);
  const double p1 = -zeta * wn + root, p2 = -zeta * wn - root;
  const double e1 = std::exp(p1 * t), e2 = std::exp(p2 * t);
  return {1.0 + (p2 * e1 - p1 * e2) / (p1 - p2), p1 * p2 * (e1 - e2) / (p1 - p2)};
}

struct StepCase {
  double wn, zeta, period;
};

class FilterStepResponse : public ::testing::TestWithParam<StepCase> {};

TEST_P(FilterStepResponse, SamplesEqualTheAnalyticResponse) {
  const StepCase c = GetParam();
  AttitudeReferenceFilterParams params;
  params.natural_frequency_radps = c.wn;
  params.damping_ratio = c.zeta;
  params.yaw_from_planner = false;
  AttitudeReferenceFilter filter(params, c.period);
  const Vec3 start(0.1, -0.2, 0.3), step(0.4, -0.25, 1.1);
  filter.reset(start);
  for (int k = 0; k < 200; ++k) {
    const AttitudeReference out = filter.update(start + step, 0.0, 0.0);
    const StepResponse s = analytic_step(c.wn, c.zeta, k * c.period);
    const double x_ddot = c.wn * c.wn * (1.0 - s.x) - 2.0 * c.zeta * c.wn * s.x_dot;
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(out.eta_d_rad(axis), start(axis) + step(axis) * s.x, 1e-12) << "k " << k;
      EXPECT_NEAR(out.eta_dot_d_radps(axis), step(axis) * s.x_dot, 1e-10 * c.wn) << "k " << k;
      EXPECT_NEAR(out.eta_ddot_d_radps2(axis), step(axis) * x_ddot, 1e-9 * c.wn * c.wn)
          << "k " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(DampingAndRate, FilterStepResponse,
                         ::testing::Values(StepCase{30.0, 1.0, 0.01}, StepCase{30.0, 0.6, 0.01},
                                           StepCase{30.0, 1.7, 0.01}, StepCase{250.0, 1.0, 0.01},
                                           StepCase{250.0, 0.3, 0.01}, StepCase{12.0, 0.9, 0.001}));

// A fine filter (period T/N) fed the same held input gives the continuous trajectory inside each
// coarse period; its one-sided second-order differences at t_k must match the coarse η̇_d and
// η̈_d (η̈_d is the acceleration just after t_k, with the new input applied). Truncation error
// ~h²|x'''|/3 with h = T/N.
TEST(AttitudeReferenceFilter, DerivativesMatchFiniteDifferencesOfTheAngle) {
  const AttitudeReferenceFilterParams params = filter_params(false);
  constexpr double kPeriod = 0.01;
  constexpr int kSub = 1000;
  constexpr double h = kPeriod / kSub;
  AttitudeReferenceFilter coarse(params, kPeriod), fine(params, h);
  coarse.reset(Vec3::Zero());
  fine.reset(Vec3::Zero());
  for (int k = 0; k < 60; ++k) {
    const double t = k * kPeriod;
    const Vec3 raw(0.3 * std::sin(5.0 * t) + (k > 20 ? 0.2 : 0.0), -0.2 * std::cos(3.0 * t),
                   0.5 * std::sin(2.0 * t));
    const AttitudeReference out = coarse.update(raw, 0.0, 0.0);
    Vec3 x[3], x_dot[3];
    for (int j = 0; j < kSub; ++j) {
      const AttitudeReference sub = fine.update(raw, 0.0, 0.0);
      if (j < 3) {
        x[j] = sub.eta_d_rad;
        x_dot[j] = sub.eta_dot_d_radps;
      }
    }
    const Vec3 dx = (-3.0 * x[0] + 4.0 * x[1] - x[2]) / (2.0 * h);
    const Vec3 ddx = (-3.0 * x_dot[0] + 4.0 * x_dot[1] - x_dot[2]) / (2.0 * h);
    EXPECT_LT((x[0] - out.eta_d_rad).norm(), 1e-12) << "k " << k;
    EXPECT_LT((dx - out.eta_dot_d_radps).norm(), 1e-6) << "k " << k;
    EXPECT_LT((ddx - out.eta_ddot_d_radps2).norm(), 1e-4) << "k " << k;
  }
}

TEST(AttitudeReferenceFilter, CentralDifferencesOfTheCoarseOutputAgreeToSecondOrder) {
  // At the control period alone: (x_{k+1} − x_{k−1})/(2T) vs ẋ_k for a slow raw input; error
  // bounded by T²|x'''|/6 plus the held-input ripple, both well below 2e-3 rad/s here.
  const AttitudeReferenceFilterParams params = filter_params(false);
  constexpr double kPeriod = 0.001;
  AttitudeReferenceFilter filter(params, kPeriod);
  filter.reset(Vec3::Zero());
  std::vector<AttitudeReference> out;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * kPeriod;
    out.push_back(filter.update(Vec3(0.3 * std::sin(2.0 * t), 0.1 * std::sin(3.0 * t), 0.0), 0, 0));
  }
  for (int k = 1000; k + 1 < 3000; ++k) {
    const Vec3 fd = (out[k + 1].eta_d_rad - out[k - 1].eta_d_rad) / (2.0 * kPeriod);
    EXPECT_LT((fd - out[k].eta_dot_d_radps).norm(), 2e-3) << "k " << k;
  }
}

TEST(AttitudeReferenceFilter, YawAcrossPlusMinusPiHasNoTwoPiJump) {
  const AttitudeReferenceFilterParams params = filter_params(false);
  constexpr double kPeriod = 0.01;
  AttitudeReferenceFilter filter(params, kPeriod);
  filter.reset(Vec3(0.0, 0.0, 3.0));
  constexpr double kRate = 1.0;  // [rad/s], the raw yaw ramps up through π
  double previous = 3.0;
  double max_rate = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double raw = wrap_to_pi(3.0 + kRate * k * kPeriod);
    const AttitudeReference out = filter.update(Vec3(0.0, 0.0, raw), 0.0, 0.0);
    const double psi = out.eta_d_rad(2);
    EXPECT_GT(psi, -kPi);
    EXPECT_LE(psi, kPi);
    EXPECT_LT(std::abs(wrap_to_pi(psi - previous)), 2.0 * kRate * kPeriod) << "k " << k;
    max_rate = std::max(max_rate, std::abs(out.eta_dot_d_radps(2)));
    previous = psi;
  }
  EXPECT_LT(max_rate, 1.01 * kRate);  // a 2π step would give ~ω_n·2π/e ≈ 70 rad/s
  // After 4 s the filter tracks the ramp with the ramp lag 2ζ/ω_n of the continuous filter plus
  // T/2 for the held input; the held input's sawtooth ripple, filtered at ω_n ≪ 2π/T, adds
  // about (ω_n T/2π)² · R T ≈ 2e-5 rad.
  EXPECT_NEAR(
      wrap_to_pi(previous - wrap_to_pi(3.0 + kRate * 399 * kPeriod)),
      -kRate * (2.0 * params.damping_ratio / params.natural_frequency_radps + kPeriod / 2.0), 1e-4);
}

TEST(AttitudeReferenceFilter, SmallYawStepAcrossPiIsSmall) {
  const AttitudeReferenceFilterParams params = filter_params(false);
  AttitudeReferenceFilter filter(params, 0.01);
  filter.reset(Vec3(0.0, 0.0, kPi - 0.05));
  for (int k = 0; k < 100; ++k) {
    const AttitudeReference out = filter.update(Vec3(0.0, 0.0, -kPi + 0.05), 0.0, 0.0);
    EXPECT_LT(std::abs(wrap_to_pi(out.eta_d_rad(2) - (kPi - 0.05))), 0.1 + 1e-12);
    EXPECT_GE(out.eta_dot_d_radps(2), 0.0);  // turns the short way, through +π
  }
  EXPECT_NEAR(wrap_to_pi(filter.eta_d_rad()(2) - (-kPi + 0.05)), 0.0, 1e-9);
}

TEST(AttitudeReferenceFilter, PlannerYawPassesThrough) {
  AttitudeReferenceFilter filter(filter_params(true), 0.01);
  filter.reset(Vec3::Zero());
  const AttitudeReference out = filter.update(Vec3(0.2, 0.1, 3.5), 0.7, -1.3);
  EXPECT_DOUBLE_EQ(out.eta_d_rad(2), wrap_to_pi(3.5));
  EXPECT_DOUBLE_EQ(out.eta_dot_d_radps(2), 0.7);
  EXPECT_DOUBLE_EQ(out.eta_ddot_d_radps2(2), -1.3);
  EXPECT_DOUBLE_EQ(out.eta_d_rad(0), 0.0);  // roll and pitch are filtered
  EXPECT_DOUBLE_EQ(out.eta_ddot_d_radps2(0), 900.0 * 0.2);
}

TEST(AttitudeReferenceFilter, ResetStartsAtRest) {
  AttitudeReferenceFilter filter(filter_params(true), 0.01);
  filter.update(Vec3(1.0, 1.0, 1.0), 0.0, 0.0);
  filter.update(Vec3(1.0, 1.0, 1.0), 0.0, 0.0);
  filter.reset(Vec3(0.1, 0.2, 4.0));
  const AttitudeReference out = filter.update(Vec3(0.1, 0.2, 4.0), 0.0, 0.0);
  EXPECT_LT((out.eta_d_rad - Vec3(0.1, 0.2, wrap_to_pi(4.0))).norm(), 1e-15);
  EXPECT_LT(out.eta_dot_d_radps.norm(), 1e-15);
  EXPECT_LT(out.eta_ddot_d_radps2.norm(), 1e-12);
}

TEST(AttitudeReferenceFilter, RejectsInvalidParameters) {
  AttitudeReferenceFilterParams params = filter_params(true);
  EXPECT_THROW(AttitudeReferenceFilter(params, 0.0), check::ParameterError);
  params.damping_ratio = -1.0;
  EXPECT_THROW(AttitudeReferenceFilter(params, 0.01), check::ParameterError);
}

}  // namespace
}  // namespace aerowrench::control
