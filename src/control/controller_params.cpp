#include "control/controller_params.hpp"

#include <limits>
#include <numbers>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::control {

void ControllerParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_positive(p + ".position.stiffness_N_per_m", position.stiffness_N_per_m);
  check::require_positive(p + ".position.damping_Ns_per_m", position.damping_Ns_per_m);
  check::require_positive(p + ".attitude.stiffness_Nm_per_rad", attitude.stiffness_Nm_per_rad);
  check::require_positive(p + ".attitude.damping_Nms_per_rad", attitude.damping_Nms_per_rad);
  check::require_positive(p + ".attitude.coupling_per_s", attitude.coupling_per_s);
  check::require_positive(p + ".reference_filter.natural_frequency_radps",
                          reference_filter.natural_frequency_radps);
  check::require_positive(p + ".reference_filter.damping_ratio", reference_filter.damping_ratio);
  check::require_positive(p + ".inversion.min_thrust_N", inversion.min_thrust_N);
  check::require_in_open_range(p + ".inversion.max_tilt_rad", inversion.max_tilt_rad, 0.0,
                               std::numbers::pi / 2.0);
  check::require_in_open_range(p + ".inversion.max_thrust_N", inversion.max_thrust_N,
                               inversion.min_thrust_N, std::numeric_limits<double>::infinity());
}

}  // namespace aerowrench::control
