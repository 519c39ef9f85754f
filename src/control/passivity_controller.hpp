#pragma once
// The passivity-based controller of Section 5 (Fig. 2), composed from its parts:
//   µ = p̈_d − (D_p ė_p + K_p e_p)/m                        (19)  position_controller.hpp
//   µ̄ = µ − f̂_u/m;  (u, φ_d, θ_d) from (16)                (21)  thrust_attitude_inversion.hpp
//   (φ_d, θ_d, ψ_d) → η_d, η̇_d, η̈_d (second-order filter)        attitude_reference_filter.hpp
//   τ_b = Q^{−T}(M η̈_r + C η̇_r − τ̂_u − D_o v_η − K_o e_η)  (14)–(15) attitude_controller.hpp
// Compensation off (Remark 4) drops τ̂_u from (15) and uses µ̄ = µ.
// Frames: the paper's (Σi z down, g = [0 0 g]ᵀ; body z down, thrust along −z_b).
//
// Invalid input. update() never returns a non-finite number and never lets one into its state:
//  - state (p, ṗ, η, η̇) not finite: no control is possible; the safe command is hover thrust
//    m·g (clamped to the inversion's thrust limits) and zero torque; the filter is not advanced.
//  - reference not finite: the last valid reference (after reset: hold the reset position and
//    yaw) is used for this period.
//  - wrench estimate r not finite: this period runs without compensation.
//  - any computed command not finite (e.g. θ at ±π/2): the safe command; state not advanced.
// Each case sets its flag (and input_invalid for the first three).
// update() allocates nothing.

#include "control/attitude_reference_filter.hpp"
#include "control/controller_params.hpp"
#include "control/nominal_model.hpp"
#include "control/thrust_attitude_inversion.hpp"
#include "control/types.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {

// Measured vehicle state, paper frames.
struct MeasuredState {
  Vec3 p_I_m = Vec3::Zero();          // p_b, Σi [m]
  Vec3 p_dot_I_mps = Vec3::Zero();    // ṗ_b, Σi [m/s]
  Vec3 eta_rad = Vec3::Zero();        // η_b = [φ θ ψ] [rad]
  Vec3 eta_dot_radps = Vec3::Zero();  // η̇_b [rad/s]
};

// Planner output (flat outputs p_b, ψ and their derivatives), Σi.
struct FlatReference {
  Vec3 p_d_I_m = Vec3::Zero();          // p_d [m]
  Vec3 p_dot_d_I_mps = Vec3::Zero();    // ṗ_d [m/s]
  Vec3 p_ddot_d_I_mps2 = Vec3::Zero();  // p̈_d [m/s²]
  double psi_d_rad = 0.0;               // ψ_d [rad]
  double psi_dot_d_radps = 0.0;         // ψ̇_d [rad/s]
  double psi_ddot_d_radps2 = 0.0;       // ψ̈_d [rad/s²]
};

struct ControllerInput {
  MeasuredState state;
  FlatReference reference;
  // r of (12): [f̂_u in Σi [N]; τ̂_u in Euler coordinates [N m]].
  Vec6 wrench_estimate = Vec6::Zero();
};

struct ControllerFlags {
  bool input_invalid = false;      // any input not finite (one of the three below)
  bool state_invalid = false;      // measured state not finite: safe command
  bool reference_invalid = false;  // reference not finite: last valid reference used
  bool estimate_invalid = false;   // r not finite: ran without compensation
  bool output_invalid = false;     // computed command not finite: safe command
  bool thrust_floored = false;     // inversion: thrust floor (Remark 3)
  bool tilt_limited = false;       // inversion: tilt limit
  bool thrust_ceiling = false;     // inversion: thrust ceiling
  bool asin_clamped = false;       // inversion: asin argument clamped
  bool safe_command = false;       // the command is the safe command, not the control law
};

struct ControllerOutput {
  double thrust_N = 0.0;                  // commanded u, (21a) with the Remark 3 guards
  Vec3 torque_B_Nm = Vec3::Zero();        // commanded τ_b, (15)
  Vec3 eta_d_rad = Vec3::Zero();          // filtered η_d
  Vec3 eta_dot_d_radps = Vec3::Zero();    // filtered η̇_d
  Vec3 eta_ddot_d_radps2 = Vec3::Zero();  // filtered η̈_d
  Vec3 eta_raw_d_rad = Vec3::Zero();      // (φ_d, θ_d, ψ_d) from the inversion, unfiltered
  Vec3 mu_I_mps2 = Vec3::Zero();          // µ, (19)
  Vec3 mu_bar_I_mps2 = Vec3::Zero();      // µ̄ = µ − f̂_u/m (= µ without compensation)
  Vec3 e_p_I_m = Vec3::Zero();            // e_p = p_b − p_d
  Vec3 e_p_dot_I_mps = Vec3::Zero();      // ė_p
  Vec3 e_eta_rad = Vec3::Zero();          // e_η = η_b − η_d (e_ψ wrapped)
  Vec3 e_eta_dot_radps = Vec3::Zero();    // ė_η
  bool compensated = false;               // r was used this period
  ControllerFlags flags;
};

class PassivityController {
 public:
  // Validates nominal, params and period_s (> 0, finite); throws check::ParameterError.
  // Starts as after reset(MeasuredState{}). coriolis: the C of (15) (attitude_controller.hpp).
  PassivityController(const VehicleParams& nominal, const ControllerParams& params, double period_s,
                      CoriolisMatrixFn coriolis = &euler_coriolis_matrix);

  // Filter at rest at state.eta (φ, θ, ψ); fallback roll/pitch = state's; last valid reference =
  // hold state's position and yaw. A non-finite state resets to the zero state.
  void reset(const MeasuredState& state);

  // One control period.
  ControllerOutput update(const ControllerInput& input);

  // Turn the compensation of Remark 4 on or off between periods.
  void set_compensation(bool enabled) { params_.compensate_estimated_wrench = enabled; }

  const VehicleParams& nominal() const { return nominal_; }
  const ControllerParams& params() const { return params_; }
  double period_s() const { return period_s_; }
  // The safe thrust: m·g clamped into [min_thrust_N, max_thrust_N].
  double safe_thrust_N() const;

 private:
  ControllerOutput safe_output(const ControllerFlags& flags) const;

  VehicleParams nominal_;
  ControllerParams params_;
  double period_s_;
  CoriolisMatrixFn coriolis_;
  AttitudeReferenceFilter filter_;
  FlatReference last_reference_;
  double fallback_roll_rad_ = 0.0;
  double fallback_pitch_rad_ = 0.0;
  ControllerOutput last_output_;
};

}  // namespace aerowrench::control
