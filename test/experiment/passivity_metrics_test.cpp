// Tests of experiment/passivity_metrics: energies of rows with known powers against their
// integrals, the window, the worst interval and NaN handling.

#include "experiment/passivity_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aerowrench::experiment {
namespace {

constexpr double kT = 0.01;

// Rows at t_k = kT with port power sin(t) (both subsystems, half each), dissipation 0.5 W,
// wrench power sin(t), residual 0.1 t.
std::vector<runtime::LogRow> rows(int n) {
  std::vector<runtime::LogRow> out;
  for (int k = 0; k < n; ++k) {
    runtime::LogRow r;
    r.t_s = k * kT;
    r.passivity.port_power_translational_W = 0.5 * std::sin(r.t_s);
    r.passivity.port_power_rotational_W = 0.5 * std::sin(r.t_s);
    r.passivity.port_power_wrench_W = std::sin(r.t_s);
    r.passivity.dissipation_translational_W = 0.2;
    r.passivity.dissipation_rotational_W = 0.3;
    r.passivity_balance.residual_translational_W = k == 0 ? std::nan("") : 0.05 * r.t_s;
    r.passivity_balance.residual_rotational_W = k == 0 ? std::nan("") : 0.05 * r.t_s;
    out.push_back(r);
  }
  return out;
}

TEST(PassivityMetrics, EnergiesAreTheIntegralsOfThePowers) {
  // [0, 2π]: ∫ sin = 0, ∫ max(0, sin) = 2, ∫ 0.5 = π, ∫ 0.1 t over the intervals' ends.
  const int n = static_cast<int>(std::lround(2.0 * M_PI / kT)) + 1;
  const auto r = rows(n);
  const double t_end = (n - 1) * kT;
  const PassivityMetrics m = compute_passivity_metrics(r, 0.0, t_end, kT);
  EXPECT_EQ(m.intervals, n - 1);
  EXPECT_NEAR(m.port_energy_J, 1.0 - std::cos(t_end), 1e-4);  // trapezoid error ~ T²/12
  EXPECT_NEAR(m.wrench_energy_J, 2.0, 1e-3);
  EXPECT_NEAR(m.dissipated_energy_J, 0.5 * t_end, 1e-12);
  // Σ T·0.1 t_k, k = 1 … n − 1 = 0.1 T² n(n − 1)/2.
  EXPECT_NEAR(m.residual_energy_J, 0.1 * kT * kT * n * (n - 1) / 2.0, 1e-12);
  EXPECT_NEAR(m.residual_ratio, m.residual_energy_J / m.dissipated_energy_J, 1e-15);
  EXPECT_NEAR(m.residual_worst_W, 0.1 * t_end, 1e-12);
  EXPECT_NEAR(m.residual_worst_t_s, t_end, 1e-12);
  double squares = 0.0;
  for (int k = 1; k < n; ++k) squares += (0.1 * k * kT) * (0.1 * k * kT);
  EXPECT_NEAR(m.residual_rms_W, std::sqrt(squares / (n - 1)), 1e-12);
}

TEST(PassivityMetrics, OnlyIntervalsInsideTheWindowCount) {
  const auto r = rows(101);
  const PassivityMetrics m = compute_passivity_metrics(r, 0.5, 0.8, kT);
  EXPECT_EQ(m.intervals, 30);
  EXPECT_NEAR(m.dissipated_energy_J, 0.5 * 0.3, 1e-12);
  const PassivityMetrics none = compute_passivity_metrics(r, 2.0, 3.0, kT);
  EXPECT_EQ(none.intervals, 0);
  EXPECT_TRUE(std::isnan(none.port_energy_J));
  EXPECT_TRUE(std::isnan(none.residual_ratio));
}

TEST(PassivityMetrics, ANonFiniteResidualIsTheWorstAndMakesTheSumsNaN) {
  auto r = rows(50);
  r[20].passivity_balance.residual_rotational_W = std::nan("");
  const PassivityMetrics m = compute_passivity_metrics(r, 0.0, 1.0, kT);
  EXPECT_TRUE(std::isnan(m.residual_worst_W));
  EXPECT_NEAR(m.residual_worst_t_s, 20 * kT, 1e-12);
  EXPECT_TRUE(std::isnan(m.residual_energy_J));
  EXPECT_TRUE(std::isnan(m.residual_rms_W));
}

}  // namespace
}  // namespace aerowrench::experiment
