// The sensor keeps sending its last value (runtime/faults/sensor_freeze.hpp).

#include "experiment/fault_types.hpp"
#include "runtime/faults/sensor_freeze.hpp"

namespace aerowrench::experiment {

FaultType sensor_freeze_fault() {
  FaultType type;
  type.name = std::string(runtime::SensorFreeze::kKind);
  type.read = [](YamlReader& r, const FaultEntryContext& c) -> std::shared_ptr<runtime::Fault> {
    auto f = std::make_shared<runtime::SensorFreeze>();
    f->start_s = c.start_s;
    read_fault_sensor(r, *f);
    read_fault_duration(r, *f);
    return f;
  };
  return type;
}

}  // namespace aerowrench::experiment
