#include "runtime/faults/sensor_dropout.hpp"

namespace aerowrench::runtime {
namespace {

class DropoutEffect final : public FaultEffect {
 public:
  explicit DropoutEffect(const SensorDropout& fault) : fault_(fault) {}

  void hold_sample(double t_s, const BodyStateWorld& last, BodyStateWorld& sample,
                   SampleFreshness& fresh) const override {
    if (!fault_.active(t_s)) return;
    keep_last_values(fault_.sensor, last, sample);
    if (fault_.sensor == FaultSensor::motion_capture) {
      fresh.motion_capture = false;
    } else {
      fresh.imu = false;
    }
  }

 private:
  SensorDropout fault_;
};

}  // namespace

std::unique_ptr<FaultEffect> SensorDropout::start(const FaultRun&) const {
  return std::make_unique<DropoutEffect>(*this);
}

}  // namespace aerowrench::runtime
