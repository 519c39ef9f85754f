#include "control/passivity_controller.hpp"

#include <algorithm>
#include <cmath>

#include "check/parameter_check.hpp"
#include "control/attitude_controller.hpp"
#include "control/position_controller.hpp"

namespace aerowrench::control {
namespace {

bool state_finite(const MeasuredState& s) {
  return s.p_I_m.allFinite() && s.p_dot_I_mps.allFinite() && s.eta_rad.allFinite() &&
         s.eta_dot_radps.allFinite();
}

bool reference_finite(const FlatReference& r) {
  return r.p_d_I_m.allFinite() && r.p_dot_d_I_mps.allFinite() && r.p_ddot_d_I_mps2.allFinite() &&
         std::isfinite(r.psi_d_rad) && std::isfinite(r.psi_dot_d_radps) &&
         std::isfinite(r.psi_ddot_d_radps2);
}

bool output_finite(const ControllerOutput& o) {
  return std::isfinite(o.thrust_N) && o.torque_B_Nm.allFinite() && o.eta_d_rad.allFinite() &&
         o.eta_dot_d_radps.allFinite() && o.eta_ddot_d_radps2.allFinite() &&
         o.eta_raw_d_rad.allFinite() && o.mu_I_mps2.allFinite() && o.mu_bar_I_mps2.allFinite() &&
         o.e_p_I_m.allFinite() && o.e_p_dot_I_mps.allFinite() && o.e_eta_rad.allFinite() &&
         o.e_eta_dot_radps.allFinite();
}

AttitudeReferenceFilter make_filter(const ControllerParams& params, double period_s) {
  params.validate();
  return AttitudeReferenceFilter(params.reference_filter, period_s);
}

}  // namespace

PassivityController::PassivityController(const VehicleParams& nominal,
                                         const ControllerParams& params, double period_s,
                                         CoriolisMatrixFn coriolis)
    : nominal_(nominal),
      params_(params),
      period_s_(period_s),
      coriolis_(coriolis),
      filter_(make_filter(params, period_s)) {
  nominal.validate();
  check::require_positive("controller.period_s", period_s);
  reset(MeasuredState{});
}

double PassivityController::safe_thrust_N() const {
  return std::clamp(nominal_.mass_kg * nominal_.gravity_mps2, params_.inversion.min_thrust_N,
                    params_.inversion.max_thrust_N);
}

void PassivityController::reset(const MeasuredState& state_in) {
  const MeasuredState state = state_finite(state_in) ? state_in : MeasuredState{};
  filter_.reset(state.eta_rad);
  last_reference_ = FlatReference{};
  last_reference_.p_d_I_m = state.p_I_m;
  last_reference_.psi_d_rad = filter_.eta_d_rad()(2);
  fallback_roll_rad_ = state.eta_rad(0);
  fallback_pitch_rad_ = state.eta_rad(1);
  last_output_ = ControllerOutput{};
  last_output_.thrust_N = safe_thrust_N();
  last_output_.eta_d_rad = filter_.eta_d_rad();
  last_output_.eta_raw_d_rad = filter_.eta_d_rad();
}

ControllerOutput PassivityController::safe_output(const ControllerFlags& flags) const {
  ControllerOutput out = last_output_;  // finite by construction
  out.thrust_N = safe_thrust_N();
  out.torque_B_Nm.setZero();
  out.compensated = false;
  out.flags = flags;
  out.flags.safe_command = true;
  return out;
}

ControllerOutput PassivityController::update(const ControllerInput& input) {
  ControllerFlags flags;
  if (!state_finite(input.state)) {
    flags.input_invalid = flags.state_invalid = true;
    return safe_output(flags);
  }
  const MeasuredState& x = input.state;
  FlatReference reference = input.reference;
  if (!reference_finite(reference)) {
    flags.input_invalid = flags.reference_invalid = true;
    reference = last_reference_;
  }
  bool compensate = params_.compensate_estimated_wrench;
  if (compensate && !input.wrench_estimate.allFinite()) {
    flags.input_invalid = flags.estimate_invalid = true;
    compensate = false;
  }
  const double m = nominal_.mass_kg;

  ControllerOutput out;
  out.compensated = compensate;
  out.e_p_I_m = x.p_I_m - reference.p_d_I_m;
  out.e_p_dot_I_mps = x.p_dot_I_mps - reference.p_dot_d_I_mps;
  out.mu_I_mps2 = virtual_acceleration(out.e_p_I_m, out.e_p_dot_I_mps, reference.p_ddot_d_I_mps2,
                                       params_.position, m);  // (19)
  out.mu_bar_I_mps2 = out.mu_I_mps2;
  if (compensate) {
    out.mu_bar_I_mps2 -= input.wrench_estimate.head<3>() / m;  // µ̄ = µ − f̂_u/m, (21)
  }

  const ThrustAttitude inversion =
      invert_thrust_attitude(out.mu_bar_I_mps2, reference.psi_d_rad, m, nominal_.gravity_mps2,
                             params_.inversion, fallback_roll_rad_, fallback_pitch_rad_);  // (21)
  flags.thrust_floored = inversion.floored;
  flags.tilt_limited = inversion.tilt_limited;
  flags.thrust_ceiling = inversion.ceiling_limited;
  flags.asin_clamped = inversion.asin_clamped;
  out.thrust_N = inversion.thrust_N;
  out.eta_raw_d_rad = Vec3(inversion.roll_rad, inversion.pitch_rad, reference.psi_d_rad);

  AttitudeReferenceFilter next_filter = filter_;
  const AttitudeReference attitude_reference =
      next_filter.update(out.eta_raw_d_rad, reference.psi_dot_d_radps, reference.psi_ddot_d_radps2);
  out.eta_d_rad = attitude_reference.eta_d_rad;
  out.eta_dot_d_radps = attitude_reference.eta_dot_d_radps;
  out.eta_ddot_d_radps2 = attitude_reference.eta_ddot_d_radps2;

  const Vec3 tau_hat_u = compensate ? Vec3(input.wrench_estimate.tail<3>()) : Vec3::Zero();
  const AttitudeControlResult attitude =
      attitude_control(x.eta_rad, x.eta_dot_radps, attitude_reference, tau_hat_u, params_.attitude,
                       nominal_.inertia_body_kgm2, coriolis_);  // (14)–(15)
  out.torque_B_Nm = attitude.torque_B_Nm;
  out.e_eta_rad = attitude.e_eta_rad;
  out.e_eta_dot_radps = attitude.e_eta_dot_radps;
  out.flags = flags;

  if (!output_finite(out)) {
    flags.output_invalid = true;
    return safe_output(flags);
  }
  filter_ = next_filter;
  if (!flags.reference_invalid) {
    last_reference_ = reference;
  }
  fallback_roll_rad_ = inversion.roll_rad;
  fallback_pitch_rad_ = inversion.pitch_rad;
  last_output_ = out;
  return out;
}

}  // namespace aerowrench::control
