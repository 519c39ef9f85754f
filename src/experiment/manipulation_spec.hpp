#pragma once
// The manipulation keys of a scenario (docs/scenario.md "objects", "tasks", "grasp",
// "sequencer"): scene objects, the task sequence, the grasped object and the sequencer settings,
// read into the co-simulation config.

#include <filesystem>

#include "experiment/yaml_reader.hpp"
#include "runtime/co_simulation_config.hpp"

namespace aerowrench::experiment {

// Reads `objects`, `tasks`, `grasp` and `sequencer` of the scenario's root mapping; mesh files
// are relative to `scenario_file`. Throws ScenarioError naming the file, line and key.
void read_manipulation(YamlReader& root, const std::filesystem::path& scenario_file,
                       runtime::CoSimulationConfig& sim);

}  // namespace aerowrench::experiment
