#pragma once
// Discrete-time stability of a gain set at hover, as it is flown: a controller sampled every T
// with a zero-order hold, a first-order lag τ_m on each rotor's thrust and a delay of k control
// periods between sampling and applying the command (docs/design.md "Paper pitfalls", item 3).
//
// The model. The nominal vehicle (4) is linearized about hover at ψ = 0 (η = 0, u = m g), where
// Q = I, M = I_b, C η̇_r is of second order and the axes decouple into four channels:
//   y–roll:   ÿ = +g φ,   I_xx φ̈ = τ_φ           x–pitch:  ẍ = −g θ,   I_yy θ̈ = τ_θ
//   z:        z̈ = −δu/m                          yaw:      I_zz ψ̈ = τ_ψ
// (z down, (4a) with R(η) i3 ≈ [θ, −φ, 1]ᵀ). The diagonal of I_b is used; products of inertia
// are ignored. Each applied input (τ_φ, τ_θ, τ_ψ, δu) follows its command through the rotor lag
// ẋ = (c − x)/τ_m (a lag on each rotor's thrust is the same lag on (u, τ_b), since (3) is linear
// in w_i²; τ_m = 0: no lag). The continuous plant is discretized exactly for the held input
// ([Φ Γ; 0 I] = exp([A B; 0 0] T)). The controller is the discrete one that flies, linearized:
//  - the estimator (12), if included, exactly as wrench_estimator.hpp discretizes it, updated
//    first with the sample at t_j and the command that acted over (t_{j−1}, t_j] — the one
//    computed at t_{j−1−k}, as runtime/controller_stack.hpp feeds it: per component
//    w̄ = (Δq − J)/T, [e; r] ← Φ[e; r] + Γ w̄, with q = m ṗ and J = ∫(−u R i3 + m g) dt ≈
//    m g [±(T/2)(θ_{j−1} + θ_j) + (T²/12)(θ̇_{j−1} − θ̇_j)] (x: −, y: + with φ), −T δu (z),
//    for the moments q = I_b η̇ and J = T τ_b;
//  - (19) µ = −(D_p ė_p + K_p e_p)/m, µ̄ = µ − f̂_u/m (compensation on);
//  - (16) inverted about hover: φ_d = µ̄_2/g, θ_d = −µ̄_1/g, δu = −m µ̄_3;
//  - the reference filter exactly as attitude_reference_filter.hpp: η_d = x_j, η̇_d = ẋ_j,
//    η̈_d = ω_n²(r_j − x_j) − 2ζω_n ẋ_j, then x advances with the held input r_j (ψ_d from the
//    planner is constant here, so the yaw filter, if used, only adds its own stable modes);
//  - (14)–(15) τ_b = I_b(η̈_d − ν ė_η) − D_o(ė_η + ν e_η) − K_o e_η − τ̂_u.
// With the delay line c_{j−1}, …, c_{j−k} the closed loop is z_{j+1} = A z_j, and the channel
// is (asymptotically) stable iff the spectral radius ρ(A) < 1. A measurement latency D of the
// position and velocity (the motion capture's; the estimator's momentum q = m ṗ is then late
// too) is exact for the linear plant: the sample is the state at t_j − D, reached from the
// last whole period before it with the input held then (gain_stability.cpp,
// assemble_closed_loop).
//
// The attitude loops alone (roll, pitch, yaw) are the inner loop with η_d ≡ 0 (no position loop,
// no filter) plus, if included, the moment estimator. The flown verdict is the
// one of the four full channels.
//
// Only a1 = ν + D_o/I and a0 = (ν D_o + K_o)/I enter these linear loops (the split between ν,
// D_o and K_o matters away from hover, for the passivity of (20b)); gain_presets.hpp derives the
// default set with this check.

#include <array>
#include <complex>
#include <string_view>
#include <vector>

#include "control/controller_params.hpp"
#include "control/types.hpp"
#include "control/vehicle_params.hpp"
#include "control/wrench_estimator.hpp"

