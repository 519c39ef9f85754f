#pragma once
// Aerodynamic drag on the vehicle from the air velocity relative to it, sampled at body-fixed
// points so that a non-uniform flow (a fan jet) acts where it hits. At a point r (B axes, from
// the COM) the relative air velocity is
//   v_rel = u_air(p_W + R r) − (v_W + ω_W × R r)        (world frame)
// and the force acts at that point (so it also gives a torque about the COM).
//
// Body drag, per body axis i, sharing the coefficients equally among the N sample points:
//   F_B,i = (c_i v_rel,B,i + ½ ρ (C_d A)_i |v_rel,B,i| v_rel,B,i) / N.
// (C_d A) should cover the frame and electronics, not the rotor discs: those are RotorDrag's.
//
// Rotor drag (the "H-force" of a rotor moving edgewise through the air), as in RotorS
// (rotors_gazebo_plugins/src/gazebo_motor_model.cpp, after Martin & Salaün, ICRA 2010):
//   F = λ₁ |ω_rotor| v_rel,⊥,   v_rel,⊥ = v_rel − (v_rel·a) a,   a the rotor axis,
// i.e. RotorS's −|ω| λ₁ (v_body − v_wind)⊥, applied at the hub. λ₁ is in N/((rad/s)(m/s)) =
// N s²/(m rad) (not N s/(m rad)); RotorS's Pelican uses λ₁ = 8.06428e-5 (pelican.xacro, marked
// there as not identified). v_rel is averaged over four points of the rotor disc at R/√2 from the
// hub (a cubature exact for velocity fields up to quadratic across the disc), or taken at the
// hub when disc_radius_m = 0. RotorS's "rolling moment" (μ₁ = 1e-6 N m/((rad/s)(m/s)), ≤ 2e-3
// N m at 5 m/s) is left out.

#include <span>
#include <string_view>
#include <vector>

#include "sim/aero/air_flow.hpp"
#include "sim/aero/disturbance.hpp"

namespace aerowrench::sim {

struct BodyDragParams {
  double air_density_kgpm3 = 1.204;  // ρ [kg/m³], > 0 (dry air at 20 °C, 1 atm)
  // c_i [N s/m], >= 0, per body axis. Default 0: the linear drag of a multirotor comes mainly
  // from its rotors (RotorDrag).
  Eigen::Vector3d linear_coeff_Nspm = Eigen::Vector3d::Zero();
  // (C_d A)_i [m²], >= 0, per body axis. Default: the Pelican's central stack and arms seen from
  // the front/side (~0.02 m² with C_d ≈ 1) and from above (~0.05 m²); estimates, not measured.
  Eigen::Vector3d drag_area_m2 = Eigen::Vector3d(0.02, 0.02, 0.05);
  // Sample points [m], B axes from the COM, at least one. Default: the COM.
  std::vector<Eigen::Vector3d> sample_points_B_m = {Eigen::Vector3d::Zero()};

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "body_drag") const;
};

struct RotorDragParams {
  double drag_coeff = 8.06428e-5;  // λ₁ [N s²/(m rad)], >= 0 (RotorS Pelican)
  double disc_radius_m = 0.128;    // rotor radius for the disc samples [m], >= 0 (RotorS Pelican)
  // Hub positions [m], B axes from the COM, one per rotor, in the order of the rotor speeds.
  // Default: the project's layout (docs/design.md "Paper pitfalls", item 6): rotor 1 back, 2 left,
  // 3 front, 4 right at l = 0.21 m, 5 cm above the COM (RotorS pelican.xacro rotor_offset_top).
  std::vector<Eigen::Vector3d> hub_positions_B_m = {
      Eigen::Vector3d(-0.21, 0.0, 0.05), Eigen::Vector3d(0.0, 0.21, 0.05),
      Eigen::Vector3d(0.21, 0.0, 0.05), Eigen::Vector3d(0.0, -0.21, 0.05)};
  // Rotor axes, B axes (normalized on use), one per rotor. Default: all +z_B.
  std::vector<Eigen::Vector3d> axes_B = std::vector<Eigen::Vector3d>(4, Eigen::Vector3d::UnitZ());

  void validate(std::string_view prefix = "rotor_drag") const;
};

class BodyDrag {
 public:
  explicit BodyDrag(const BodyDragParams& params);  // validates
  // The drag wrench about the COM in `air` (already advanced to the current time).
  Wrench wrench(const VehicleState& state, const AirFlow& air) const;
  const BodyDragParams& params() const { return params_; }

 private:
  BodyDragParams params_;
};

class RotorDrag {
 public:
  explicit RotorDrag(const RotorDragParams& params);  // validates
  // rotor_speeds_radps: one per rotor (std::invalid_argument otherwise); the sign is ignored.
  Wrench wrench(const VehicleState& state, std::span<const double> rotor_speeds_radps,
                const AirFlow& air) const;
  std::size_t rotor_count() const { return hubs_.size(); }
  const RotorDragParams& params() const { return params_; }

 private:
  struct Rotor {
    Eigen::Vector3d hub_B_m;
    Eigen::Vector3d axis_B;
    std::vector<Eigen::Vector3d> samples_B_m;  // where v_rel is averaged
  };
  RotorDragParams params_;
  std::vector<Rotor> hubs_;
};

}  // namespace aerowrench::sim
