#include "experiment/sensor_spec.hpp"

namespace aerowrench::experiment {

SensorSpec read_sensors(YamlReader& sensors) {
  SensorSpec spec;
  sensors.read("noise_free", spec.noise_free);
  YamlReader mocap = sensors.child("motion_capture");
  mocap.read("position_noise_std_m", spec.motion_capture.position_noise_std_m);
  mocap.read("velocity_noise_std_mps", spec.motion_capture.velocity_noise_std_mps);
  mocap.read("update_rate_hz", spec.motion_capture.update_rate_hz);
  mocap.read("latency_s", spec.motion_capture.latency_s);
  mocap.read("jitter_s", spec.motion_capture.jitter_s);
  mocap.read("drop_rate", spec.motion_capture.drop_rate);
  mocap.finish();
  YamlReader imu = sensors.child("imu");
  imu.read("attitude_noise_std_rad", spec.imu.attitude_noise_std_rad);
  imu.read("rate_noise_std_radps", spec.imu.rate_noise_std_radps);
  imu.read("gyro_bias_radps", spec.imu.gyro_bias_radps);
  imu.read("gyro_turn_on_bias_std_radps", spec.imu.gyro_turn_on_bias_std_radps);
  imu.read("gyro_bias_random_walk_radps_per_sqrt_s",
           spec.imu.gyro_bias_random_walk_radps_per_sqrt_s);
  imu.finish();
  sensors.finish();
  sensors.located([&] { spec.validate("sensors"); });
  return spec;
}

std::unique_ptr<runtime::StateSensor> build_sensor(const SensorSpec& spec,
                                                   unsigned long long run_seed) {
  if (spec.noise_free) return nullptr;
  return std::make_unique<runtime::SensorSuite>(spec, run_seed);
}

}  // namespace aerowrench::experiment
