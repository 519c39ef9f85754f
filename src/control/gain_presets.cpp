#include "control/gain_presets.hpp"

#include "check/parameter_check.hpp"

namespace aerowrench::control {

AttitudeGains paper_attitude_gains() {
  AttitudeGains gains;
  gains.stiffness_Nm_per_rad = Vec3(625.0, 625.0, 225.0);  // K_o, Section 7.1
  gains.damping_Nms_per_rad = Vec3(50.0, 50.0, 30.0);      // D_o, Section 7.1
  gains.coupling_per_s = 100.0;                            // ν, Section 7.1
  return gains;
}

NormalizedAttitudeGains realizable_normalized_attitude_gains() { return {}; }

NormalizedAttitudeGains damped_normalized_attitude_gains() {
  NormalizedAttitudeGains gains;
  gains.stiffness_per_s2 = Vec3::Constant(84.0);  // a0 = 2·22 + 84 = 128 /s²
  gains.damping_per_s = Vec3::Constant(22.0);     // a1 = 2 + 22 = 24 /s
  gains.coupling_per_s = 2.0;
  return gains;
}

AttitudeGains attitude_gains_from_normalized(const NormalizedAttitudeGains& normalized,
                                             const Mat3& inertia_body_kgm2) {
  const Vec3 inertia = inertia_body_kgm2.diagonal();
  check::require_positive("inertia_body_kgm2 diagonal", inertia);
  AttitudeGains gains;
  gains.stiffness_Nm_per_rad = normalized.stiffness_per_s2.cwiseProduct(inertia);
  gains.damping_Nms_per_rad = normalized.damping_per_s.cwiseProduct(inertia);
  gains.coupling_per_s = normalized.coupling_per_s;
  return gains;
}

AttitudeGains realizable_attitude_gains(const Mat3& inertia_body_kgm2) {
  return attitude_gains_from_normalized(realizable_normalized_attitude_gains(), inertia_body_kgm2);
}

AttitudeGains damped_attitude_gains(const Mat3& inertia_body_kgm2) {
  return attitude_gains_from_normalized(damped_normalized_attitude_gains(), inertia_body_kgm2);
}

PositionGains paper_position_gains(double mass_kg) {
  check::require_positive("mass_kg", mass_kg);
  const double per_paper_mass = mass_kg / 1.2;  // Section 7.1: m = 1.2 kg
  PositionGains gains;
  gains.stiffness_N_per_m = Vec3(25.0, 25.0, 100.0) * per_paper_mass;  // K_p, Section 7.1
  gains.damping_Ns_per_m = Vec3(10.0, 10.0, 20.0) * per_paper_mass;    // D_p, Section 7.1
  return gains;
}

ControllerParams slowed_gains(const ControllerParams& params, double kappa) {
  check::require_in_open_range("time_scale", kappa, 0.0, 1.0 + 1e-12);
  ControllerParams slowed = params;
  const double kappa2 = kappa * kappa;
  slowed.position.stiffness_N_per_m *= kappa2;
  slowed.position.damping_Ns_per_m *= kappa;
  slowed.attitude.stiffness_Nm_per_rad *= kappa2;
  slowed.attitude.damping_Nms_per_rad *= kappa;
  slowed.attitude.coupling_per_s *= kappa;
  slowed.reference_filter.natural_frequency_radps *= kappa;
  return slowed;
}

GainFit fit_gains_to_loop(const GainCheckInput& input, double min_margin, double min_time_scale) {
  GainFit fit;
  GainCheckInput slowed = input;
  for (double kappa = 1.0; kappa >= min_time_scale; kappa *= 0.9) {
    slowed.controller = kappa == 1.0 ? input.controller : slowed_gains(input.controller, kappa);
    fit.time_scale = kappa;
    fit.controller = slowed.controller;
    fit.report = check_gain_stability(slowed);
    if (fit.report.stable && (kappa == 1.0 || fit.report.margin >= min_margin)) {
      fit.found = true;
      break;
    }
  }
  return fit;
}

}  // namespace aerowrench::control
