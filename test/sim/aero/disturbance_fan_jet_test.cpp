#include "sim/aero/disturbance_fan_jet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/statistics.hpp"

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

FanJetParams still_fan() {
  FanJetParams p;  // R = 0.2 m (d = 0.4 m), U_J = 5.2 m/s, B = 5.8, S = 0.094
  p.turbulence_intensity = 0.0;
  return p;
}

TEST(RoundJet, CoreLengthIsBTimesTheDiameter) {
  EXPECT_DOUBLE_EQ(round_jet_core_length_m(still_fan()), 5.8 * 0.4);  // ≈ 6 diameters
}

TEST(RoundJet, CentrelineIsTheExitSpeedInTheCoreThenDecaysAsOneOverX) {
  const FanJetParams p = still_fan();
  const double x_c = 2.32;
  for (const double x : {0.01, 0.2, 0.538, 1.5, 2.3199}) {
    EXPECT_EQ(round_jet_centreline_speed_mps(p, x), 5.2) << "x = " << x;
  }
  // U_c = U_J B d / x: at 2 x_c half the exit speed, at 10 d: 5.2 · 5.8/10.
  EXPECT_NEAR(round_jet_centreline_speed_mps(p, 2.0 * x_c), 2.6, 1e-12);
  EXPECT_NEAR(round_jet_centreline_speed_mps(p, 4.0), 5.2 * 5.8 / 10.0, 1e-12);
  // Continuous at the end of the core.
  EXPECT_NEAR(round_jet_centreline_speed_mps(p, x_c * (1.0 + 1e-12)), 5.2, 1e-9);
  // Still air upstream of the exit plane.
  EXPECT_EQ(round_jet_centreline_speed_mps(p, 0.0), 0.0);
  EXPECT_EQ(round_jet_centreline_speed_mps(p, -0.3), 0.0);
}

TEST(RoundJet, FarFieldRadialProfileIsGaussianWithHalfWidthSx) {
  const FanJetParams p = still_fan();
  const double x = 4.0;
  const double centre = round_jet_mean_speed_mps(p, x, 0.0);
  const double r_half = 0.094 * x;
  EXPECT_NEAR(round_jet_mean_speed_mps(p, x, r_half) / centre, 0.5, 1e-12);
  EXPECT_NEAR(round_jet_mean_speed_mps(p, x, 2.0 * r_half) / centre, 1.0 / 16.0, 1e-12);
  EXPECT_NEAR(round_jet_mean_speed_mps(p, x, 0.3) / centre,
              std::exp(-std::log(2.0) * std::pow(0.3 / r_half, 2)), 1e-12);
}

TEST(RoundJet, NearFieldHasAUniformCoreAndAGaussianShearLayer) {
  const FanJetParams p = still_fan();
  const double x = 0.538;
  const double r_core = 0.2 * (1.0 - x / 2.32);  // 0.1536 m
  const double width = 0.094 * x;                // 0.0506 m
  EXPECT_EQ(round_jet_mean_speed_mps(p, x, 0.0), 5.2);
  EXPECT_EQ(round_jet_mean_speed_mps(p, x, r_core - 1e-9), 5.2);
  EXPECT_NEAR(round_jet_mean_speed_mps(p, x, r_core + width), 2.6, 1e-12);
  EXPECT_NEAR(round_jet_mean_speed_mps(p, x, r_core + 2.0 * width), 5.2 / 16.0, 1e-12);
  // At the exit plane the profile tends to a top hat of radius R.
  EXPECT_EQ(round_jet_mean_speed_mps(p, 1e-6, 0.199), 5.2);
  EXPECT_LT(round_jet_mean_speed_mps(p, 1e-6, 0.201), 1e-12);
}

TEST(FanJet, PlacesTheProfileAlongAnArbitraryAxis) {
  FanJetParams p = still_fan();
  p.exit_centre_W_m = Vector3d(1.0, -2.0, 0.7);
  p.direction_W = Vector3d(1.0, 2.0, -0.5);  // normalized by the model
  const FanJet fan(p, Rng(1));
  const Vector3d e = p.direction_W.normalized();
  const Vector3d perp = e.cross(Vector3d::UnitZ()).normalized();
  const double x = 3.0;
  const double r = 0.25;
  const Vector3d point = p.exit_centre_W_m + x * e + r * perp;
  const Vector3d expected = round_jet_mean_speed_mps(p, x, r) * e;
  EXPECT_LT((fan.air_velocity_W(point) - expected).norm(), 1e-12);
  EXPECT_LT((fan.mean_air_velocity_W(point) - expected).norm(), 1e-12);
  EXPECT_EQ(fan.air_velocity_W(p.exit_centre_W_m - 0.1 * e), Vector3d::Zero());
}

// Turbulence I = 0.2, τ = 0.05 s, sampled every 0.05 s: 10⁵ samples, relative standard error of
// the variances ≈ 0.5%; tolerance 3% on σ, 1% of U on the mean.
TEST(FanJet, TurbulenceHasTheSpecifiedIntensity) {
  FanJetParams p = still_fan();
  p.turbulence_intensity = 0.2;
  FanJet fan(p, Rng(77));
  const Vector3d point = p.exit_centre_W_m + Vector3d(0.5, 0.0, 0.0);
  std::vector<double> axial, lateral, vertical;
  for (int i = 1; i <= 100'000; ++i) {
    fan.advance_to(0.05 * i);
    const Vector3d v = fan.air_velocity_W(point);
    axial.push_back(v.x());
    lateral.push_back(v.y());
    vertical.push_back(v.z());
  }
  EXPECT_NEAR(test::sample_mean(axial), 5.2, 0.052);
  EXPECT_NEAR(std::sqrt(test::sample_variance(axial)), 0.2 * 5.2, 0.03 * 0.2 * 5.2);
  EXPECT_NEAR(std::sqrt(test::sample_variance(lateral)), 0.2 * 5.2, 0.03 * 0.2 * 5.2);
  EXPECT_NEAR(std::sqrt(test::sample_variance(vertical)), 0.2 * 5.2, 0.03 * 0.2 * 5.2);
  EXPECT_NEAR(test::sample_autocorrelation(axial, 1), std::exp(-1.0), 0.02);
}

TEST(FanJet, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  const FanJetParams p;  // default turbulence
  FanJet a(p, Rng(3)), b(p, Rng(3)), c(p, Rng(4));
  const Vector3d point = p.exit_centre_W_m + Vector3d(0.4, 0.05, 0.0);
  bool any_difference = false;
  for (int i = 1; i <= 1000; ++i) {
    a.advance_to(1e-3 * i);
    b.advance_to(1e-3 * i);
    c.advance_to(1e-3 * i);
    ASSERT_EQ(a.air_velocity_W(point), b.air_velocity_W(point));
    any_difference |= a.air_velocity_W(point) != c.air_velocity_W(point);
  }
  EXPECT_TRUE(any_difference);
}

TEST(FanJetParams, ValidateNamesTheField) {
  FanJetParams p;
  p.direction_W = Vector3d::Zero();
  try {
    p.validate("fans[0]");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "fans[0].direction_W norm = 0: expected a value > 0");
  }
  p = FanJetParams{};
  p.turbulence_intensity = 1.5;
  EXPECT_THROW(FanJet(p, Rng(1)), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
