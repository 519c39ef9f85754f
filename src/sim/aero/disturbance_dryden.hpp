#pragma once
// Dryden continuous turbulence, MIL-F-8785C §3.7.2.3 (also MIL-HDBK-1797 App. A), as forming
// filters driven by white noise. In the frozen-field form the spatial spectra are swept past
// the vehicle at speed V; with T_i = L_i / V, per component (s the Laplace variable):
//   H_u(s) = σ_u √(2T_u/π) · 1/(1 + T_u s)                       (longitudinal, along the wind)
//   H_v(s) = σ_v √(T_v/π) · (1 + √3 T_v s)/(1 + T_v s)²            (lateral)
//   H_w(s) = σ_w √(T_w/π) · (1 + √3 T_w s)/(1 + T_w s)²            (vertical)
// whose outputs have variance σ_i² and autocorrelations
//   R_u(τ) = σ_u² e^{−|τ|/T_u},   R_{v,w}(τ) = σ² (1 − |τ|/(2T)) e^{−|τ|/T}.
// Discretization is exact for any step h (not a finite-difference approximation): each filter
// is a linear state-space system x⁺ = Φ(h) x + w, w ~ N(0, Q(h)), Q(h) = P − Φ P Φᵀ with P the
// stationary covariance, started in its stationary distribution.
//   u: x scalar, Φ = e^{−h/T}, P = 1, output σ_u x.
//   v, w: x = (x₁, x₂), ẋ₁ = (n − x₁)/T, ẋ₂ = (x₁ − x₂)/T (so x₂ = n/(1 + Ts)² and
//   T ẋ₂ = x₁ − x₂), Φ = e^{−h/T} [[1, 0], [h/T, 1]], P = [[1/2, 1/4], [1/4, 1/4]] for unit
//   noise intensity scaled by T, output σ (√3 x₁ + (1 − √3) x₂), which has unit variance.
//
// Axes: u along the horizontal mean wind, w vertical (up), v = w × u completes a right-handed
// set (MIL-F-8785C: low-altitude turbulence is aligned with the mean wind). See wind.hpp.

#include <Eigen/Core>
#include <string_view>

#include "sim/random.hpp"

namespace aerowrench::sim {

struct DrydenParams {
  // σ_u, σ_v, σ_w [m/s], >= 0, and L_u, L_v, L_w [m], > 0. Defaults: the MIL-F-8785C
  // low-altitude values at h = 10 ft (its lower limit) for a wind of 5 m/s at 20 ft, i.e.
  // dryden_low_altitude(3.048, 5.0, 5.0) rounded.
  Eigen::Vector3d sigma_mps = Eigen::Vector3d(0.98, 0.98, 0.5);
  Eigen::Vector3d length_m = Eigen::Vector3d(23.05, 23.05, 3.048);
  // V: speed at which the frozen turbulence field passes the vehicle [m/s], > 0. For a hovering
  // vehicle this is the mean wind speed.
  double airspeed_mps = 5.0;

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "dryden") const;
};

// MIL-F-8785C low-altitude model (h < 1000 ft), with h and L in feet in the specification:
//   L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
//   σ_w = 0.1 W₂₀,  σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4,
// W₂₀ the wind speed at 20 ft. Altitudes below 10 ft use the 10-ft values (the specification's
// lower limit); above 1000 ft (304.8 m) the medium/high-altitude model applies, which this
// function does not provide: it throws std::invalid_argument. Inputs and outputs in SI units.
DrydenParams dryden_low_altitude(double altitude_m, double wind_speed_20ft_mps,
                                 double airspeed_mps);

class DrydenTurbulence {
 public:
  // Validates `params`, takes ownership of its random stream and starts at time t0_s with the
  // filter states drawn from their stationary distribution.
  DrydenTurbulence(const DrydenParams& params, Rng rng, double t0_s = 0.0);

  // Advances to t_s >= time_s() (std::invalid_argument otherwise); exact for any step.
  void advance_to(double t_s);
  double time_s() const { return t_s_; }

  // (u, v, w) [m/s] at time_s(), in the turbulence axes described at the top of this file.
  Eigen::Vector3d velocity_mps() const;

  const DrydenParams& params() const { return params_; }

 private:
  // One of the second-order (v or w) filters with its cached step coefficients.
  struct SecondOrder {
    double x1 = 0.0;
    double x2 = 0.0;
    double cached_h_s = -1.0;
    double decay = 0.0;                      // e^{−h/T}
    double ratio = 0.0;                      // h/T
    double l11 = 0.0, l21 = 0.0, l22 = 0.0;  // Cholesky factor of Q(h)
  };
  void advance_second_order(SecondOrder& f, double time_constant_s, double h_s);

  DrydenParams params_;
  Rng rng_;
  double t_s_;
  double x_u_ = 0.0;
  double cached_h_u_s_ = -1.0;
  double decay_u_ = 0.0, gain_u_ = 0.0;
  SecondOrder v_;
  SecondOrder w_;
};

}  // namespace aerowrench::sim
