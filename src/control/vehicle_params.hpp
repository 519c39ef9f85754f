#pragma once
// The nominal vehicle the controller and estimator know: the paper's AscTec Pelican, Section 7.1.

#include <string_view>

#include "control/types.hpp"

namespace aerowrench::control {

struct VehicleParams {
  double mass_kg = 1.2;
  Mat3 inertia_body_kgm2 = Vec3(3.4e-3, 3.4e-3, 4.7e-3).asDiagonal();
  double arm_length_m = 0.21;        // l in (3): rotor axis to centre of mass
  double thrust_coeff_Ns2 = 1.8e-5;  // ρ_u in (3) [N s²/rad²]
  double drag_coeff_Nms2 = 8.0e-7;   // c in (3) [N m s²/rad²]
  double gravity_mps2 = 9.81;        // g, along +z of the z-down inertial frame

  // Throws check::ParameterError naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "vehicle") const;
};

}  // namespace aerowrench::control
