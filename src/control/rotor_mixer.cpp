#include "control/rotor_mixer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::control {

void RotorLimits::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_in_closed_range(p + ".min_speed_radps", min_speed_radps, 0.0,
                                 std::numeric_limits<double>::max());
  check::require_in_open_range(p + ".max_speed_radps", max_speed_radps, min_speed_radps,
                               std::numeric_limits<double>::infinity());
}

RotorMixer::RotorMixer(const VehicleParams& vehicle, const RotorLimits& limits,
                       MixerPriority priority)
    : arm_length_m_(vehicle.arm_length_m),
      thrust_coeff_Ns2_(vehicle.thrust_coeff_Ns2),
      drag_coeff_Nms2_(vehicle.drag_coeff_Nms2),
      limits_(limits),
      priority_(priority) {
  vehicle.validate();
  limits.validate();
}

Vec4 wrench_from_rotor_speeds(const Vec4& rotor_speeds_radps, const VehicleParams& vehicle) {
  const Vec4 s = rotor_speeds_radps.cwiseProduct(rotor_speeds_radps);
  const double rho = vehicle.thrust_coeff_Ns2, l = vehicle.arm_length_m,
               c = vehicle.drag_coeff_Nms2;
  return Vec4(rho * (s(0) + s(1) + s(2) + s(3)),  // (3a)
              l * rho * (s(1) - s(3)),            // (3b)
              l * rho * (s(2) - s(0)),            // (3c)
              c * (s(0) - s(1) + s(2) - s(3)));   // (3d)
}

Vec4 RotorMixer::wrench_from_speeds(const Vec4& rotor_speeds_radps) const {
  VehicleParams constants;
  constants.arm_length_m = arm_length_m_;
  constants.thrust_coeff_Ns2 = thrust_coeff_Ns2_;
  constants.drag_coeff_Nms2 = drag_coeff_Nms2_;
  return wrench_from_rotor_speeds(rotor_speeds_radps, constants);
}

MixerOutput RotorMixer::mix(double thrust_N, const Vec3& torque_B_Nm) const {
  MixerOutput out;
  MixerReport& report = out.report;
  report.requested = Vec4(thrust_N, torque_B_Nm(0), torque_B_Nm(1), torque_B_Nm(2));
  const double s_min = limits_.min_speed_radps * limits_.min_speed_radps;  // [rad²/s²]
  const double s_max = limits_.max_speed_radps * limits_.max_speed_radps;

  if (!report.requested.allFinite()) {
    report.input_invalid = true;
    report.saturated = true;
    out.rotor_speeds_radps.setConstant(limits_.min_speed_radps);
    report.achieved = wrench_from_speeds(out.rotor_speeds_radps);
    report.given_up = report.requested - report.achieved;
    report.rotor_at_limit.fill(true);
    return out;
  }

  // Inverse of (3): s = t·1 + α d_rp + y [1, −1, 1, −1]ᵀ with α = 1 and y = τψ/(4c) when feasible.
  // Rotors 1, 3 get t + y ∓ α a, rotors 2, 4 get t − y ± α b.
  const double rho = thrust_coeff_Ns2_, l = arm_length_m_;
  const double t_requested = thrust_N / (4.0 * rho);
  const double a = torque_B_Nm(1) / (2.0 * l * rho);  // τθ part
  const double b = torque_B_Nm(0) / (2.0 * l * rho);  // τφ part
  const double abs_a = std::abs(a), abs_b = std::abs(b);
  const double y_requested = torque_B_Nm(2) / (4.0 * drag_coeff_Nms2_);
  const double y0 = std::min(0.0, y_requested), y1 = std::max(0.0, y_requested);

  // α <= bound / coefficient, non-binding when the coefficient is zero.
  const auto cap = [](double alpha, double bound, double coefficient) {
    return coefficient > 0.0 ? std::min(alpha, std::max(bound, 0.0) / coefficient) : alpha;
  };
  double t = 0.0;
  double alpha = 1.0;
  if (priority_ == MixerPriority::thrust_roll_pitch_yaw) {
    t = std::clamp(t_requested, s_min, s_max);
    // Largest α for which some y in [y0, y1] fits all four rotors around t.
    const double below = t - s_min, above = s_max - t;
    alpha = cap(alpha, below + above, 2.0 * abs_a);
    alpha = cap(alpha, below + above, 2.0 * abs_b);
    alpha = cap(alpha, 2.0 * std::min(below, above), abs_a + abs_b);
    alpha = cap(alpha, y1 + below, abs_a);
    alpha = cap(alpha, above - y0, abs_a);
    alpha = cap(alpha, y1 + above, abs_b);
    alpha = cap(alpha, below - y0, abs_b);
  } else {
    // Largest α that fits the speed range at all (some t and y = 0 then fit), then the t
    // nearest the request for which some y in [y0, y1] fits.
    alpha = cap(alpha, s_max - s_min, 2.0 * abs_a);
    alpha = cap(alpha, s_max - s_min, 2.0 * abs_b);
    const double aa = alpha * abs_a, ab = alpha * abs_b;
    const double t_lo = std::max({s_min + 0.5 * (aa + ab), s_min + aa - y1, s_min + ab + y0});
    const double t_hi = std::min({s_max - 0.5 * (aa + ab), s_max - ab + y1, s_max - aa - y0});
    t = std::clamp(t_requested, t_lo, std::max(t_lo, t_hi));
  }
  // The yaw shift nearest the request that fits, within [y0, y1] (never reversed or enlarged).
  const double aa = alpha * abs_a, ab = alpha * abs_b;
  const double below = t - s_min, above = s_max - t;
  const double y_lo = std::max({aa - below, ab - above, y0});
  const double y_hi = std::min({above - aa, below - ab, y1});
  const double y = std::clamp(y_requested, y_lo, std::max(y_lo, y_hi));

  const Vec4 s = Vec4(t - alpha * a + y, t + alpha * b - y, t + alpha * a + y, t - alpha * b - y)
                     .cwiseMax(s_min)
                     .cwiseMin(s_max);  // rounding only
  out.rotor_speeds_radps = s.cwiseSqrt();
  report.achieved = wrench_from_speeds(out.rotor_speeds_radps);
  report.given_up = report.requested - report.achieved;
  report.saturated = t != t_requested || alpha < 1.0 || y != y_requested;
  const double tolerance = 1e-12 * s_max;
  for (int i = 0; i < 4; ++i) {
    report.rotor_at_limit[i] = s(i) <= s_min + tolerance || s(i) >= s_max - tolerance;
  }
  return out;
}

}  // namespace aerowrench::control
