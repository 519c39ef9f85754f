#include "sim/aero/disturbance_aero.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>

#include "sim/aero/disturbance_fan_jet.hpp"
#include "sim/aero/disturbance_wind.hpp"

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

// Case study C (Section 7.2.3): the fan 1.1 m above the ground blowing along world +x; the
// vehicle hovering level at the fan's height with its nearest rotor disc 20 cm from the fan:
// COM 0.20 + 0.21 + 0.128 = 0.538 m downstream. Rotors at the hover speed of 1.2 kg with the
// paper's ρ_u = 1.8e-5 N s²: √(1.2·9.81/(4·1.8e-5)) = 404.4 rad/s.
constexpr double kSetUpDistance_m = 0.20 + 0.21 + 0.128;
const double kHover_radps = std::sqrt(1.2 * 9.81 / (4.0 * 1.8e-5));

AerodynamicDisturbance fan_scene(const FanJetParams& fan, std::uint64_t seed = 1) {
  CombinedAirFlow air;
  air.add(std::make_unique<FanJet>(fan, make_stream(seed, "fan")));
  return AerodynamicDisturbance(AeroDragParams{}, std::move(air));
}

VehicleState in_front_of_fan(const FanJetParams& fan, double height_m) {
  VehicleState s;
  s.p_W_m = Vector3d(fan.exit_centre_W_m.x() + kSetUpDistance_m, fan.exit_centre_W_m.y(), height_m);
  return s;
}

FanJetParams mean_fan() {
  FanJetParams p;
  p.turbulence_intensity = 0.0;
  return p;
}

TEST(AerodynamicDisturbance, PaperCaseCForceInFrontOfTheFanIsAbout0_8N) {
  const FanJetParams fan = mean_fan();
  AerodynamicDisturbance aero = fan_scene(fan);
  const std::array<double, 4> w = {kHover_radps, kHover_radps, kHover_radps, kHover_radps};
  const Wrench out = aero.wrench(31.0, in_front_of_fan(fan, 1.1), w);
  // The paper's estimate in front of the fan is "about 0.8 N along the x axis".
  EXPECT_NEAR(out.force_W_N.x(), 0.8, 0.05);
  EXPECT_NEAR(out.force_W_N.y(), 0.0, 1e-12);
  EXPECT_NEAR(out.force_W_N.z(), 0.0, 1e-12);
  // The hubs sit 5 cm above the COM: rotor drag along +x pitches about +y_W.
  EXPECT_GT(out.torque_W_Nm.y(), 0.0);
  EXPECT_NEAR(out.torque_W_Nm.y(), 0.05 * aero.last_rotor_drag().force_W_N.x(), 1e-12);
  std::printf("case C set-up: F = %.4f N (body %.4f N, rotors %.4f N), tau_y = %.4f N m\n",
              out.force_W_N.x(), aero.last_body_drag().force_W_N.x(),
              aero.last_rotor_drag().force_W_N.x(), out.torque_W_Nm.y());
}

// The same force assembled by hand from the jet formulas: rotors 1 and 3 lie on the axis and
// all their disc samples inside the core (r <= 0.103 m < r_c); body drag at the COM (in the core);
// rotors 2 and 4 at the jet's edge average the profile over their four disc samples.
TEST(AerodynamicDisturbance, PaperCaseCForceDecomposesAsExpected) {
  const FanJetParams fan = mean_fan();
  AerodynamicDisturbance aero = fan_scene(fan);
  const std::array<double, 4> w = {kHover_radps, kHover_radps, kHover_radps, kHover_radps};
  aero.wrench(0.0, in_front_of_fan(fan, 1.1), w);
  const double U = fan.exit_speed_mps;
  const double body = 0.5 * 1.204 * 0.02 * U * U;
  EXPECT_NEAR(aero.last_body_drag().force_W_N.x(), body, 1e-12);
  const double ring = 0.128 / std::sqrt(2.0);
  const double x = kSetUpDistance_m;
  const double lam = 8.06428e-5 * kHover_radps;
  // Rotor 2 (left, y = +0.21) samples: (x ± ring, 0.21), (x, 0.21 ± ring), all 5 cm up.
  const auto speed = [&](double xs, double ys) {
    return round_jet_mean_speed_mps(fan, xs, std::hypot(ys, 0.05));
  };
  const double side = (speed(x + ring, 0.21) + speed(x - ring, 0.21) + speed(x, 0.21 + ring) +
                       speed(x, 0.21 - ring)) /
                      4.0;
  EXPECT_GT(side, 0.3 * U);  // partly in the jet
  EXPECT_LT(side, 0.6 * U);
  EXPECT_NEAR(aero.last_rotor_drag().force_W_N.x(), lam * (2.0 * U + 2.0 * side), 1e-12);
}

