// The sensor's noise grows by a factor (runtime/faults/noise_burst.hpp).

#include "experiment/fault_types.hpp"
#include "runtime/faults/noise_burst.hpp"

namespace aerowrench::experiment {

FaultType noise_burst_fault() {
  FaultType type;
  type.name = std::string(runtime::NoiseBurst::kKind);
  type.read = [](YamlReader& r, const FaultEntryContext& c) -> std::shared_ptr<runtime::Fault> {
    auto f = std::make_shared<runtime::NoiseBurst>();
    f->start_s = c.start_s;
    read_fault_sensor(r, *f);
    read_fault_duration(r, *f);
    r.require("noise_scale", f->noise_scale);
    return f;
  };
  return type;
}

}  // namespace aerowrench::experiment
