// The keys the fault readers share (experiment/fault_types.hpp).

#include <cstdio>

#include "experiment/fault_types.hpp"

namespace aerowrench::experiment {

std::string fault_suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string s = nearest_key(word, candidates);
  return s.empty() ? "" : "; did you mean '" + s + "'?";
}

std::string fault_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

void read_fault_sensor(YamlReader& r, runtime::SensorFault& fault) {
  std::string sensor;
  r.require("sensor", sensor);
  if (sensor == "motion_capture") {
    fault.sensor = runtime::FaultSensor::motion_capture;
  } else if (sensor == "imu") {
    fault.sensor = runtime::FaultSensor::imu;
  } else {
    r.fail("sensor", "unknown sensor '" + sensor + "' (expected motion_capture or imu)" +
                         fault_suggestion(sensor, {"motion_capture", "imu"}));
  }
}

void read_fault_duration(YamlReader& r, runtime::Fault& fault) {
  double duration_s = 0.0;
  r.require("duration_s", duration_s);
  if (!(duration_s > 0)) r.fail("duration_s", fault_number(duration_s) + ": expected a value > 0");
  fault.end_s = fault.start_s + duration_s;
}

}  // namespace aerowrench::experiment
