#pragma once
// A fan as a turbulent round jet (the fan of the paper's case study C, Section 7.2.3).
//
// Mean flow, axial, as a function of the distance x downstream of the exit plane and the
// distance r from the axis. Far field (self-similar round jet, Pope, "Turbulent Flows", CUP
// 2000, §5.1 and its Table 5.1; values of Hussein, Capp & George, JFM 258, 1994):
//   U_c(x) = U_J · B d / x                      centreline decay ~ 1/x, B = 5.8
//   r_½(x) = S x                                half-velocity radius, spreading rate S = 0.094
//   U(x, r) = U_c(x) · exp(−ln2 · (r / r_½)²)   Gaussian radial profile
// with d = 2R the nozzle diameter and the virtual origin at the exit plane (x₀ = 0). The 1/x
// law reaches the exit speed U_J at x_c = B d ≈ 6 d: the end of the potential core. Near field
// (0 < x < x_c): a uniform core of radius r_c(x) = R (1 − x/x_c) shrinking to nothing at x_c,
// surrounded by a Gaussian shear layer of the same half-width S x,
//   U(x, r) = U_J                                   for r <= r_c(x),
//   U(x, r) = U_J · exp(−ln2 · ((r − r_c(x)) / (S x))²)   for r > r_c(x),
// which is continuous in x and r and equals the far-field profile at x_c. Upstream of the exit
// plane (x <= 0) the air is still; entrainment (the slow radial inflow) is neglected. This is
// an engineering model: it ignores the swirl and the hub of a real fan.
//
// Turbulence: the velocity is U(x, r) · (e + I n(t)), e the jet axis, I the turbulence
// intensity and n three independent unit-variance Gauss–Markov processes (gauss_markov.hpp)
// with correlation time τ: band-limited, spatially uniform fluctuations of speed and direction.
//
// Defaults: a 40 cm (16") pedestal fan, exit centre 1.1 m above the ground blowing along world
// +x, U_J = 5.2 m/s, chosen so that the vehicle hovering in front of it as in case study C feels
// ≈ 0.8 N along x with the default drag of disturbance_drag.hpp (see disturbance_aero.hpp and
// test/sim/aero/disturbance_aero_test.cpp for the set-up and the numbers).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>

#include "sim/aero/air_flow.hpp"
#include "sim/aero/gauss_markov.hpp"

namespace aerowrench::sim {

struct FanJetParams {
  Eigen::Vector3d exit_centre_W_m = Eigen::Vector3d(0.0, 0.0, 1.1);  // centre of the exit plane
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitX();  // jet axis e (normalized on use)
  double nozzle_radius_m = 0.2;                            // R = d/2 [m], > 0
  double exit_speed_mps = 5.2;                             // U_J [m/s], >= 0
  double decay_constant = 5.8;                             // B [-], > 0
  double spreading_rate = 0.094;                           // S = dr_½/dx [-], > 0
  double turbulence_intensity = 0.1;                       // I [-], in [0, 1]
  double turbulence_time_constant_s = 0.05;                // τ [s], > 0

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "fan") const;
};

// Mean-flow formulas above: x_m downstream of the exit plane, r_m from the axis [m].
double round_jet_core_length_m(const FanJetParams& p);                     // x_c = B d
double round_jet_centreline_speed_mps(const FanJetParams& p, double x_m);  // U(x, 0)
double round_jet_mean_speed_mps(const FanJetParams& p, double x_m, double r_m);

class FanJet final : public AirFlow {
 public:
  // Validates `params`; `rng` drives the turbulence. Starts at t0_s.
  FanJet(const FanJetParams& params, Rng rng, double t0_s = 0.0);

  void advance_to(double t_s) override;
  Eigen::Vector3d air_velocity_W(const Eigen::Vector3d& p_W_m) const override;
  // Without the turbulence.
  Eigen::Vector3d mean_air_velocity_W(const Eigen::Vector3d& p_W_m) const;

  const FanJetParams& params() const { return params_; }

 private:
  FanJetParams params_;
  Eigen::Vector3d axis_W_;
  Rng rng_;
  double t_s_;
  std::array<GaussMarkovProcess, 3> fluctuation_;
  Eigen::Vector3d factor_W_;  // e + I n(t)
};

}  // namespace aerowrench::sim
