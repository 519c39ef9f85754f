#include "sim/aero/disturbance_profiles.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {
namespace {

Wrench applied(const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& tau_W_Nm,
               const Eigen::Vector3d& point_B_m, const Eigen::Quaterniond& q_W_B) {
  Wrench w = force_at_offset(f_W_N, q_W_B * point_B_m);
  w.torque_W_Nm += tau_W_Nm;
  return w;
}

}  // namespace

void ConstantWrenchParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_finite(p + ".force_W_N", force_W_N);
  check::require_finite(p + ".torque_W_Nm", torque_W_Nm);
  check::require_finite(p + ".point_B_m", point_B_m);
}

void StepWrenchParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_finite(p + ".force_W_N", force_W_N);
  check::require_finite(p + ".torque_W_Nm", torque_W_Nm);
  check::require_finite(p + ".point_B_m", point_B_m);
  check::require_finite(p + ".start_s", start_s);
  check::require_greater_than(p + ".end_s", end_s, start_s);
}

void SinusoidalWrenchParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_finite(p + ".force_offset_W_N", force_offset_W_N);
  check::require_finite(p + ".force_amplitude_W_N", force_amplitude_W_N);
  check::require_finite(p + ".torque_offset_W_Nm", torque_offset_W_Nm);
  check::require_finite(p + ".torque_amplitude_W_Nm", torque_amplitude_W_Nm);
  check::require_non_negative(p + ".frequency_hz", frequency_hz);
  check::require_finite(p + ".phase_rad", phase_rad);
  check::require_finite(p + ".point_B_m", point_B_m);
}

Wrench constant_wrench(const ConstantWrenchParams& p, const Eigen::Quaterniond& q_W_B) {
  return applied(p.force_W_N, p.torque_W_Nm, p.point_B_m, q_W_B);
}

Wrench step_wrench(const StepWrenchParams& p, double t_s, const Eigen::Quaterniond& q_W_B) {
  if (t_s < p.start_s || t_s >= p.end_s) {
    return Wrench{};
  }
  return applied(p.force_W_N, p.torque_W_Nm, p.point_B_m, q_W_B);
}

Wrench sinusoidal_wrench(const SinusoidalWrenchParams& p, double t_s,
                         const Eigen::Quaterniond& q_W_B) {
  const double s = std::sin(2.0 * std::numbers::pi * p.frequency_hz * t_s + p.phase_rad);
  return applied(p.force_offset_W_N + s * p.force_amplitude_W_N,
                 p.torque_offset_W_Nm + s * p.torque_amplitude_W_Nm, p.point_B_m, q_W_B);
}

ConstantWrench::ConstantWrench(const ConstantWrenchParams& params) : params_(params) {
  params_.validate();
}

Wrench ConstantWrench::wrench(double, const VehicleState& state, std::span<const double>) {
  return constant_wrench(params_, state.q_W_B);
}

StepWrench::StepWrench(const StepWrenchParams& params) : params_(params) { params_.validate(); }

Wrench StepWrench::wrench(double t_s, const VehicleState& state, std::span<const double>) {
  return step_wrench(params_, t_s, state.q_W_B);
}

SinusoidalWrench::SinusoidalWrench(const SinusoidalWrenchParams& params) : params_(params) {
  params_.validate();
}

Wrench SinusoidalWrench::wrench(double t_s, const VehicleState& state, std::span<const double>) {
  return sinusoidal_wrench(params_, t_s, state.q_W_B);
}

}  // namespace aerowrench::sim
