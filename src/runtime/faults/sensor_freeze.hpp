#pragma once
// sensor_freeze: over [start_s, end_s) `sensor` keeps sending (fresh messages) the last value it
// sent before start_s: stuck.

#include "runtime/faults/sensor_fault.hpp"

namespace aerowrench::runtime {

class SensorFreeze final : public SensorFault {
 public:
  static constexpr std::string_view kKind = "sensor_freeze";

  std::string_view kind() const override { return kKind; }
  std::optional<DetectorKind> detector() const override { return DetectorKind::sensor_freeze; }
  std::unique_ptr<FaultEffect> start(const FaultRun& run) const override;
};

}  // namespace aerowrench::runtime
