#include "control/vehicle_params.hpp"

#include <Eigen/Eigenvalues>
#include <limits>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::control {

void VehicleParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_positive(p + ".mass_kg", mass_kg);
  check::require_positive(p + ".arm_length_m", arm_length_m);
  check::require_positive(p + ".thrust_coeff_Ns2", thrust_coeff_Ns2);
  check::require_positive(p + ".drag_coeff_Nms2", drag_coeff_Nms2);
  check::require_positive(p + ".gravity_mps2", gravity_mps2);
  const double asymmetry = (inertia_body_kgm2 - inertia_body_kgm2.transpose()).norm();
  if (!(asymmetry <= 1e-12 * inertia_body_kgm2.norm())) {
    check::require_in_closed_range(p + ".inertia_body_kgm2 asymmetry |I - Iᵀ|", asymmetry, 0.0,
                                   0.0);
  }
  const Vec3 principal = Eigen::SelfAdjointEigenSolver<Mat3>(inertia_body_kgm2).eigenvalues();
  check::require_positive(p + ".inertia_body_kgm2 principal moments", principal);
  // A rigid body's principal moments satisfy the triangle inequality I_a + I_b >= I_c.
  const double largest = principal.maxCoeff();
  check::require_in_closed_range(
      p + ".inertia_body_kgm2 triangle excess (sum of the two smaller - largest)",
      principal.sum() - 2.0 * largest, 0.0, std::numeric_limits<double>::infinity());
}

}  // namespace aerowrench::control
