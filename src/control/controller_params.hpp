#pragma once
// Parameters of the passivity-based controller, Section 5. Gains act in the paper's frames:
// position gains on e_p in Σi (z down), attitude gains on e_η = η_b − η_d.

#include <string_view>

#include "control/types.hpp"

namespace aerowrench::control {

// Outer loop (19): µ = p̈_d − (D_p ė_p + K_p e_p)/m. Paper values, Section 7.1.
struct PositionGains {
  Vec3 stiffness_N_per_m = Vec3(25.0, 25.0, 100.0);  // K_p
  Vec3 damping_Ns_per_m = Vec3(10.0, 10.0, 20.0);    // D_p
};

// Inner loop (14)–(15), absolute (not inertia-normalized) gains as (15) uses them.
// The defaults are the realizable set of gain_presets.hpp; the paper's printed set
// (K_o = diag(625, 625, 225), D_o = diag(50, 50, 30), ν = 100) is paper_attitude_gains().
struct AttitudeGains {
  // K_o = diag(288, 288, 84) I_b [1/s²], D_o = diag(36, 36, 22) I_b [1/s], ν = 2 /s for the
  // Pelican's I_b = diag(3.4, 3.4, 4.7)·10⁻³: realizable_attitude_gains(), derived with
  // check_gain_stability() (docs/gains.md).
  Vec3 stiffness_Nm_per_rad = Vec3(0.9792, 0.9792, 0.3948);  // K_o [N m/rad]
  Vec3 damping_Nms_per_rad = Vec3(0.1224, 0.1224, 0.1034);   // D_o [N m s/rad]
  double coupling_per_s = 2.0;                               // ν in (14) [1/s]
};

// Second-order low-pass filter on the attitude reference (Section 5, after (21)): gives η_d,
// η̇_d and η̈_d from the raw (φ_d, θ_d) of the inversion of (16) and ψ_d from the planner.
// Per axis: η̈_d = ω_n²(η_raw − η_d) − 2ζω_n η̇_d, discretized exactly with the raw input held
// over the control period (attitude_reference_filter.hpp).
struct AttitudeReferenceFilterParams {
  double natural_frequency_radps = 20.0;  // ω_n [rad/s] (docs/gains.md: 15, 25, 30 damp less)
  double damping_ratio = 1.0;             // ζ [-]
  // true: ψ_d, ψ̇_d, ψ̈_d are taken from the planner as they are (it is smooth and gives exact
  // derivatives without lag); false: ψ_d is filtered like φ_d, θ_d (its planner derivatives
  // unused).
  bool yaw_from_planner = true;
};

// Remark 3: guards for the inversion of (16).
struct InversionLimits {
  double min_thrust_N = 0.5;   // thrust floor [N]; below it φ_d, θ_d fall back (see below)
  double max_tilt_rad = 0.6;   // limit on the tilt of the desired thrust direction, in (0, π/2)
  double max_thrust_N = 50.0;  // ceiling on the commanded thrust [N], > min_thrust_N
  // Attitude used below the floor: false keeps the previous (φ_d, θ_d), true commands level.
  bool level_when_floored = false;
};

struct ControllerParams {
  PositionGains position;
  AttitudeGains attitude;
  AttitudeReferenceFilterParams reference_filter;
  InversionLimits inversion;
  bool compensate_estimated_wrench = true;  // Remark 4: false drops τ̂_u in (15) and f̂_u in (16)

  // Throws check::ParameterError naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "controller") const;
};

}  // namespace aerowrench::control
