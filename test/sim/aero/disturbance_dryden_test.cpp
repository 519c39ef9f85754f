#include "sim/aero/disturbance_dryden.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/statistics.hpp"

namespace aerowrench::sim {
namespace {

using test::sample_autocorrelation;
using test::sample_correlation;
using test::sample_mean;
using test::sample_variance;

// Autocorrelations of the Dryden forms (MIL-F-8785C), normalized: longitudinal e^{−τ/T},
// lateral and vertical (1 − τ/(2T)) e^{−τ/T}, T = L/V.
double rho_longitudinal(double tau, double T) { return std::exp(-tau / T); }
double rho_transverse(double tau, double T) { return (1.0 - tau / (2.0 * T)) * std::exp(-tau / T); }

DrydenParams test_params() {
  DrydenParams p;
  p.sigma_mps = Eigen::Vector3d(1.2, 0.8, 0.5);
  p.length_m = Eigen::Vector3d(30.0, 20.0, 5.0);
  p.airspeed_mps = 10.0;  // T = (3, 2, 0.5) s
  return p;
}

struct Series {
  std::vector<double> u, v, w;
};

Series simulate(const DrydenParams& p, std::uint64_t seed, double step_s, std::size_t n) {
  DrydenTurbulence turbulence(p, Rng(seed));
  Series s;
  s.u.resize(n);
  s.v.resize(n);
  s.w.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    turbulence.advance_to(static_cast<double>(i + 1) * step_s);
    const Eigen::Vector3d vel = turbulence.velocity_mps();
    s.u[i] = vel.x();
    s.v[i] = vel.y();
    s.w[i] = vel.z();
  }
  return s;
}

// 2·10⁶ samples every 0.05 s (10⁵ s of turbulence; 3.3·10⁴ correlation times of the slowest
// component). Relative standard error of the variance ≈ √(2 Σρ²/N): at most 0.8% (u); of the
// autocorrelations at most ≈ 0.008. Tolerances: 4% on σ², 0.03 on ρ.
TEST(DrydenTurbulence, VarianceAndCorrelationTimeMatchTheSpecification) {
  const DrydenParams p = test_params();
  constexpr double kStep = 0.05;
  const Series s = simulate(p, 2024, kStep, 2'000'000);
  const Eigen::Vector3d T = p.length_m / p.airspeed_mps;

  EXPECT_NEAR(sample_mean(s.u), 0.0, 0.05 * p.sigma_mps.x());
  EXPECT_NEAR(sample_variance(s.u) / std::pow(p.sigma_mps.x(), 2), 1.0, 0.04);
  EXPECT_NEAR(sample_variance(s.v) / std::pow(p.sigma_mps.y(), 2), 1.0, 0.04);
  EXPECT_NEAR(sample_variance(s.w) / std::pow(p.sigma_mps.z(), 2), 1.0, 0.04);

  for (const double lag_in_T : {0.5, 1.0, 2.0}) {
    const auto lag = [&](double t) { return static_cast<std::size_t>(std::lround(t / kStep)); };
    EXPECT_NEAR(sample_autocorrelation(s.u, lag(lag_in_T * T.x())),
                rho_longitudinal(lag_in_T * T.x(), T.x()), 0.03)
        << "u at " << lag_in_T << " T";
    EXPECT_NEAR(sample_autocorrelation(s.v, lag(lag_in_T * T.y())),
                rho_transverse(lag_in_T * T.y(), T.y()), 0.03)
        << "v at " << lag_in_T << " T";
    EXPECT_NEAR(sample_autocorrelation(s.w, lag(lag_in_T * T.z())),
                rho_transverse(lag_in_T * T.z(), T.z()), 0.03)
        << "w at " << lag_in_T << " T";
  }
  // The correlation time of u: the autocorrelation crosses e⁻¹ at τ = L_u/V = 3 s.
  std::size_t k = 0;
  while (sample_autocorrelation(s.u, k) > std::exp(-1.0)) {
    ++k;
  }
  EXPECT_NEAR(k * kStep, T.x(), 0.1 * T.x());

  // The three components are independent.
  EXPECT_NEAR(sample_correlation(s.u, s.v), 0.0, 0.03);
  EXPECT_NEAR(sample_correlation(s.u, s.w), 0.0, 0.03);
  EXPECT_NEAR(sample_correlation(s.v, s.w), 0.0, 0.03);
}

// Exactness: sampled with a step equal to T_w (one step per correlation time), the lag-1
// correlation of w is still (1 − 1/2) e⁻¹ and its variance σ_w². 4·10⁵ samples.
TEST(DrydenTurbulence, ExactDiscretizationHoldsForCoarseSteps) {
  const DrydenParams p = test_params();
  const double T_w = p.length_m.z() / p.airspeed_mps;
  const Series s = simulate(p, 7, T_w, 400'000);
  EXPECT_NEAR(sample_variance(s.w) / std::pow(p.sigma_mps.z(), 2), 1.0, 0.02);
  EXPECT_NEAR(sample_autocorrelation(s.w, 1), rho_transverse(T_w, T_w), 0.01);
  EXPECT_NEAR(sample_autocorrelation(s.w, 2), rho_transverse(2.0 * T_w, T_w), 0.01);
}

TEST(DrydenTurbulence, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  const DrydenParams p = test_params();
  const Series a = simulate(p, 5, 0.001, 5000);
  const Series b = simulate(p, 5, 0.001, 5000);
  const Series c = simulate(p, 6, 0.001, 5000);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.w, b.w);
  EXPECT_NE(a.u, c.u);
  EXPECT_NE(a.w, c.w);
}

TEST(DrydenTurbulence, RejectsTimeGoingBack) {
  DrydenTurbulence turbulence(test_params(), Rng(1));
  turbulence.advance_to(1.0);
  turbulence.advance_to(1.0);
  EXPECT_THROW(turbulence.advance_to(0.999), std::invalid_argument);
}

// MIL-F-8785C low-altitude formulas, evaluated by hand (h in ft, 1 ft = 0.3048 m).
TEST(DrydenLowAltitude, MatchesTheSpecificationFormulas) {
  // h = 1000 ft: 0.177 + 0.823 = 1, so L_u = L_v = L_w = h and σ_u = σ_v = σ_w = 0.1 W₂₀.
  const DrydenParams top = dryden_low_altitude(304.8, 15.0, 20.0);
  EXPECT_NEAR(top.length_m.x(), 304.8, 1e-9);
  EXPECT_NEAR(top.length_m.y(), 304.8, 1e-9);
  EXPECT_NEAR(top.length_m.z(), 304.8, 1e-9);
  EXPECT_NEAR(top.sigma_mps.x(), 1.5, 1e-12);
  EXPECT_NEAR(top.sigma_mps.z(), 1.5, 1e-12);
  EXPECT_EQ(top.airspeed_mps, 20.0);
  // h = 100 ft: k = 0.2593, L_u = 100/k^1.2 ft = 153.9756 m, σ_u/σ_w = k^−0.4 = 1.715849.
  const DrydenParams mid = dryden_low_altitude(30.48, 10.0, 5.0);
  EXPECT_NEAR(mid.length_m.x(), 153.9756, 1e-3);
  EXPECT_NEAR(mid.length_m.z(), 30.48, 1e-9);
  EXPECT_NEAR(mid.sigma_mps.z(), 1.0, 1e-12);
  EXPECT_NEAR(mid.sigma_mps.y(), 1.715849, 1e-5);
  // Below 10 ft the 10-ft values are used: L_u = 23.0548 m, L_w = 3.048 m, σ_u/σ_w = 1.962978.
  const DrydenParams low = dryden_low_altitude(1.1, 5.0, 5.0);
  EXPECT_NEAR(low.length_m.x(), 23.0548, 1e-3);
  EXPECT_NEAR(low.length_m.z(), 3.048, 1e-9);
  EXPECT_NEAR(low.sigma_mps.x(), 0.5 * 1.962978, 1e-5);
  // The struct defaults are these values, rounded.
  const DrydenParams defaults;
  EXPECT_NEAR(defaults.length_m.x(), low.length_m.x(), 0.01);
  EXPECT_NEAR(defaults.sigma_mps.x(), low.sigma_mps.x(), 0.01);
  EXPECT_EQ(defaults.length_m.z(), low.length_m.z());
  EXPECT_THROW(dryden_low_altitude(305.0, 5.0, 5.0), std::invalid_argument);
}

TEST(DrydenParams, ValidateNamesTheField) {
  DrydenParams p;
  p.length_m.y() = 0.0;
  try {
    p.validate("wind.turbulence");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "wind.turbulence.length_m[1] = 0: expected a finite value > 0");
  }
}

}  // namespace
}  // namespace aerowrench::sim
