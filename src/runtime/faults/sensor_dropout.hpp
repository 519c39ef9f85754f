#pragma once
// sensor_dropout: over [start_s, end_s) no message of `sensor` arrives; the controller keeps the
// last value it received (the sample is marked not fresh).

#include "runtime/faults/sensor_fault.hpp"

namespace aerowrench::runtime {

class SensorDropout final : public SensorFault {
 public:
  static constexpr std::string_view kKind = "sensor_dropout";

  std::string_view kind() const override { return kKind; }
  std::optional<DetectorKind> detector() const override { return DetectorKind::sensor_dropout; }
  std::unique_ptr<FaultEffect> start(const FaultRun& run) const override;
};

}  // namespace aerowrench::runtime
