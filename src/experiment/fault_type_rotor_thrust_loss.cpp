// A rotor keeps a fraction of its thrust (runtime/faults/rotor_thrust_loss.hpp).

#include "experiment/fault_types.hpp"
#include "runtime/faults/rotor_thrust_loss.hpp"

namespace aerowrench::experiment {

FaultType rotor_thrust_loss_fault() {
  FaultType type;
  type.name = std::string(runtime::RotorThrustLoss::kKind);
  type.read = [](YamlReader& r, const FaultEntryContext& c) -> std::shared_ptr<runtime::Fault> {
    auto f = std::make_shared<runtime::RotorThrustLoss>();
    f->start_s = c.start_s;
    r.require("rotor", f->rotor);
    r.require("remaining_fraction", f->remaining_fraction);
    r.read("end_s", f->end_s);
    if (c.vehicle && (f->rotor < 1 || f->rotor > c.vehicle->rotor_count)) {
      r.fail("rotor", std::to_string(f->rotor) + ": expected 1.." +
                          std::to_string(c.vehicle->rotor_count) + " (the rotors of " +
                          c.vehicle->vehicle_path.string() + ", in its order)");
    }
    return f;
  };
  return type;
}

}  // namespace aerowrench::experiment
