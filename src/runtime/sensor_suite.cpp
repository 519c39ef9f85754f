#include "runtime/sensor_suite.hpp"

#include <string>

namespace aerowrench::runtime {
namespace {

const SensorSuiteParams& validated(const SensorSuiteParams& params) {
  params.validate();
  return params;
}

}  // namespace

void SensorSuiteParams::validate(std::string_view prefix) const {
  motion_capture.validate(std::string(prefix) + ".motion_capture");
  imu.validate(std::string(prefix) + ".imu");
}

SensorSuite::SensorSuite(const SensorSuiteParams& params, std::uint64_t run_seed)
    : params_(validated(params)),
      motion_capture_(params.motion_capture, sim::make_stream(run_seed, "sensor.motion_capture"),
                      sim::make_stream(run_seed, "sensor.motion_capture.link")),
      imu_(params.imu, sim::make_stream(run_seed, "sensor.imu")) {}

BodyStateWorld SensorSuite::measure(double t_s, const BodyStateWorld& truth) {
  if (params_.noise_free) return truth;
  return motion_capture_.measure(t_s, imu_.measure(t_s, truth));
}

}  // namespace aerowrench::runtime
