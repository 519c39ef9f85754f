#include "runtime/faults/sensor_freeze.hpp"

namespace aerowrench::runtime {
namespace {

class FreezeEffect final : public FaultEffect {
 public:
  explicit FreezeEffect(const SensorFreeze& fault) : fault_(fault) {}

  void hold_sample(double t_s, const BodyStateWorld& last, BodyStateWorld& sample,
                   SampleFreshness&) const override {
    if (fault_.active(t_s)) keep_last_values(fault_.sensor, last, sample);
  }

 private:
  SensorFreeze fault_;
};

}  // namespace

std::unique_ptr<FaultEffect> SensorFreeze::start(const FaultRun&) const {
  return std::make_unique<FreezeEffect>(*this);
}

}  // namespace aerowrench::runtime
