#pragma once
// What the sensor faults (sensor_dropout, sensor_freeze, noise_burst) share: the sensor they
// hit, which is their target, and how a sample keeps a sensor's last values.

#include <string>
#include <string_view>

#include "runtime/faults/fault.hpp"

namespace aerowrench::runtime {

enum class FaultSensor { motion_capture, imu };
std::string_view to_string(FaultSensor sensor);

class SensorFault : public Fault {
 public:
  FaultSensor sensor = FaultSensor::motion_capture;

  // "motion_capture" or "imu".
  std::string target() const override;
};

// The channels of `sensor` in `sample` (motion capture: position and velocity; IMU: orientation
// and angular velocity) take their values in `last`.
void keep_last_values(FaultSensor sensor, const BodyStateWorld& last, BodyStateWorld& sample);

}  // namespace aerowrench::runtime
