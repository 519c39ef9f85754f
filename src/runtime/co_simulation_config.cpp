#include "runtime/co_simulation_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::runtime {

void ModelMismatch::validate() const {
  check::require_non_negative("mismatch.added_mass_kg", added_mass_kg, "kg");
  check::require_positive("mismatch.inertia_scale", inertia_scale);
  check::require_positive("mismatch.thrust_coeff_scale", thrust_coeff_scale);
  check::require_positive("mismatch.drag_coeff_scale", drag_coeff_scale);
  check::require_finite("mismatch.added_mass_position_B_m", added_mass_position_B_m, "m");
}

void FailureLimits::validate() const {
  check::require_positive("failure.max_position_error_m", max_position_error_m, "m");
  check::require_positive("failure.max_tilt_rad", max_tilt_rad, "rad");
  check::require_positive("failure.max_saturation_s", max_saturation_s, "s");
  check::require_positive("failure.airborne_reference_height_m", airborne_reference_height_m, "m");
}

void check_timing(double physics_dt_s, double control_period_s) {
  check::require_in_closed_range("runtime.control_period_s", control_period_s, kMinPhysicsDt_s,
                                 kMaxControlPeriod_s);
  check::require_in_closed_range("runtime.physics_dt_s", physics_dt_s, kMinPhysicsDt_s,
                                 control_period_s);
  const double ratio = control_period_s / physics_dt_s;
  if (!(std::abs(ratio - std::round(ratio)) < 1e-9 * ratio) || std::round(ratio) < 1) {
    check::fail("runtime.control_period_s", control_period_s,
                "an integer multiple of runtime.physics_dt_s = " + check::number(physics_dt_s));
  }
}

void check_run_length(std::string_view field, double duration_s, double control_period_s) {
  const double periods = duration_s / control_period_s;
  if (duration_s >= 0.0 && periods <= kMaxRunPeriods) return;
  check::fail(field, duration_s,
              "a value in [0, " + check::number(kMaxRunPeriods * control_period_s) +
                  "] s, at most 10^6 control periods of " + check::number(control_period_s) +
                  " s (it is " + check::number(periods) + " periods)");
}

void CoSimulationConfig::validate() const {
  mismatch.validate();
  failure.validate();
  world.validate();
  check_timing(physics_dt_s, controller.period_s);
  check::require_at_least("runtime.delay_periods", controller.delay_periods, 0);
  if (servo_joint_targets_names.size() != servo_joint_targets.size()) {
    throw check::ParameterError("arm targets: names and values differ in number");
  }
  if (!(arm_velocity_fraction > 0.0 && arm_velocity_fraction <= 1.0)) {
    check::fail("arm_velocity_fraction", arm_velocity_fraction, "a value in (0, 1]");
  }
  check::require_positive("arm_acceleration_radps2", arm_acceleration_radps2, "rad/s^2");
  check::require_positive("arm_kp_scale", arm_kp_scale);
  check::require_positive("arm_kd_scale", arm_kd_scale);
  check::require_positive("vehicle_speed_mps", vehicle_speed_mps);
  check::require_positive("vehicle_accel_mps2", vehicle_accel_mps2);
  check::require_positive("vehicle_yaw_rate_radps", vehicle_yaw_rate_radps);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    tasks[i].validate("tasks[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    objects[i].validate("objects[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const std::string prefix = "faults[" + std::to_string(i) + "]";
    if (!faults[i]) throw std::invalid_argument(prefix + ": no fault (a null pointer)");
    faults[i]->validate(prefix);
  }
  fault_detection.validate();
  if (!grasp_object.empty()) {
    const auto it =
        std::find_if(objects.begin(), objects.end(),
                     [&](const sim::SceneObjectSpec& o) { return o.name == grasp_object; });
    if (it == objects.end() || !it->is_free()) {
      throw std::invalid_argument(
          "grasp.object = '" + grasp_object +
          "': expected the name of a free object (mass_kg or density_kg_m3 > 0) of objects");
    }
  }
}

}  // namespace aerowrench::runtime
