#include "sim/aero/disturbance_dryden.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kFoot_m = 0.3048;
const double kSqrt3 = std::sqrt(3.0);

// Draws (x₁, x₂) from the stationary covariance P = [[1/2, 1/4], [1/4, 1/4]]:
// P = L Lᵀ with L = [[1/√2, 0], [1/(2√2), 1/(2√2)]].
void draw_stationary(double& x1, double& x2, Rng& rng) {
  const double c = 1.0 / std::sqrt(2.0);
  const double n1 = rng.normal();
  const double n2 = rng.normal();
  x1 = c * n1;
  x2 = 0.5 * c * (n1 + n2);
}

}  // namespace

void DrydenParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_non_negative(p + ".sigma_mps", sigma_mps);
  for (int i = 0; i < 3; ++i) {
    check::require_positive(p + ".length_m[" + std::to_string(i) + "]", length_m[i]);
  }
  check::require_positive(p + ".airspeed_mps", airspeed_mps);
}

DrydenParams dryden_low_altitude(double altitude_m, double wind_speed_20ft_mps,
                                 double airspeed_mps) {
  check::require_in_closed_range("dryden_low_altitude altitude_m", altitude_m, 0.0,
                                 1000.0 * kFoot_m);
  check::require_non_negative("dryden_low_altitude wind_speed_20ft_mps", wind_speed_20ft_mps);
  check::require_positive("dryden_low_altitude airspeed_mps", airspeed_mps);
  const double h_ft = std::max(altitude_m / kFoot_m, 10.0);
  const double k = 0.177 + 0.000823 * h_ft;
  const double sigma_w = 0.1 * wind_speed_20ft_mps;
  const double sigma_uv = sigma_w / std::pow(k, 0.4);
  const double length_uv_m = h_ft / std::pow(k, 1.2) * kFoot_m;
  DrydenParams out;
  out.sigma_mps = Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w);
  out.length_m = Eigen::Vector3d(length_uv_m, length_uv_m, h_ft * kFoot_m);
  out.airspeed_mps = airspeed_mps;
  return out;
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& params, Rng rng, double t0_s)
    : params_(params), rng_(rng), t_s_(t0_s) {
  params_.validate();
  check::require_finite("dryden t0_s", t0_s);
  x_u_ = rng_.normal();
  draw_stationary(v_.x1, v_.x2, rng_);
  draw_stationary(w_.x1, w_.x2, rng_);
}

void DrydenTurbulence::advance_to(double t_s) {
  check::require_at_least("dryden.advance_to t_s (time may not go back)", t_s, t_s_);
  const double h = t_s - t_s_;
  if (h == 0.0) {
    return;
  }
  const double V = params_.airspeed_mps;
  // u: first-order, Φ = e^{−h/T}, Q = 1 − Φ².
  if (h != cached_h_u_s_) {
    const double r = h * V / params_.length_m.x();
    decay_u_ = std::exp(-r);
    gain_u_ = std::sqrt(-std::expm1(-2.0 * r));
    cached_h_u_s_ = h;
  }
  x_u_ = decay_u_ * x_u_ + gain_u_ * rng_.normal();
  advance_second_order(v_, params_.length_m.y() / V, h);
  advance_second_order(w_, params_.length_m.z() / V, h);
  t_s_ = t_s;
}

void DrydenTurbulence::advance_second_order(SecondOrder& f, double time_constant_s, double h_s) {
  if (h_s != f.cached_h_s) {
    const double r = h_s / time_constant_s;
    const double e2 = std::exp(-2.0 * r);
    const double one_minus_e2 = -std::expm1(-2.0 * r);
    // Q = P − Φ P Φᵀ with Φ = e^{−r}(I + r N), N = [[0, 0], [1, 0]], P as above.
    const double q11 = 0.5 * one_minus_e2;
    const double q21 = 0.25 * one_minus_e2 - 0.5 * e2 * r;
    const double q22 = 0.25 * one_minus_e2 - 0.5 * e2 * r * (r + 1.0);
    f.decay = std::exp(-r);
    f.ratio = r;
    f.l11 = std::sqrt(q11);
    f.l21 = q21 / f.l11;
    f.l22 = std::sqrt(std::max(0.0, q22 - f.l21 * f.l21));
    f.cached_h_s = h_s;
  }
  const double n1 = rng_.normal();
  const double n2 = rng_.normal();
  const double x1 = f.decay * f.x1;
  const double x2 = f.decay * (f.ratio * f.x1 + f.x2);
  f.x1 = x1 + f.l11 * n1;
  f.x2 = x2 + f.l21 * n1 + f.l22 * n2;
}

Eigen::Vector3d DrydenTurbulence::velocity_mps() const {
  const auto output = [](const SecondOrder& f) { return kSqrt3 * f.x1 + (1.0 - kSqrt3) * f.x2; };
  return Eigen::Vector3d(params_.sigma_mps.x() * x_u_, params_.sigma_mps.y() * output(v_),
                         params_.sigma_mps.z() * output(w_));
}

}  // namespace aerowrench::sim
