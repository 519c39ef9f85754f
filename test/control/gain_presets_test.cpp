// Tests of control/gain_presets: the paper's printed set, the realizable set's inertia scaling
// and its hover error dynamics, and that the AttitudeGains defaults are that set for the
// Pelican.

#include "control/gain_presets.hpp"

#include <gtest/gtest.h>

#include <complex>

#include "check/parameter_check.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {
namespace {

TEST(GainPresets, PaperSetIsSection71AsPrinted) {
  const AttitudeGains g = paper_attitude_gains();
  EXPECT_EQ(g.stiffness_Nm_per_rad, Vec3(625.0, 625.0, 225.0));
  EXPECT_EQ(g.damping_Nms_per_rad, Vec3(50.0, 50.0, 30.0));
  EXPECT_EQ(g.coupling_per_s, 100.0);
}

TEST(GainPresets, RealizableSetScalesWithTheInertiaDiagonal) {
  Mat3 inertia;
  inertia << 2.1e-3, 1e-5, 0.0, 1e-5, 2.9e-3, 0.0, 0.0, 0.0, 4.4e-3;
  const AttitudeGains g = realizable_attitude_gains(inertia);
  const NormalizedAttitudeGains n = realizable_normalized_attitude_gains();
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(g.stiffness_Nm_per_rad(i), n.stiffness_per_s2(i) * inertia(i, i));
    EXPECT_DOUBLE_EQ(g.damping_Nms_per_rad(i), n.damping_per_s(i) * inertia(i, i));
  }
  EXPECT_EQ(g.coupling_per_s, n.coupling_per_s);
  Mat3 bad = inertia;
  bad(1, 1) = 0.0;
  EXPECT_THROW(realizable_attitude_gains(bad), check::ParameterError);
}

// Real hover poles of ë + (ν + D/I) ė + ((ν D + K)/I) e = 0 for axis i of a normalized set.
std::pair<double, double> hover_poles(const NormalizedAttitudeGains& n, int i) {
  const double a1 = n.coupling_per_s + n.damping_per_s(i);
  const double a0 = n.coupling_per_s * n.damping_per_s(i) + n.stiffness_per_s2(i);
  const double disc = std::sqrt(a1 * a1 - 4.0 * a0);
  return {(-a1 + disc) / 2.0, (-a1 - disc) / 2.0};
}

// Roll and pitch: poles −18 and −20 rad/s; yaw: −8 and −16 rad/s.
TEST(GainPresets, RealizableSetHasTheDocumentedHoverPoles) {
  const NormalizedAttitudeGains n = realizable_normalized_attitude_gains();
  for (int i = 0; i < 3; ++i) {
    const auto [slow, fast] = hover_poles(n, i);
    EXPECT_NEAR(slow, i < 2 ? -18.0 : -8.0, 1e-12);
    EXPECT_NEAR(fast, i < 2 ? -20.0 : -16.0, 1e-12);
    EXPECT_GT(n.stiffness_per_s2(i), 0.0);  // K_o, D_o, ν positive definite (Section 5)
    EXPECT_GT(n.damping_per_s(i), 0.0);
  }
  EXPECT_GT(n.coupling_per_s, 0.0);
}

// The damped set: −8 and −16 rad/s on every axis.
TEST(GainPresets, DampedSetHasTheDocumentedHoverPoles) {
  const NormalizedAttitudeGains n = damped_normalized_attitude_gains();
  for (int i = 0; i < 3; ++i) {
    const auto [slow, fast] = hover_poles(n, i);
    EXPECT_NEAR(slow, -8.0, 1e-12);
    EXPECT_NEAR(fast, -16.0, 1e-12);
  }
  const AttitudeGains g = damped_attitude_gains(VehicleParams{}.inertia_body_kgm2);
  EXPECT_NEAR(g.stiffness_Nm_per_rad.x(), 84.0 * 3.4e-3, 1e-15);
}

TEST(GainPresets, AttitudeGainsDefaultsAreTheRealizableSetForThePelican) {
  const AttitudeGains defaults;
  const AttitudeGains derived = realizable_attitude_gains(VehicleParams{}.inertia_body_kgm2);
  EXPECT_TRUE(defaults.stiffness_Nm_per_rad.isApprox(derived.stiffness_Nm_per_rad, 1e-14));
  EXPECT_TRUE(defaults.damping_Nms_per_rad.isApprox(derived.damping_Nms_per_rad, 1e-14));
  EXPECT_EQ(defaults.coupling_per_s, derived.coupling_per_s);
}

