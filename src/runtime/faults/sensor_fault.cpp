#include "runtime/faults/sensor_fault.hpp"

namespace aerowrench::runtime {

std::string_view to_string(FaultSensor sensor) {
  return sensor == FaultSensor::imu ? "imu" : "motion_capture";
}

std::string SensorFault::target() const { return std::string(to_string(sensor)); }

void keep_last_values(FaultSensor sensor, const BodyStateWorld& last, BodyStateWorld& sample) {
  if (sensor == FaultSensor::motion_capture) {
    sample.p_W_m = last.p_W_m;
    sample.v_W_mps = last.v_W_mps;
  } else {
    sample.q_W_B = last.q_W_B;
    sample.omega_W_radps = last.omega_W_radps;
  }
}

}  // namespace aerowrench::runtime