namespace aerowrench::control {

// Sampling, actuator lag and latency of the loop that flies.
struct LoopTiming {
  double control_period_s = 0.01;      // T [s], > 0
  double motor_time_constant_s = 0.0;  // τ_m [s], >= 0 (0: the rotors follow at once)
  int delay_periods = 0;               // k >= 0: the command from t_j is applied over
                                       // [t_{j+k}, t_{j+k+1})
  // D [s], 0 <= D <= 100 T: the position and velocity sampled at t_j are those of t_j − D (the
  // motion capture's); the attitude and its rate are current (the IMU's).
  double measurement_latency_s = 0.0;

  // Throws check::ParameterError naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "timing") const;
};

struct GainCheckInput {
  VehicleParams vehicle;        // the nominal vehicle (plant and controller model)
  ControllerParams controller;  // gains; compensate_estimated_wrench selects compensation
  LoopTiming timing;
  bool include_estimator = true;  // the estimator (12) is part of the loop
  EstimatorParams estimator;      // its bandwidth, (11)

  void validate(std::string_view prefix = "gain_check") const;
};

// One eigenvalue z of a closed-loop transition matrix and its continuous equivalent
// s = ln(z)/T (principal branch).
struct DiscreteMode {
  std::complex<double> z;
  double magnitude = 0.0;                // |z|
  double natural_frequency_radps = 0.0;  // |s| [rad/s] (+∞ for z = 0)
  double damping_ratio = 1.0;            // −Re(s)/|s| (1 for z = 0; < 0: growing)
};

// Builds the mode of eigenvalue z for the period T [s].
DiscreteMode discrete_mode(std::complex<double> z, double period_s);

enum class GainLoop {
  attitude_roll,   // inner loop alone, φ
  attitude_pitch,  // inner loop alone, θ
  attitude_yaw,    // inner loop alone, ψ
  y_roll,          // full channel: y position through φ
  x_pitch,         // full channel: x position through θ
  z_thrust,        // full channel: altitude through u
  yaw,             // full channel: ψ (equal to attitude_yaw unless the yaw filter is used)
};
inline constexpr int kGainLoopCount = 7;
std::string_view gain_loop_name(GainLoop loop);

struct LoopStability {
  GainLoop loop = GainLoop::attitude_roll;
  bool stable = false;              // ρ < 1
  double spectral_radius = 0.0;     // ρ = max |z|
  double margin = 0.0;              // 1 − ρ
  DiscreteMode worst;               // the mode with the largest |z|
  DiscreteMode least_damped;        // the smallest damping ratio among modes with z ≠ 0
  std::vector<DiscreteMode> modes;  // all eigenvalues (including the delay line's)
};

struct GainCheckReport {
  bool stable = false;                      // every full channel is stable: the gain set may fly
  double spectral_radius = 0.0;             // max ρ over the full channels
  double margin = 0.0;                      // 1 − spectral_radius
  GainLoop worst_loop = GainLoop::x_pitch;  // full channel holding that ρ
  DiscreteMode worst;                       // its worst mode
  double min_damping_ratio = 1.0;           // smallest damping over the full channels' modes
  GainLoop least_damped_loop = GainLoop::x_pitch;
  std::array<LoopStability, kGainLoopCount> loops;  // indexed by GainLoop

  const LoopStability& loop(GainLoop which) const { return loops[static_cast<int>(which)]; }
};

// Validates the input (check::ParameterError) and evaluates every loop.
GainCheckReport check_gain_stability(const GainCheckInput& input);

// The closed-loop transition matrix of one loop, for tests. Its state starts with the plant:
// attitude loops and yaw [angle, rate], y–roll [y, ẏ, φ, φ̇], x–pitch [x, ẋ, θ, θ̇], z–thrust
// [z, ż], each followed by the applied input if τ_m > 0; then the controller's state (zero at a
// reset at hover) and the delay line (zero: hover commands).
Eigen::MatrixXd closed_loop_matrix(const GainCheckInput& input, GainLoop loop);

}  // namespace aerowrench::control
