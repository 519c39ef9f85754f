#include "runtime/co_simulation_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aerowrench::runtime {

void ModelMismatch::validate() const {
  auto check = [](const char* field, double value, bool ok, const char* expected) {
    if (!ok) {
      throw std::invalid_argument(std::string("mismatch.") + field + " = " + std::to_string(value) +
                                  ": expected " + expected);
    }
  };
  check("added_mass_kg", added_mass_kg, std::isfinite(added_mass_kg) && added_mass_kg >= 0,
        "a finite value >= 0");
  check("inertia_scale", inertia_scale, std::isfinite(inertia_scale) && inertia_scale > 0,
        "a finite value > 0");
  check("thrust_coeff_scale", thrust_coeff_scale,
        std::isfinite(thrust_coeff_scale) && thrust_coeff_scale > 0, "a finite value > 0");
  check("drag_coeff_scale", drag_coeff_scale,
        std::isfinite(drag_coeff_scale) && drag_coeff_scale > 0, "a finite value > 0");
  if (!added_mass_position_B_m.allFinite()) {
    throw std::invalid_argument("mismatch.added_mass_position_B_m: expected finite numbers");
  }
}

void FailureLimits::validate() const {
  auto positive = [](const char* field, double value) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string("failure.") + field + " = " + std::to_string(value) +
                                  ": expected a finite value > 0");
    }
  };
  positive("max_position_error_m", max_position_error_m);
  positive("max_tilt_rad", max_tilt_rad);
  positive("max_saturation_s", max_saturation_s);
  positive("airborne_reference_height_m", airborne_reference_height_m);
}

void CoSimulationConfig::validate() const {
  mismatch.validate();
  failure.validate();
  world.validate();
  if (!(physics_dt_s > 0) || !std::isfinite(physics_dt_s)) {
    throw std::invalid_argument("runtime.physics_dt_s = " + std::to_string(physics_dt_s) +
                                ": expected a finite value > 0");
  }
  const double ratio = controller.period_s / physics_dt_s;
  if (!(std::abs(ratio - std::round(ratio)) < 1e-9 * ratio) || std::round(ratio) < 1) {
    throw std::invalid_argument(
        "runtime.control_period_s = " + std::to_string(controller.period_s) +
        ": expected an integer multiple of runtime.physics_dt_s = " + std::to_string(physics_dt_s));
  }
  if (controller.delay_periods < 0) {
    throw std::invalid_argument(
        "runtime.delay_periods = " + std::to_string(controller.delay_periods) + ": expected >= 0");
  }
  if (servo_joint_targets_names.size() != servo_joint_targets.size()) {
    throw std::invalid_argument("arm targets: names and values differ in number");
  }
  auto positive = [](const char* field, double value) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw std::invalid_argument(std::string(field) + " = " + std::to_string(value) +
                                  ": expected a finite value > 0");
    }
  };
  positive("arm_velocity_fraction", arm_velocity_fraction);
  if (arm_velocity_fraction > 1.0) {
    throw std::invalid_argument("arm_velocity_fraction = " + std::to_string(arm_velocity_fraction) +
                                ": expected a value in (0, 1]");
  }
  positive("arm_acceleration_radps2", arm_acceleration_radps2);
  positive("arm_kp_scale", arm_kp_scale);
  positive("arm_kd_scale", arm_kd_scale);
  positive("vehicle_speed_mps", vehicle_speed_mps);
  positive("vehicle_accel_mps2", vehicle_accel_mps2);
  positive("vehicle_yaw_rate_radps", vehicle_yaw_rate_radps);
  for (std::size_t i = 0; i < tasks.size(); ++i)
    tasks[i].validate("tasks[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    objects[i].validate("objects[" + std::to_string(i) + "]");
  }
  for (std::size_t i = 0; i < faults.size(); ++i)
    faults[i].validate("faults[" + std::to_string(i) + "]");
  fault_detection.validate();
  if (!grasp_object.empty()) {
    const auto it =
        std::find_if(objects.begin(), objects.end(),
                     [&](const sim::SceneObjectSpec& o) { return o.name == grasp_object; });
    if (it == objects.end() || it->mass_kg <= 0) {
      throw std::invalid_argument("grasp.object = '" + grasp_object +
                                  "': expected the name of a free object (mass_kg > 0) of objects");
    }
  }
}

}  // namespace aerowrench::runtime
