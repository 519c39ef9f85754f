// A servo holds its position whatever it is commanded (runtime/faults/servo_stall.hpp).

#include <algorithm>

#include "experiment/fault_types.hpp"
#include "runtime/faults/servo_stall.hpp"

namespace aerowrench::experiment {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

FaultType servo_stall_fault() {
  FaultType type;
  type.name = std::string(runtime::ServoStall::kKind);
  type.read = [](YamlReader& r, const FaultEntryContext& c) -> std::shared_ptr<runtime::Fault> {
    auto f = std::make_shared<runtime::ServoStall>();
    f->start_s = c.start_s;
    r.require("joint", f->joint);
    read_fault_duration(r, *f);
    if (!c.vehicle) return f;
    const std::vector<std::string>& servos = c.vehicle->servo_joints;
    if (std::find(servos.begin(), servos.end(), f->joint) == servos.end()) {
      r.fail("joint", "'" + f->joint + "' is not a servo joint of " +
                          c.vehicle->vehicle_path.string() + " (servos: " + joined(servos) + ")" +
                          fault_suggestion(f->joint, servos));
    }
    return f;
  };
  return type;
}

}  // namespace aerowrench::experiment
