// Tests of the rotor motor model: the exact first-order lag against its analytic step response,
// the mean of w² over a step against numerical quadrature, speed limits, spin signs and
// parameter validation.

#include "sim/actuators/rotor_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

namespace aerowrench::sim {
namespace {

RotorParams pelican_rotor(SpinDirection spin = SpinDirection::counter_clockwise) {
  RotorParams p;
  p.link = "rotor_1";
  p.spin = spin;
  p.min_speed_radps = 50.0;  // non-zero, so that clamping at w_min is visible
  return p;                  // the rest: paper ρ_u, c; RotorS 838 rad/s, 12.5 ms / 25 ms
}

std::string rejection_of(const RotorParams& params) {
  try {
    params.validate("rotors[2]");
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(Rotor, StartsAtRestAtMinimumSpeed) {
  const Rotor rotor(pelican_rotor());
  EXPECT_EQ(rotor.speed_radps(), 50.0);
  EXPECT_DOUBLE_EQ(rotor.thrust_N(), 1.8e-5 * 2500.0);
}

TEST(Rotor, SpinUpFollowsTheAnalyticStepResponse) {
  Rotor rotor(pelican_rotor());
  const double w0 = 50.0;
  const double wc = 612.5;
  const double dt = 1e-3;
  const double tau_up = 0.0125;
  for (int k = 1; k <= 100; ++k) {
    rotor.step(wc, dt);
    const double expected = wc + (w0 - wc) * std::exp(-k * dt / tau_up);
    ASSERT_NEAR(rotor.speed_radps(), expected, 1e-12 * wc) << "step " << k;
  }
  EXPECT_EQ(rotor.commanded_speed_radps(), wc);
}

TEST(Rotor, SpinDownUsesTheDownTimeConstant) {
  Rotor rotor(pelican_rotor());
  rotor.reset(700.0);
  const double wc = 300.0;
  const double dt = 2e-3;
  for (int k = 1; k <= 50; ++k) {
    rotor.step(wc, dt);
    const double expected = wc + (700.0 - wc) * std::exp(-k * dt / 0.025);
    ASSERT_NEAR(rotor.speed_radps(), expected, 1e-12 * 700.0) << "step " << k;
  }
}

// One rotor spun up, then down, then up again at a new step size: each leg follows its own time
// constant (the rotor keeps the lag factors of a step size between steps).
TEST(Rotor, UpDownAndUpAgainEachFollowTheirTimeConstant) {
  Rotor rotor(pelican_rotor());
  double w0 = 50.0;
  int k_total = 0;
  auto leg = [&](double wc, double tau, double dt, int steps) {
    for (int k = 1; k <= steps; ++k) {
      rotor.step(wc, dt);
      const double expected = wc + (w0 - wc) * std::exp(-k * dt / tau);
      ASSERT_NEAR(rotor.speed_radps(), expected, 1e-12 * 700.0) << "step " << k_total + k;
    }
    k_total += steps;
    w0 = rotor.speed_radps();
  };
  leg(700.0, 0.0125, 1e-3, 30);
  leg(300.0, 0.025, 1e-3, 30);
  leg(600.0, 0.0125, 2e-3, 30);
}

TEST(Rotor, ExactDiscretizationDoesNotDependOnTheStepSize) {
  Rotor coarse(pelican_rotor());
  Rotor fine(pelican_rotor());
  coarse.step(480.0, 5e-3);
  for (int k = 0; k < 50; ++k) fine.step(480.0, 1e-4);
  EXPECT_NEAR(coarse.speed_radps(), fine.speed_radps(), 1e-10);
}

// Mean of w(t)² over a step, by composite Simpson quadrature of the analytic lag solution.
double mean_square_by_quadrature(double w0, double wc, double tau, double dt) {
  const int n = 2000;  // even
  const double h = dt / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double w = wc + (w0 - wc) * std::exp(-i * h / tau);
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += weight * w * w;
  }
  return sum * h / 3.0 / dt;
}

TEST(Rotor, ThrustIsTheMeanOfTheSquaredSpeedOverTheStep) {
  for (const auto& [w0, wc, tau] :
       {std::tuple{50.0, 838.0, 0.0125}, {800.0, 120.0, 0.025}, {404.0, 404.0, 0.0125}}) {
    Rotor rotor(pelican_rotor());
    rotor.reset(w0);
    const double dt = 4e-3;
    rotor.step(wc, dt);
    const double expected = mean_square_by_quadrature(w0, wc, tau, dt);
    EXPECT_NEAR(rotor.mean_speed_squared(), expected, 1e-9 * expected) << w0 << " -> " << wc;
    EXPECT_NEAR(rotor.thrust_N(), 1.8e-5 * expected, 1e-9 * 1.8e-5 * expected);
    // w is monotone over the step, so the mean lies between the squared end speeds.
    const double w1 = rotor.speed_radps();
    EXPECT_LE(rotor.mean_speed_squared(), std::max(w0 * w0, w1 * w1) * (1.0 + 1e-12));
    EXPECT_GE(rotor.mean_speed_squared(), std::min(w0 * w0, w1 * w1) * (1.0 - 1e-12));
  }
}

TEST(Rotor, CommandsAreClampedToTheSpeedRange) {
  Rotor rotor(pelican_rotor());
  for (int k = 0; k < 2000; ++k) rotor.step(5000.0, 1e-3);
  EXPECT_NEAR(rotor.speed_radps(), 838.0, 1e-9);
  EXPECT_LE(rotor.speed_radps(), 838.0);
  EXPECT_EQ(rotor.clamped_command_radps(), 838.0);
  EXPECT_EQ(rotor.commanded_speed_radps(), 5000.0);
  // No wind-up: a command just below the maximum starts decreasing the speed at once.
  rotor.step(700.0, 1e-3);
  EXPECT_LT(rotor.speed_radps(), 838.0 - 1.0);

  for (int k = 0; k < 2000; ++k) rotor.step(-100.0, 1e-3);
  EXPECT_NEAR(rotor.speed_radps(), 50.0, 1e-9);
  EXPECT_GE(rotor.speed_radps(), 50.0);
}

TEST(Rotor, SpeedStaysInRangeForRandomCommands) {
  Rotor rotor(pelican_rotor());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> command(-500.0, 1500.0);
  for (int k = 0; k < 5000; ++k) {
    rotor.step(command(rng), 1e-3);
    ASSERT_GE(rotor.speed_radps(), 50.0);
    ASSERT_LE(rotor.speed_radps(), 838.0);
    ASSERT_GE(rotor.mean_speed_squared(), 2500.0 * (1.0 - 1e-12));
    ASSERT_LE(rotor.mean_speed_squared(), 838.0 * 838.0 * (1.0 + 1e-12));
  }
}

TEST(Rotor, NonFiniteCommandMeansMinimumSpeed) {
  Rotor rotor(pelican_rotor());
  rotor.reset(600.0);
  for (int k = 0; k < 1000; ++k) rotor.step(std::numeric_limits<double>::quiet_NaN(), 1e-3);
  EXPECT_NEAR(rotor.speed_radps(), 50.0, 1e-9);
}

TEST(Rotor, ReactionTorqueOpposesTheSpin) {
  // A counter-clockwise propeller (angular velocity along +z) pushes the body clockwise (−z).
  Rotor ccw(pelican_rotor(SpinDirection::counter_clockwise));
  Rotor cw(pelican_rotor(SpinDirection::clockwise));
  ccw.reset(400.0);
  cw.reset(400.0);
  EXPECT_DOUBLE_EQ(ccw.reaction_torque_Nm(), -8.0e-7 * 160000.0);
  EXPECT_DOUBLE_EQ(cw.reaction_torque_Nm(), 8.0e-7 * 160000.0);
  EXPECT_EQ(spin_sign(SpinDirection::counter_clockwise), 1.0);
  EXPECT_EQ(to_string(SpinDirection::clockwise), "cw");
}

TEST(Rotor, HoverSpeedAtThePapersThrustConstant) {
  // At the paper's ρ_u = 1.8e-5 N s², hover of 1.2 kg needs √(1.2·9.81/(4·1.8e-5)) = 404 rad/s.
  Rotor rotor(pelican_rotor());
  const double hover = std::sqrt(1.2 * 9.81 / (4.0 * 1.8e-5));
  for (int k = 0; k < 1000; ++k) rotor.step(hover, 1e-3);
  EXPECT_NEAR(rotor.speed_radps(), 404.3, 0.1);
  EXPECT_NEAR(4.0 * rotor.thrust_N(), 1.2 * 9.81, 1e-9);
}

TEST(Rotor, RejectsANonPositiveStep) {
  Rotor rotor(pelican_rotor());
  EXPECT_THROW(rotor.step(300.0, 0.0), std::invalid_argument);
  EXPECT_THROW(rotor.step(300.0, -1e-3), std::invalid_argument);
}

TEST(RotorParams, DefaultsAreThePapersAndRotorS) {
  const RotorParams p;
  EXPECT_EQ(p.thrust_coeff_Ns2, 1.8e-5);
  EXPECT_EQ(p.drag_coeff_Nms2, 8.0e-7);
  EXPECT_EQ(p.max_speed_radps, 838.0);
  EXPECT_EQ(p.time_constant_up_s, 0.0125);
  EXPECT_EQ(p.time_constant_down_s, 0.025);
}

TEST(RotorParams, RejectionsNameFieldAndValue) {
  RotorParams p = pelican_rotor();
  EXPECT_EQ(rejection_of(p), "");

  p.max_speed_radps = 40.0;  // below w_min = 50
  EXPECT_NE(rejection_of(p).find("rotors[2].max_speed_radps = 40"), std::string::npos)
      << rejection_of(p);

  p = pelican_rotor();
  p.time_constant_down_s = -0.1;
  EXPECT_NE(rejection_of(p).find("rotors[2].time_constant_down_s = -0.1"), std::string::npos);

  p = pelican_rotor();
  p.thrust_coeff_Ns2 = 0.0;
  EXPECT_NE(rejection_of(p).find("rotors[2].thrust_coeff_Ns2 = 0"), std::string::npos);

  p = pelican_rotor();
  p.link.clear();
  EXPECT_NE(rejection_of(p).find("rotors[2].link"), std::string::npos);

  p = pelican_rotor();
  p.min_speed_radps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection_of(p).find("rotors[2].min_speed_radps"), std::string::npos);
}

}  // namespace
}  // namespace aerowrench::sim