// Passing above (1.8 m) and below (0.6 m) the jet, 0.7 m and 0.5 m off its axis, the vehicle is
// out of the flow; at 1.1 m it is in it. The rotor discs, which feel most of the force, sit
// 5 cm above the COM, so the out-of-flow band is symmetric about the hub plane, not the COM:
// the discs are more than 0.35 m off the jet axis for a COM below 0.70 m or above 1.40 m. There
// the farthest disc (rotor 1, 0.84 m downstream, shear-layer half-width S·x ≈ 0.08 m) is more
// than 2.8 half-widths outside the core: below 2·10⁻⁴ N.
TEST(AerodynamicDisturbance, VerticalPassesCrossTheJet) {
  const FanJetParams fan = mean_fan();
  AerodynamicDisturbance aero = fan_scene(fan);
  const std::array<double, 4> w = {kHover_radps, kHover_radps, kHover_radps, kHover_radps};
  double t = 0.0;
  double peak = 0.0;
  for (double z = 0.6; z <= 1.8 + 1e-9; z += 0.01) {
    t += 0.02;
    const double fx = aero.wrench(t, in_front_of_fan(fan, z), w).force_W_N.x();
    peak = std::max(peak, fx);
    if (z < 0.70 - 1e-9 || z > 1.40 + 1e-9) {
      EXPECT_LT(std::abs(fx), 1e-3) << "z = " << z;
    }
  }
  EXPECT_NEAR(peak, 0.8, 0.05);
}

// With turbulence (I = 0.1) the force fluctuates; its time average over 200 s stays within 3%
// of the mean-flow force plus the I² rise of the quadratic part.
TEST(AerodynamicDisturbance, TurbulentFanAveragesToTheMeanForce) {
  const FanJetParams turbulent;  // defaults: I = 0.1, τ = 0.05 s
  AerodynamicDisturbance mean_aero = fan_scene(mean_fan());
  AerodynamicDisturbance aero = fan_scene(turbulent, 9);
  const std::array<double, 4> w = {kHover_radps, kHover_radps, kHover_radps, kHover_radps};
  const VehicleState s = in_front_of_fan(turbulent, 1.1);
  const double mean_force = mean_aero.wrench(0.0, s, w).force_W_N.x();
  double sum = 0.0, sum2 = 0.0;
  constexpr int kSteps = 200'000;  // 1 ms steps
  for (int k = 1; k <= kSteps; ++k) {
    const double fx = aero.wrench(1e-3 * k, s, w).force_W_N.x();
    sum += fx;
    sum2 += fx * fx;
  }
  const double average = sum / kSteps;
  const double rms = std::sqrt(sum2 / kSteps - average * average);
  EXPECT_NEAR(average, mean_force, 0.03 * mean_force);
  // Axial fluctuations of ±10% in speed: ±(0.1 rotor part + 0.2 body part) ≈ 0.1 N rms.
  EXPECT_GT(rms, 0.05);
  EXPECT_LT(rms, 0.15);
}

TEST(AerodynamicDisturbance, StillAirDragOpposesTheVehicleMotion) {
  AerodynamicDisturbance aero(AeroDragParams{}, CombinedAirFlow{});
  VehicleState s;
  s.v_W_mps = Vector3d(0.0, 0.0, 0.5);  // climbing at 0.5 m/s (case C's vertical passes)
  const std::array<double, 4> w = {kHover_radps, kHover_radps, kHover_radps, kHover_radps};
  const Wrench out = aero.wrench(0.0, s, w);
  // Level rotors see only axial flow (no H-force); body drag ½ρ(C_dA)_z v² = 0.602·0.05·0.25.
  EXPECT_NEAR(out.force_W_N.z(), -0.5 * 1.204 * 0.05 * 0.25, 1e-12);
  EXPECT_NEAR(out.force_W_N.head<2>().norm(), 0.0, 1e-15);
}

TEST(AerodynamicDisturbance, WindAndFanSuperpose) {
  CombinedAirFlow air;
  WindParams wind;
  wind.mean_velocity_W_mps = Vector3d(0.0, 1.0, 0.0);
  air.add(std::make_unique<Wind>(wind, Rng(1)));
  air.add(std::make_unique<FanJet>(mean_fan(), Rng(2)));
  const Vector3d p = in_front_of_fan(mean_fan(), 1.1).p_W_m;
  EXPECT_LT((air.air_velocity_W(p) - Vector3d(5.2, 1.0, 0.0)).norm(), 1e-12);
  EXPECT_THROW(air.add(nullptr), std::invalid_argument);
}

TEST(AerodynamicDisturbance, SameSeedIsBitIdentical) {
  const FanJetParams fan;
  AerodynamicDisturbance a = fan_scene(fan, 5);
  AerodynamicDisturbance b = fan_scene(fan, 5);
  const std::array<double, 4> w = {400.0, 401.0, 402.0, 403.0};
  const VehicleState s = in_front_of_fan(fan, 1.1);
  for (int k = 0; k < 1000; ++k) {
    const Wrench wa = a.wrench(1e-3 * k, s, w);
    const Wrench wb = b.wrench(1e-3 * k, s, w);
    ASSERT_EQ(wa.force_W_N, wb.force_W_N);
    ASSERT_EQ(wa.torque_W_Nm, wb.torque_W_Nm);
  }
}

}  // namespace
}  // namespace aerowrench::sim
