#pragma once
// The `faults` list and the `fault_detection` section of a scenario (docs/scenario.md "faults";
// experiment/fault_types.hpp, runtime/fault_detection.hpp).

#include <filesystem>

#include "experiment/yaml_reader.hpp"
#include "runtime/fault_detection.hpp"
#include "runtime/faults/fault.hpp"

namespace aerowrench::experiment {

// Reads `faults` (each entry has a `kind`, one of experiment/fault_types.hpp's types). Rotor
// numbers and stalled joints are checked against the vehicle file `vehicle_path` (when it
// loads). Throws ScenarioError with the location of the bad entry.
runtime::FaultList read_faults(YamlReader& scenario, const std::filesystem::path& vehicle_path);

// Reads the `fault_detection` mapping (thresholds; defaults of runtime::FaultDetectionParams).
runtime::FaultDetectionParams read_fault_detection(YamlReader detection);

}  // namespace aerowrench::experiment