// The paper's position gains per unit mass: exact for its 1.2 kg, proportional to the mass.
TEST(GainPresets, PaperPositionGainsScaleWithTheMass) {
  const PositionGains pelican = paper_position_gains(1.2);
  EXPECT_EQ(pelican.stiffness_N_per_m, Vec3(25.0, 25.0, 100.0));
  EXPECT_EQ(pelican.damping_Ns_per_m, Vec3(10.0, 10.0, 20.0));
  const PositionGains light = paper_position_gains(0.027);
  EXPECT_NEAR(light.stiffness_N_per_m.z(), 100.0 * 0.027 / 1.2, 1e-12);
  EXPECT_NEAR(light.damping_Ns_per_m.x(), 10.0 * 0.027 / 1.2, 1e-12);
}

// slowed_gains moves every continuous pole by κ: the hover error dynamics a1 = ν + D/I,
// a0 = (ν D + K)/I become κ a1, κ² a0.
TEST(GainPresets, SlowedGainsScaleEveryRate) {
  ControllerParams p;
  p.attitude = realizable_attitude_gains(VehicleParams{}.inertia_body_kgm2);
  const double kappa = 0.7, inertia = VehicleParams{}.inertia_body_kgm2(0, 0);
  const ControllerParams s = slowed_gains(p, kappa);
  const auto a1 = [&](const AttitudeGains& g) {
    return g.coupling_per_s + g.damping_Nms_per_rad(0) / inertia;
  };
  const auto a0 = [&](const AttitudeGains& g) {
    return (g.coupling_per_s * g.damping_Nms_per_rad(0) + g.stiffness_Nm_per_rad(0)) / inertia;
  };
  EXPECT_NEAR(a1(s.attitude), kappa * a1(p.attitude), 1e-9);
  EXPECT_NEAR(a0(s.attitude), kappa * kappa * a0(p.attitude), 1e-9);
  EXPECT_NEAR(s.position.stiffness_N_per_m.z(), kappa * kappa * p.position.stiffness_N_per_m.z(),
              1e-12);
  EXPECT_NEAR(s.reference_filter.natural_frequency_radps,
              kappa * p.reference_filter.natural_frequency_radps, 1e-12);
  EXPECT_THROW(slowed_gains(p, 0.0), check::ParameterError);
}

// The fit keeps a set that passes, slows one that does not until it passes with the margin
// (and no faster κ of the sequence would), and says when nothing down to the floor does.
TEST(GainPresets, FitSlowsTheDefaultsOnlyAsMuchAsTheLoopNeeds) {
  GainCheckInput input;
  input.controller.attitude = realizable_attitude_gains(input.vehicle.inertia_body_kgm2);
  input.timing.motor_time_constant_s = 0.025;
  const GainFit pelican = fit_gains_to_loop(input, 0.02);
  EXPECT_TRUE(pelican.found);
  EXPECT_EQ(pelican.time_scale, 1.0);
  EXPECT_TRUE(check_gain_stability(input).stable);

  // Slower motors: the defaults do not fly (margin −0.0004), 0.9⁴ ≈ 0.66 passes with 0.022.
  // (At 0.08 s none passes with 0.02: slowing moves the poles towards 1 as well, and the
  // margin peaks at 0.0145 near κ = 0.43.)
  input.timing.motor_time_constant_s = 0.06;
  ASSERT_FALSE(check_gain_stability(input).stable);
  const GainFit slow = fit_gains_to_loop(input, 0.02);
  ASSERT_TRUE(slow.found);
  EXPECT_LT(slow.time_scale, 1.0);
  EXPECT_TRUE(slow.report.stable);
  EXPECT_GE(slow.report.margin, 0.02);
  GainCheckInput faster = input;
  faster.controller = slowed_gains(input.controller, slow.time_scale / 0.9);
  const GainCheckReport one_step_faster = check_gain_stability(faster);
  EXPECT_FALSE(one_step_faster.stable && one_step_faster.margin >= 0.02);

  input.timing.motor_time_constant_s = 2.0;
  EXPECT_FALSE(fit_gains_to_loop(input, 0.02).found);
}

}  // namespace
}  // namespace aerowrench::control
