#pragma once
// noise_burst: over [start_s, end_s) the noise std of `sensor` is noise_scale × σ, σ the
// configured std of each channel (motion capture position and velocity, IMU attitude and rate);
// where that is 0 (noise-free sensors) σ is the sensor's default std (MotionCaptureParams{},
// ImuParams{}; runtime::nominal_sensor_noise). Implemented as extra white noise of std
// σ·√(noise_scale² − 1) on each sample, from the fault's own random stream
// sim::make_stream(seed, "fault.noise_burst", index), index the fault's position in the run's
// list (other streams are unchanged).

#include "runtime/faults/sensor_fault.hpp"

namespace aerowrench::runtime {

class NoiseBurst final : public SensorFault {
 public:
  static constexpr std::string_view kKind = "noise_burst";

  double noise_scale = 10.0;  // [–], > 1

  std::string_view kind() const override { return kKind; }
  std::optional<DetectorKind> detector() const override { return DetectorKind::noise_burst; }
  std::unique_ptr<FaultEffect> start(const FaultRun& run) const override;

 protected:
  void check_params(std::string_view prefix) const override;
};

}  // namespace aerowrench::runtime
