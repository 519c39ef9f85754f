#pragma once
// The fault types a scenario's `faults` list may hold, and the one list that names them
// (fault_types()).
//
// Adding a type takes: its effect, a runtime::Fault (its fields, checks, target and detector)
// and its runtime::FaultEffect (the hooks of runtime/faults/fault.hpp it overrides) in a file
// pair of its own under src/runtime/faults/; the reader of its entry,
// experiment/fault_type_<name>.cpp (one function returning its FaultType: the `kind:` name and
// how to read an entry's keys); one registration line in fault_types.cpp; its rows in
// docs/scenario.md ("faults"); a bad-input case under test/bad_input/scenario/. A new effect on
// something the hooks do not reach needs a hook in runtime/faults/fault.hpp and its call in
// runtime/fault_injection.cpp; a new detector is runtime/fault_detection.hpp's.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiment/yaml_reader.hpp"
#include "runtime/faults/fault.hpp"
#include "runtime/faults/sensor_fault.hpp"

namespace aerowrench::experiment {

// What a reader gets besides the entry.
struct FaultEntryContext {
  double start_s = 0.0;  // the entry's start_s [s], read and checked >= 0
  // The vehicle's rotor count and servo joints, when its file loads (else the co-simulation
  // reports it).
  const std::optional<runtime::FaultVehicle>& vehicle;
};

struct FaultType {
  std::string name;  // the entry's `kind:`
  // Reads the entry's keys (all but `kind` and `start_s`) into a fault starting at
  // context.start_s; throws ScenarioError located there. The caller finishes the entry (unknown
  // keys) and validates the fault.
  std::function<std::shared_ptr<runtime::Fault>(YamlReader& entry,
                                                const FaultEntryContext& context)>
      read;
};

// The registered types, in the order the error for an unknown kind lists them.
const std::vector<FaultType>& fault_types();

// The types' readers, one file each.
FaultType rotor_thrust_loss_fault();
FaultType sensor_dropout_fault();
FaultType sensor_freeze_fault();
FaultType noise_burst_fault();
FaultType servo_stall_fault();

// Keys the readers share (fault_type_fields.cpp).
// `sensor`: motion_capture or imu (required).
void read_fault_sensor(YamlReader& entry, runtime::SensorFault& fault);
// `duration_s` (required, > 0): end_s = start_s + duration_s.
void read_fault_duration(YamlReader& entry, runtime::Fault& fault);
// "; did you mean 'X'?" with X the candidate nearest to `word`, or "".
std::string fault_suggestion(const std::string& word, const std::vector<std::string>& candidates);
// A number as the readers' messages print it (%g).
std::string fault_number(double value);

}  // namespace aerowrench::experiment
