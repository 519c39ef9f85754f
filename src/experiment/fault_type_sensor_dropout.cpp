// No message of the sensor arrives (runtime/faults/sensor_dropout.hpp).

#include "experiment/fault_types.hpp"
#include "runtime/faults/sensor_dropout.hpp"

namespace aerowrench::experiment {

FaultType sensor_dropout_fault() {
  FaultType type;
  type.name = std::string(runtime::SensorDropout::kKind);
  type.read = [](YamlReader& r, const FaultEntryContext& c) -> std::shared_ptr<runtime::Fault> {
    auto f = std::make_shared<runtime::SensorDropout>();
    f->start_s = c.start_s;
    read_fault_sensor(r, *f);
    read_fault_duration(r, *f);
    return f;
  };
  return type;
}

}  // namespace aerowrench::experiment
