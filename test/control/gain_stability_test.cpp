// Tests of control/gain_stability: the closed-loop eigenvalues against closed forms derived by
// hand (a double integrator with PD under a zero-order hold, with and without one period of
// delay), the stability boundary of that loop, known-unstable and known-stable gain sets, the
// monotonic loss of margin with delay and lag, and — the model itself — the linear loop against
// the real controller and estimator code flying a linear plant integrated independently (RK4).

#include "control/gain_stability.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "check/parameter_check.hpp"
#include "control/gain_presets.hpp"
#include "control/passivity_controller.hpp"
#include "control/wrench_estimator.hpp"

namespace aerowrench::control {
namespace {

using Complex = std::complex<double>;

std::vector<Complex> sorted(std::vector<Complex> v) {
  std::sort(v.begin(), v.end(), [](const Complex& a, const Complex& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return v;
}

std::vector<Complex> eigenvalues_of(const LoopStability& loop) {
  std::vector<Complex> z;
  for (const DiscreteMode& m : loop.modes) z.push_back(m.z);
  return sorted(z);
}

void expect_same_roots(const std::vector<Complex>& a, const std::vector<Complex>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(std::abs(a[i] - b[i]), tol) << "root " << i << ": " << a[i] << " vs " << b[i];
  }
}

// A loop without estimator whose roll axis is the PD double integrator
// I φ̈ = τ, τ = −I (a1 φ̇ + a0 φ) with a1 = ν + D/I, a0 = (ν D + K)/I (general values).
GainCheckInput pd_roll_loop(double a1, double a0, double nu, double period_s, int delay) {
  GainCheckInput in;
  in.vehicle.inertia_body_kgm2 = Vec3(4.1e-3, 3.7e-3, 5.3e-3).asDiagonal();
  const double inertia = in.vehicle.inertia_body_kgm2(0, 0);
  const double d = a1 - nu, k = a0 - nu * d;
  in.controller.attitude.coupling_per_s = nu;
  in.controller.attitude.damping_Nms_per_rad = Vec3::Constant(d * inertia);
  in.controller.attitude.stiffness_Nm_per_rad = Vec3::Constant(k * inertia);
  in.timing.control_period_s = period_s;
  in.timing.motor_time_constant_s = 0.0;
  in.timing.delay_periods = delay;
  in.include_estimator = false;
  return in;
}

// Roots of c0 + c1 z + … + cn zⁿ.
std::vector<Complex> polynomial_roots(const Eigen::VectorXd& coefficients_low_to_high) {
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coefficients_low_to_high);
  std::vector<Complex> roots;
  for (int i = 0; i < solver.roots().size(); ++i) roots.push_back(solver.roots()[i]);
  return sorted(roots);
}

// Derivation. ZOH of ẋ = [0 1; 0 0]x + [0; 1/I]τ over T: Φ = [1 T; 0 1], Γ = [T²/2; T]/I.
// With τ = −I[a0 a1]x: A = [1 − a0T²/2, T − a1T²/2; −a0T, 1 − a1T], so
//   det(zI − A) = z² − (2 − a1T − a0T²/2) z + (1 − a1T + a0T²/2).
TEST(GainStability, ZohDoubleIntegratorWithPdMatchesClosedForm) {
  const double a1 = 17.3, a0 = 93.1, T = 0.013;
  const LoopStability loop =
      check_gain_stability(pd_roll_loop(a1, a0, 1.7, T, 0)).loop(GainLoop::attitude_roll);
  Eigen::VectorXd c(3);
  c << 1.0 - a1 * T + a0 * T * T / 2.0, -(2.0 - a1 * T - a0 * T * T / 2.0), 1.0;
  expect_same_roots(eigenvalues_of(loop), polynomial_roots(c), 1e-9);
  // The same closed form by the quadratic formula (independent of the companion matrix).
  const Complex b = c(1), disc = std::sqrt(b * b - 4.0 * c(0));
  expect_same_roots(eigenvalues_of(loop), sorted({(-b + disc) / 2.0, (-b - disc) / 2.0}), 1e-9);
  EXPECT_TRUE(loop.stable);
}

// With one period of delay, x_{j+1} = Φx_j + Γτ_{j−1}: det = z det(zI − Φ) + K adj(zI − Φ)Γ
//   = z(z − 1)² + (a0T²/2)(z + 1) + a1T(z − 1)
//   = z³ − 2z² + (1 + a0T²/2 + a1T) z + (a0T²/2 − a1T).
TEST(GainStability, OnePeriodDelayMatchesClosedForm) {
  const double a1 = 11.9, a0 = 63.4, T = 0.011;
  const LoopStability loop =
      check_gain_stability(pd_roll_loop(a1, a0, 2.3, T, 1)).loop(GainLoop::attitude_roll);
  Eigen::VectorXd c(4);
  c << a0 * T * T / 2.0 - a1 * T, 1.0 + a0 * T * T / 2.0 + a1 * T, -2.0, 1.0;
  expect_same_roots(eigenvalues_of(loop), polynomial_roots(c), 1e-9);
}

// The altitude channel without estimator and lag is the same double integrator with
// a1 = D_p/m, a0 = K_p/m (m z̈ = −δu, δu = −m µ_3 = D_p ż + K_p z).
TEST(GainStability, AltitudeChannelIsThePositionPdUnderZoh) {
  GainCheckInput in;
  in.vehicle.mass_kg = 1.37;
  in.controller.position.stiffness_N_per_m.z() = 87.0;
  in.controller.position.damping_Ns_per_m.z() = 17.0;
  in.timing.control_period_s = 0.012;
  in.include_estimator = false;
  const double a1 = 17.0 / 1.37, a0 = 87.0 / 1.37, T = 0.012;
  Eigen::VectorXd c(3);
  c << 1.0 - a1 * T + a0 * T * T / 2.0, -(2.0 - a1 * T - a0 * T * T / 2.0), 1.0;
  expect_same_roots(eigenvalues_of(check_gain_stability(in).loop(GainLoop::z_thrust)),
                    polynomial_roots(c), 1e-9);
}

// Jury's conditions for the quadratic above: P(1) = a0T² > 0, P(−1) = 4 − 2a1T > 0 and
// |1 − a1T + a0T²/2| < 1. With a small a0 the boundary is a1 T = 2: the check must flip there.
TEST(GainStability, FlagsTheZohStabilityBoundary) {
  const double T = 0.013, a0 = 1.0, nu = 1e-3;
  const GainCheckReport below = check_gain_stability(pd_roll_loop(0.98 * 2.0 / T, a0, nu, T, 0));
  const GainCheckReport above = check_gain_stability(pd_roll_loop(1.02 * 2.0 / T, a0, nu, T, 0));
  EXPECT_TRUE(below.loop(GainLoop::attitude_roll).stable);
  EXPECT_FALSE(above.loop(GainLoop::attitude_roll).stable);
  // Beyond the boundary the escaping root is real and negative: an oscillation at T/2.
  const DiscreteMode& worst = above.loop(GainLoop::attitude_roll).worst;
  EXPECT_LT(worst.z.real(), -1.0);
  EXPECT_NEAR(worst.z.imag(), 0.0, 1e-12);
  EXPECT_FALSE(above.stable);  // the roll loop is part of the y–roll channel too
}

GainCheckInput with_timing(GainCheckInput in, double tau_m_s, int delay) {
  in.timing.control_period_s = 0.01;
  in.timing.motor_time_constant_s = tau_m_s;
  in.timing.delay_periods = delay;
  return in;
}

// docs/design.md "Paper pitfalls", item 3: the printed gains cannot be flown at 100 Hz, with or
// without lag and delay.
TEST(GainStability, PaperAttitudeGainsAreUnstableAt100Hz) {
  GainCheckInput in;
  in.controller.attitude = paper_attitude_gains();
  for (double tau_m : {0.0, 0.0125, 0.025}) {
    for (int delay : {0, 1}) {
      const GainCheckReport r = check_gain_stability(with_timing(in, tau_m, delay));
      EXPECT_FALSE(r.stable) << "tau_m " << tau_m << " delay " << delay;
      EXPECT_GT(r.spectral_radius, 3.0);
      EXPECT_FALSE(r.loop(GainLoop::attitude_pitch).stable);
      EXPECT_LT(r.min_damping_ratio, 0.0);
    }
  }
}

// The design rule of docs/gains.md at T = 10 ms, τ_m up to 25 ms (the RotorS Pelican's slower
// motor), with and without compensation: without compute delay, margin 1 − ρ ≥ 0.03 and every
// mode's damping ratio ≥ 0.3; with one period of delay, stable with margin ≥ 0.02. Returns the
// worst damping ratio seen at `delay`.
double check_design_rule(const AttitudeGains& attitude, int delay, double min_margin) {
  double worst_damping = 1.0;
  for (bool compensate : {true, false}) {
    for (double tau_m : {0.0, 0.0125, 0.02, 0.025}) {
      GainCheckInput in;
      in.controller.attitude = attitude;
      in.controller.compensate_estimated_wrench = compensate;
      const GainCheckReport r = check_gain_stability(with_timing(in, tau_m, delay));
      EXPECT_TRUE(r.stable);
      EXPECT_GT(r.margin, min_margin) << "tau_m " << tau_m << " delay " << delay;
      for (const LoopStability& loop : r.loops) {
        EXPECT_TRUE(loop.stable) << gain_loop_name(loop.loop);
      }
      worst_damping = std::min(worst_damping, r.min_damping_ratio);
    }
  }
  return worst_damping;
}

// The default: ζ_min ≈ 0.325 (margin ≈ 0.033) without delay; with one period of delay still
// stable (margin ≈ 0.029) but ringing (ζ_min ≈ 0.1, a roll–lag mode at τ_m = 25 ms).
TEST(GainStability, DefaultGainsMeetTheDesignRule) {
  const AttitudeGains defaults;
  EXPECT_GT(check_design_rule(defaults, 0, 0.03), 0.3);
  const double delayed = check_design_rule(defaults, 1, 0.02);
  EXPECT_GT(delayed, 0.05);
  EXPECT_LT(delayed, 0.3);  // why the damped preset exists
}

// The damped preset keeps ζ ≥ 0.3 with one period of delay too.
TEST(GainStability, DampedGainsKeepTheirDampingWithOnePeriodOfDelay) {
  const AttitudeGains damped = damped_attitude_gains(VehicleParams{}.inertia_body_kgm2);
  EXPECT_GT(check_design_rule(damped, 0, 0.03), 0.3);
  EXPECT_GT(check_design_rule(damped, 1, 0.03), 0.3);
}

// The default is the stiffest roll/pitch set within the rule at its damping sum: raising
// a0 = ν D_o/I + K_o/I from 360 to 400 /s² at a1 = 38 /s drops the worst damping ratio without
// delay below 0.3 (≈ 0.297).
TEST(GainStability, StifferAttitudeGainsBreakTheDesignRule) {
  AttitudeGains stiffer;
  const Vec3 inertia = VehicleParams{}.inertia_body_kgm2.diagonal();
  const double nu = stiffer.coupling_per_s, a1 = 38.0, a0 = 400.0;
  for (int i = 0; i < 2; ++i) {
    stiffer.damping_Nms_per_rad(i) = (a1 - nu) * inertia(i);
    stiffer.stiffness_Nm_per_rad(i) = (a0 - nu * (a1 - nu)) * inertia(i);
  }
  const double worst = check_design_rule(stiffer, 0, 0.03);
  EXPECT_LT(worst, 0.3);
  EXPECT_GT(worst, 0.25);
}

// Each added period of delay and each added millisecond of lag costs the inner loop margin.
TEST(GainStability, DelayAndLagReduceTheMargin) {
  GainCheckInput in;
  in.include_estimator = false;
  double previous = 1.0;
  for (int delay = 0; delay <= 4; ++delay) {
    const double margin =
        check_gain_stability(with_timing(in, 0.025, delay)).loop(GainLoop::attitude_pitch).margin;
    EXPECT_LT(margin, previous) << "delay " << delay;
    previous = margin;
  }
  EXPECT_LT(previous, 0.0);  // four periods of delay on top of the lag: unstable
  previous = 1.0;
  for (double tau_m : {0.0, 0.005, 0.01, 0.02, 0.04}) {
    const double margin =
        check_gain_stability(with_timing(in, tau_m, 1)).loop(GainLoop::attitude_pitch).margin;
    EXPECT_LT(margin, previous) << "tau_m " << tau_m;
    previous = margin;
  }
}

// At hover only ν + D_o/I and (ν D_o + K_o)/I enter: two splits with equal sums have equal
// closed-loop eigenvalues in every loop.
TEST(GainStability, OnlyTheSumsOfTheAttitudeGainsMatterAtHover) {
  GainCheckInput a = with_timing(GainCheckInput{}, 0.02, 1);
  GainCheckInput b = a;
  const Vec3 inertia = a.vehicle.inertia_body_kgm2.diagonal();
  const double a1 = 24.0, a0 = 80.0;
  for (auto [in, nu] : {std::pair{&a, 1.5}, std::pair{&b, 3.5}}) {
    in->controller.attitude.coupling_per_s = nu;
    in->controller.attitude.damping_Nms_per_rad = (a1 - nu) * inertia;
    in->controller.attitude.stiffness_Nm_per_rad = (a0 - nu * (a1 - nu)) * inertia;
  }
  const GainCheckReport ra = check_gain_stability(a), rb = check_gain_stability(b);
  for (int i = 0; i < kGainLoopCount; ++i) {
    expect_same_roots(eigenvalues_of(ra.loops[i]), eigenvalues_of(rb.loops[i]), 1e-9);
  }
}

TEST(GainStability, DiscreteModeIsTheContinuousEquivalent) {
  const double T = 0.01;
  const Complex s(-3.0, 4.0);
  const DiscreteMode m = discrete_mode(std::exp(s * T), T);
  EXPECT_NEAR(m.natural_frequency_radps, 5.0, 1e-12);
  EXPECT_NEAR(m.damping_ratio, 0.6, 1e-12);
  EXPECT_NEAR(m.magnitude, std::exp(-3.0 * T), 1e-15);
  const DiscreteMode growing = discrete_mode(std::exp(Complex(2.0, 1.0) * T), T);
  EXPECT_LT(growing.damping_ratio, 0.0);
  const DiscreteMode deadbeat = discrete_mode(0.0, T);
  EXPECT_TRUE(std::isinf(deadbeat.natural_frequency_radps));
  EXPECT_EQ(deadbeat.damping_ratio, 1.0);
}

TEST(GainStability, RejectsInvalidTimingNamingTheField) {
  GainCheckInput in;
  in.timing.delay_periods = -1;
  try {
    check_gain_stability(in);
    FAIL() << "negative delay accepted";
  } catch (const check::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("gain_check.timing.delay_periods"), std::string::npos);
  }
  in = GainCheckInput{};
  in.timing.control_period_s = 0.0;
  EXPECT_THROW(check_gain_stability(in), check::ParameterError);
  in = GainCheckInput{};
  in.timing.motor_time_constant_s = -0.01;
  EXPECT_THROW(check_gain_stability(in), check::ParameterError);
  in = GainCheckInput{};
  in.timing.measurement_latency_s = -0.001;
  try {
    check_gain_stability(in);
    FAIL() << "negative latency accepted";
  } catch (const check::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("gain_check.timing.measurement_latency_s"),
              std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// The linear model against the code that flies. A linear hover plant (the same equations as the
// header, with the rotor lag) is integrated by RK4 with 200 substeps per period; the real
// WrenchEstimator and PassivityController run on its samples, with the command delay and the
// estimator's "acting command" arranged as runtime/controller_stack.hpp does. Started from a
// small offset (linear regime), the plant states must follow A^j z_0 of closed_loop_matrix(),
// with z_0 = [plant offset; controller state of a reset at hover (zero); hover commands].

struct Command {
  double thrust_N;
  Vec3 torque_B_Nm;
};

// Plant state: [p (3), ṗ (3), η (3), η̇ (3), applied thrust deviation, applied torque (3)].
using PlantState = Eigen::Matrix<double, 16, 1>;

PlantState plant_derivative(const PlantState& x, const Command& c, const GainCheckInput& in) {
  const double m = in.vehicle.mass_kg, g = in.vehicle.gravity_mps2, hover = m * g;
  const double tau_m = in.timing.motor_time_constant_s;
  const Vec3 inertia = in.vehicle.inertia_body_kgm2.diagonal();
  PlantState dx = PlantState::Zero();
  const double du = tau_m > 0 ? x(12) : c.thrust_N - hover;
  const Vec3 tau = tau_m > 0 ? Vec3(x.segment<3>(13)) : c.torque_B_Nm;
  dx.segment<3>(0) = x.segment<3>(3);
  dx(3) = -g * x(7);  // ẍ = −g θ
  dx(4) = g * x(6);   // ÿ = g φ
  dx(5) = -du / m;    // z̈ = −δu/m
  dx.segment<3>(6) = x.segment<3>(9);
  dx.segment<3>(9) = tau.cwiseQuotient(inertia);
  if (tau_m > 0) {
    dx(12) = (c.thrust_N - hover - x(12)) / tau_m;
    dx.segment<3>(13) = (c.torque_B_Nm - x.segment<3>(13)) / tau_m;
  }
  return dx;
}

constexpr int kSubsteps = 200;

// Integrates one period; appends the state after each substep to `trace`.
PlantState integrate_period(PlantState x, const Command& c, const GainCheckInput& in,
                            std::vector<PlantState>& trace) {
  const double h = in.timing.control_period_s / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {
    const PlantState k1 = plant_derivative(x, c, in);
    const PlantState k2 = plant_derivative(x + 0.5 * h * k1, c, in);
    const PlantState k3 = plant_derivative(x + 0.5 * h * k2, c, in);
    const PlantState k4 = plant_derivative(x + h * k3, c, in);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    trace.push_back(x);
  }
  return x;
}

MeasuredState measured(const PlantState& x) {
  MeasuredState s;
  s.p_I_m = x.segment<3>(0);
  s.p_dot_I_mps = x.segment<3>(3);
  s.eta_rad = x.segment<3>(6);
  s.eta_dot_radps = x.segment<3>(9);
  return s;
}

EstimatorInput estimator_sample(const MeasuredState& s, const Command& c) {
  EstimatorInput e;
  e.eta_rad = s.eta_rad;
  e.eta_dot_radps = s.eta_dot_radps;
  e.p_dot_I_mps = s.p_dot_I_mps;
  e.thrust_cmd_N = c.thrust_N;
  e.torque_cmd_B_Nm = c.torque_B_Nm;
  return e;
}

// Flies `periods` control periods from x0; returns the plant state at each sample.
std::vector<PlantState> fly(const GainCheckInput& in, const PlantState& x0, int periods) {
  const double T = in.timing.control_period_s, hover = in.vehicle.mass_kg * in.vehicle.gravity_mps2;
  const int d = in.timing.delay_periods;
  WrenchEstimator estimator(in.vehicle, in.estimator, T);
  PassivityController controller(in.vehicle, in.controller, T);
  const Command hover_command{hover, Vec3::Zero()};
  // Reset at hover, as closed_loop_matrix() assumes (controller state zero), then displaced to
  // x0: the filter rests at η_d = 0 and the estimator's previous sample is hover, so the first
  // sample sees the offset as the linear model does.
  const MeasuredState at_hover;
  estimator.reset(estimator_sample(at_hover, hover_command));
  controller.reset(at_hover);
  std::vector<Command> issued;  // issued[j]: computed at t_j
  auto command_at = [&](int j) { return j < 0 ? hover_command : issued[j]; };
  std::vector<PlantState> samples{x0};
  // The state at every substep since t = 0; before it, hover (zero), as the model assumes.
  std::vector<PlantState> trace{x0};
  const double latency_substeps = in.timing.measurement_latency_s / T * kSubsteps;
  const int late_by = static_cast<int>(std::lround(latency_substeps));
  EXPECT_NEAR(late_by, latency_substeps, 1e-9) << "the latency must be a whole substep";
  PlantState x = x0;
  for (int j = 0; j < periods; ++j) {
    ControllerInput input;
    input.state = measured(x);
    // Position and velocity from t_j − D (the motion capture), the attitude current (the IMU).
    const int late = j * kSubsteps - late_by;
    const PlantState old = late >= 0 ? trace[late] : PlantState::Zero();
    input.state.p_I_m = old.segment<3>(0);
    input.state.p_dot_I_mps = old.segment<3>(3);
    if (in.include_estimator) {
      input.wrench_estimate =
          estimator.update(estimator_sample(input.state, command_at(j - 1 - d)));
    }
    const ControllerOutput out = controller.update(input);
    issued.push_back({out.thrust_N, out.torque_B_Nm});
    x = integrate_period(x, command_at(j - d), in, trace);
    samples.push_back(x);
  }
  return samples;
}

// Plant states of one loop inside the 16-state plant above.
std::vector<int> plant_indices(GainLoop loop, bool lag) {
  switch (loop) {
    case GainLoop::y_roll:
      return lag ? std::vector{1, 4, 6, 9, 13} : std::vector{1, 4, 6, 9};
    case GainLoop::x_pitch:
      return lag ? std::vector{0, 3, 7, 10, 14} : std::vector{0, 3, 7, 10};
    case GainLoop::z_thrust:
      return lag ? std::vector{2, 5, 12} : std::vector{2, 5};
    default:
      return lag ? std::vector{8, 11, 15} : std::vector{8, 11};
  }
}

void expect_linear_model_matches_flight(const GainCheckInput& in, GainLoop loop,
                                        const PlantState& x0, int periods) {
  const std::vector<PlantState> flown = fly(in, x0, periods);
  const Eigen::MatrixXd A = closed_loop_matrix(in, loop);
  const std::vector<int> idx = plant_indices(loop, in.timing.motor_time_constant_s > 0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(A.rows());
  for (std::size_t i = 0; i < idx.size(); ++i) z(static_cast<int>(i)) = x0(idx[i]);
  double scale = 0.0, worst = 0.0;
  for (int j = 0; j <= periods; ++j) {
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const double predicted = z(static_cast<int>(i)), actual = flown[j](idx[i]);
      scale = std::max(scale, std::abs(actual));
      worst = std::max(worst, std::abs(predicted - actual));
    }
    z = A * z;
  }
  // Linear regime (offset 1e-6): the controller's nonlinearity is of relative order 1e-6.
  EXPECT_LT(worst, 1e-4 * scale) << gain_loop_name(loop) << ": largest state " << scale;
  EXPECT_GT(scale, 0.0);
}

GainCheckInput flight_case(double tau_m_s, int delay) {
  GainCheckInput in;
  in.vehicle.mass_kg = 1.31;
  in.vehicle.inertia_body_kgm2 = Vec3(3.9e-3, 3.1e-3, 5.2e-3).asDiagonal();
  in.controller.position.stiffness_N_per_m = Vec3(21.0, 27.0, 93.0);
  in.controller.position.damping_Ns_per_m = Vec3(9.0, 11.0, 18.0);
  in.controller.attitude = realizable_attitude_gains(in.vehicle.inertia_body_kgm2);
  in.controller.reference_filter.natural_frequency_radps = 23.0;
  in.controller.reference_filter.damping_ratio = 0.9;
  in.estimator.natural_frequency_radps << 6.0, 7.0, 8.0, 9.0, 10.0, 11.0;
  in.estimator.damping_ratio << 1.0, 0.9, 1.1, 0.8, 1.2, 1.0;
  in.timing.control_period_s = 0.01;
  in.timing.motor_time_constant_s = tau_m_s;
  in.timing.delay_periods = delay;
  return in;
}

TEST(GainStability, LinearModelMatchesTheFlownControllerAndEstimator) {
  PlantState x0 = PlantState::Zero();
  x0.segment<3>(0) = Vec3(1.0e-6, -0.8e-6, 0.6e-6);  // position offset [m]
  x0.segment<3>(6) = Vec3(0.5e-6, -0.7e-6, 0.9e-6);  // attitude offset [rad]
  x0.segment<3>(9) = Vec3(-2.0e-6, 1.0e-6, 3.0e-6);  // rates [rad/s]
  for (auto [tau_m, delay] : {std::pair{0.0, 0}, std::pair{0.02, 1}, std::pair{0.015, 2}}) {
    for (bool compensate : {true, false}) {
      GainCheckInput in = flight_case(tau_m, delay);
      in.controller.compensate_estimated_wrench = compensate;
      SCOPED_TRACE(testing::Message()
                   << "tau_m " << tau_m << " delay " << delay << " compensate " << compensate);
      for (GainLoop loop :
           {GainLoop::y_roll, GainLoop::x_pitch, GainLoop::z_thrust, GainLoop::yaw}) {
        expect_linear_model_matches_flight(in, loop, x0, 150);
      }
    }
  }
}

// Motion-capture latency: a fraction of a period (5 ms), a whole one (10 ms) and more than two
// (23 ms), with and without compute delay, lag and compensation.
TEST(GainStability, LinearModelMatchesFlightWithMeasurementLatency) {
  PlantState x0 = PlantState::Zero();
  x0.segment<3>(0) = Vec3(1.0e-6, -0.8e-6, 0.6e-6);
  x0.segment<3>(3) = Vec3(-1.0e-6, 0.5e-6, 0.8e-6);
  x0.segment<3>(6) = Vec3(0.5e-6, -0.7e-6, 0.9e-6);
  for (auto [latency, delay] : {std::pair{0.005, 0}, std::pair{0.010, 1}, std::pair{0.023, 1}}) {
    for (bool compensate : {true, false}) {
      GainCheckInput in = flight_case(0.02, delay);
      in.timing.measurement_latency_s = latency;
      in.controller.compensate_estimated_wrench = compensate;
      SCOPED_TRACE(testing::Message()
                   << "latency " << latency << " delay " << delay << " compensate " << compensate);
      for (GainLoop loop : {GainLoop::y_roll, GainLoop::x_pitch, GainLoop::z_thrust}) {
        expect_linear_model_matches_flight(in, loop, x0, 150);
      }
    }
  }
}

// Latency costs margin: the x–pitch spectral radius grows with every 5 ms, and a latency the
// default tolerates with one period of compute delay (15 ms) leaves less margin than none.
TEST(GainStability, MeasurementLatencyReducesTheMargin) {
  double previous = -1.0;
  for (double latency : {0.0, 0.005, 0.010, 0.015, 0.020, 0.030}) {
    GainCheckInput in = flight_case(0.02, 1);
    in.timing.measurement_latency_s = latency;
    const double rho = check_gain_stability(in).loop(GainLoop::x_pitch).spectral_radius;
    EXPECT_GT(rho, previous) << "latency " << latency;
    previous = rho;
  }
}

TEST(GainStability, LinearModelMatchesFlightWithFilteredYaw) {
  GainCheckInput in = flight_case(0.01, 1);
  in.controller.reference_filter.yaw_from_planner = false;
  PlantState x0 = PlantState::Zero();
  x0(8) = 1.0e-6;
  x0(11) = -2.0e-6;
  expect_linear_model_matches_flight(in, GainLoop::yaw, x0, 150);
}

// And an unstable set: the flown loop grows as the model says (a few periods, still linear).
TEST(GainStability, LinearModelMatchesFlightOfAnUnstableSet) {
  GainCheckInput in = flight_case(0.025, 1);
  const Vec3 inertia = in.vehicle.inertia_body_kgm2.diagonal();
  in.controller.attitude.coupling_per_s = 100.0;  // the paper's set read as inertia-normalized
  in.controller.attitude.damping_Nms_per_rad = Vec3(50.0, 50.0, 30.0).cwiseProduct(inertia);
  in.controller.attitude.stiffness_Nm_per_rad = Vec3(625.0, 625.0, 225.0).cwiseProduct(inertia);
  const GainCheckReport r = check_gain_stability(in);
  ASSERT_FALSE(r.loop(GainLoop::x_pitch).stable);
  PlantState x0 = PlantState::Zero();
  x0(0) = 1.0e-9;
  expect_linear_model_matches_flight(in, GainLoop::x_pitch, x0, 40);
}

}  // namespace
}  // namespace aerowrench::control
