#pragma once
// Named attitude gain sets for (14)–(15).
//
// paper_attitude_gains(): Section 7.1 as printed, K_o = diag(625, 625, 225),
// D_o = diag(50, 50, 30), ν = 100, read as absolute gains (the units (15) gives them). With the
// Pelican's I_b they put a pole near 15 000 rad/s; no 100 Hz loop can realize that, and
// check_gain_stability() flags the set unstable at T = 10 ms with any lag or delay.
//
// realizable_attitude_gains(I_b): the default (docs/gains.md). Inertia-normalized, per axis,
//   roll, pitch:  ν = 2 /s,  D_o = 36 I /s,  K_o = 288 I /s²  →  ë + 38 ė + 360 e = 0 (poles −18,
//   −20) yaw:                     D_o = 22 I /s,  K_o =  84 I /s²  →  ë + 24 ė + 128 e = 0 (poles
//   −8, −16)
// At hover only the sums a1 = ν + D_o/I and a0 = (ν D_o + K_o)/I enter the linearization;
// a0 is the stiffness that sets the attitude error under an uncompensated moment (a pendulum
// hanging off the axis, case study B). They were chosen with check_gain_stability() (paper K_p,
// D_p; reference filter ω_n = 20 rad/s, ζ = 1; estimator ω_n = 7 rad/s, ζ = 1; T = 10 ms,
// τ_m ∈ {0, 12.5, 20, 25} ms, compensation on and off) as the stiffest roll/pitch set whose
// worst case without compute delay keeps every mode's damping ratio ≥ 0.3 and the margin
// 1 − ρ ≥ 0.03, and that stays stable (margin ≥ 0.02) with one period of delay, where its least
// damped mode rings (ζ ≈ 0.1). Yaw carries no such moment and keeps the damped set.
//
// damped_attitude_gains(I_b): ë + 24 ė + 128 e = 0 on every axis; ζ ≥ 0.3 also with one period
// of compute delay and 25 ms motor lag. Softer (2.8 times the attitude error under a constant
// moment); use it for delayed or slow-motor set-ups.
// The split (small ν, D_o ≫ ν) is what keeps K_o > 0 for real poles.

#include "control/controller_params.hpp"
#include "control/gain_stability.hpp"
#include "control/types.hpp"

namespace aerowrench::control {

// Attitude gains per unit inertia: K_o = diag(stiffness) I_b, D_o = diag(damping) I_b.
struct NormalizedAttitudeGains {
  Vec3 stiffness_per_s2 = Vec3(288.0, 288.0, 84.0);  // K_o,i / I_ii [1/s²]
  Vec3 damping_per_s = Vec3(36.0, 36.0, 22.0);       // D_o,i / I_ii [1/s]
  double coupling_per_s = 2.0;                       // ν [1/s]
};

// Section 7.1 as printed (absolute torques per rad, per rad/s).
AttitudeGains paper_attitude_gains();

// The realizable set above, per unit inertia.
NormalizedAttitudeGains realizable_normalized_attitude_gains();

// The damped set above, per unit inertia.
NormalizedAttitudeGains damped_normalized_attitude_gains();

// Scales normalized gains by the diagonal of I_b (products of inertia are ignored, as in the
// hover linearization of gain_stability.hpp). Throws check::ParameterError if a diagonal entry
// is not > 0.
AttitudeGains attitude_gains_from_normalized(const NormalizedAttitudeGains& normalized,
                                             const Mat3& inertia_body_kgm2);

// attitude_gains_from_normalized(realizable_normalized_attitude_gains(), I_b). For the Pelican
// (I_b = diag(3.4, 3.4, 4.7)·10⁻³ kg m²) these are the AttitudeGains defaults.
AttitudeGains realizable_attitude_gains(const Mat3& inertia_body_kgm2);

// attitude_gains_from_normalized(damped_normalized_attitude_gains(), I_b).
AttitudeGains damped_attitude_gains(const Mat3& inertia_body_kgm2);

// The paper's position gains (Section 7.1: K_p = diag(25, 25, 100) N/m, D_p = diag(10, 10, 20)
// N s/m for its m = 1.2 kg) per unit mass, for a vehicle of mass_kg: K_p·m/1.2, D_p·m/1.2, so
// that every vehicle gets the paper's closed-loop position dynamics (19). Exact for 1.2 kg.
PositionGains paper_position_gains(double mass_kg);

// The gain set with every rate slowed by κ ∈ (0, 1]: stiffnesses K_p, K_o ×κ², dampings D_p, D_o
// ×κ, ν ×κ and the reference filter's ω_n ×κ. Each continuous-time closed-loop pole moves to κ
// times itself (the loops' shape, ζ, is kept), trading bandwidth for what the control rate and
// the motors can realise.
ControllerParams slowed_gains(const ControllerParams& params, double kappa);

// κ = 1 when the gain check of `input` passes (stable) as it is; otherwise the fastest of
// κ = 0.9, 0.9², … down to min_time_scale for which the check with slowed_gains(input.controller,
// κ) is stable with a margin 1 − ρ >= min_margin (a set that had to be slowed gets a margin).
struct GainFit {
  bool found = false;           // some κ >= min_time_scale passed
  double time_scale = 1.0;      // κ (the last one tried when !found)
  ControllerParams controller;  // slowed_gains(input.controller, κ)
  GainCheckReport report;       // its check
};
GainFit fit_gains_to_loop(const GainCheckInput& input, double min_margin = 0.02,
                          double min_time_scale = 0.2);

}  // namespace aerowrench::control
