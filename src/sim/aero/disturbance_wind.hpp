#pragma once
// Wind: a uniform mean wind plus optional Dryden turbulence (disturbance_dryden.hpp), the same
// at every point (the turbulence scales L_u, L_v ≈ 23 m near the ground dwarf the vehicle).
// Turbulence axes: u along the horizontal part of the mean wind (world +x if there is none),
// w = world +z (up), v = w × u; air velocity = mean + R_WT (u, v, w).

#include <optional>
#include <string_view>

#include "sim/aero/air_flow.hpp"
#include "sim/aero/disturbance_dryden.hpp"

namespace aerowrench::sim {

struct WindParams {
  // Velocity of the air (the direction it blows towards) [m/s], finite. Default: calm.
  Eigen::Vector3d mean_velocity_W_mps = Eigen::Vector3d::Zero();
  bool turbulence_enabled = false;
  // Used when turbulence_enabled. Set turbulence.airspeed_mps to the mean wind speed for a
  // vehicle hovering in the wind (frozen turbulence carried past it by the wind).
  DrydenParams turbulence;

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "wind") const;
};

class Wind final : public AirFlow {
 public:
  // Validates `params`; `rng` drives the turbulence (unused without it). Starts at t0_s.
  Wind(const WindParams& params, Rng rng, double t0_s = 0.0);

  void advance_to(double t_s) override;
  Eigen::Vector3d air_velocity_W(const Eigen::Vector3d& p_W_m) const override;

  // Columns: the u, v, w turbulence directions in W.
  const Eigen::Matrix3d& turbulence_axes_W() const { return R_WT_; }

 private:
  WindParams params_;
  Eigen::Matrix3d R_WT_;
  std::optional<DrydenTurbulence> turbulence_;
  Eigen::Vector3d velocity_W_mps_;  // at the current time
};

}  // namespace aerowrench::sim
