#include "sim/aero/disturbance_fan_jet.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {
namespace {

// Validates before any member is built from the parameters.
const FanJetParams& validated(const FanJetParams& p) {
  p.validate();
  return p;
}

}  // namespace

void FanJetParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_finite(p + ".exit_centre_W_m", exit_centre_W_m);
  check::require_nonzero(p + ".direction_W", direction_W);
  check::require_positive(p + ".nozzle_radius_m", nozzle_radius_m);
  check::require_non_negative(p + ".exit_speed_mps", exit_speed_mps);
  check::require_positive(p + ".decay_constant", decay_constant);
  check::require_positive(p + ".spreading_rate", spreading_rate);
  check::require_in_closed_range(p + ".turbulence_intensity", turbulence_intensity, 0.0, 1.0);
  check::require_positive(p + ".turbulence_time_constant_s", turbulence_time_constant_s);
}

double round_jet_core_length_m(const FanJetParams& p) {
  return p.decay_constant * 2.0 * p.nozzle_radius_m;
}

double round_jet_centreline_speed_mps(const FanJetParams& p, double x_m) {
  return round_jet_mean_speed_mps(p, x_m, 0.0);
}

double round_jet_mean_speed_mps(const FanJetParams& p, double x_m, double r_m) {
  if (!(x_m > 0.0)) {
    return 0.0;
  }
  const double x_core = round_jet_core_length_m(p);
  const double half_width = p.spreading_rate * x_m;  // r_½ = S x (far) / shear-layer width (near)
  if (x_m < x_core) {
    const double r_core = p.nozzle_radius_m * (1.0 - x_m / x_core);
    if (r_m <= r_core) {
      return p.exit_speed_mps;
    }
    const double eta = (r_m - r_core) / half_width;
    return p.exit_speed_mps * std::exp(-std::numbers::ln2 * eta * eta);
  }
  const double centreline = p.exit_speed_mps * x_core / x_m;  // U_J B d / x
  const double eta = r_m / half_width;
  return centreline * std::exp(-std::numbers::ln2 * eta * eta);
}

FanJet::FanJet(const FanJetParams& params, Rng rng, double t0_s)
    : params_(validated(params)),
      axis_W_(params.direction_W.normalized()),
      rng_(rng),
      t_s_(t0_s),
      fluctuation_{GaussMarkovProcess(1.0, params.turbulence_time_constant_s, rng_),
                   GaussMarkovProcess(1.0, params.turbulence_time_constant_s, rng_),
                   GaussMarkovProcess(1.0, params.turbulence_time_constant_s, rng_)} {
  check::require_finite("fan t0_s", t0_s);
  advance_to(t0_s);
}

void FanJet::advance_to(double t_s) {
  check::require_at_least("fan.advance_to t_s (time may not go back)", t_s, t_s_);
  const double dt = t_s - t_s_;
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) {
    fluctuation_[i].advance(dt, rng_);
    n[i] = fluctuation_[i].value();
  }
  factor_W_ = axis_W_ + params_.turbulence_intensity * n;
  t_s_ = t_s;
}

Eigen::Vector3d FanJet::mean_air_velocity_W(const Eigen::Vector3d& p_W_m) const {
  const Eigen::Vector3d d = p_W_m - params_.exit_centre_W_m;
  const double x = d.dot(axis_W_);
  const double r = (d - x * axis_W_).norm();
  return round_jet_mean_speed_mps(params_, x, r) * axis_W_;
}

Eigen::Vector3d FanJet::air_velocity_W(const Eigen::Vector3d& p_W_m) const {
  const Eigen::Vector3d d = p_W_m - params_.exit_centre_W_m;
  const double x = d.dot(axis_W_);
  const double r = (d - x * axis_W_).norm();
  return round_jet_mean_speed_mps(params_, x, r) * factor_W_;
}

}  // namespace aerowrench::sim
