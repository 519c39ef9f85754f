#include "sim/aero/disturbance_wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/statistics.hpp"

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

TEST(Wind, MeanOnlyIsUniformAndConstant) {
  WindParams p;
  p.mean_velocity_W_mps = Vector3d(2.0, -1.0, 0.1);
  Wind wind(p, Rng(1));
  wind.advance_to(3.0);
  EXPECT_EQ(wind.air_velocity_W(Vector3d(0.0, 0.0, 1.0)), p.mean_velocity_W_mps);
  EXPECT_EQ(wind.air_velocity_W(Vector3d(10.0, -4.0, 2.0)), p.mean_velocity_W_mps);
}

TEST(Wind, TurbulenceAxesFollowTheHorizontalMeanWind) {
  WindParams p;
  p.mean_velocity_W_mps = Vector3d(3.0, 4.0, 0.5);
  p.turbulence_enabled = true;
  const Wind wind(p, Rng(1));
  const Eigen::Matrix3d& R = wind.turbulence_axes_W();
  EXPECT_LT((R.col(0) - Vector3d(0.6, 0.8, 0.0)).norm(), 1e-15);
  EXPECT_LT((R.col(1) - Vector3d(-0.8, 0.6, 0.0)).norm(), 1e-15);
  EXPECT_EQ(R.col(2), Vector3d::UnitZ());
  WindParams calm;
  calm.turbulence_enabled = true;
  EXPECT_EQ(Wind(calm, Rng(1)).turbulence_axes_W(), Eigen::Matrix3d::Identity());
}

// The world-frame turbulence, projected on the axes, has the Dryden σ_u, σ_v, σ_w around the
// mean. 10⁶ samples every 0.05 s, T ≤ 4.6 s: relative standard error of σ² ≤ 1.4%; tolerance 6%.
TEST(Wind, TurbulenceVariancesAlongTheAxes) {
  WindParams p;
  p.mean_velocity_W_mps = Vector3d(3.0, 4.0, 0.0);
  p.turbulence_enabled = true;
  p.turbulence = dryden_low_altitude(1.1, 5.0, 5.0);  // σ = (0.98, 0.98, 0.5)
  Wind wind(p, Rng(31));
  std::vector<double> u, v, w;
  for (int i = 1; i <= 1'000'000; ++i) {
    wind.advance_to(0.05 * i);
    const Vector3d d = wind.air_velocity_W(Vector3d::Zero()) - p.mean_velocity_W_mps;
    u.push_back(d.dot(Vector3d(0.6, 0.8, 0.0)));
    v.push_back(d.dot(Vector3d(-0.8, 0.6, 0.0)));
    w.push_back(d.z());
  }
  EXPECT_NEAR(test::sample_variance(u) / std::pow(p.turbulence.sigma_mps.x(), 2), 1.0, 0.06);
  EXPECT_NEAR(test::sample_variance(v) / std::pow(p.turbulence.sigma_mps.y(), 2), 1.0, 0.06);
  EXPECT_NEAR(test::sample_variance(w) / std::pow(p.turbulence.sigma_mps.z(), 2), 1.0, 0.06);
}

TEST(WindParams, ValidatesTurbulenceOnlyWhenEnabled) {
  WindParams p;
  p.turbulence.airspeed_mps = 0.0;
  EXPECT_NO_THROW(p.validate());
  p.turbulence_enabled = true;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "wind.turbulence.airspeed_mps = 0: expected a finite value > 0");
  }
}

}  // namespace
}  // namespace aerowrench::sim
