#pragma once
// The arm chain of urdf/pelican_arm.yaml (its joints and tool point, as the co-simulation reads
// them): for tests of the kinematics and the task sequencer without a scenario.

#include <filesystem>

#include "sim/model/arm_kinematics.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::test {

inline sim::ArmChainSpec pelican_arm_chain_spec() {
  const sim::ArmConfig arm = sim::load_vehicle_config(std::filesystem::path(AEROWRENCH_SOURCE_DIR) /
                                                      "urdf/pelican_arm.yaml")
                                 .arms.at(0);
  sim::ArmChainSpec spec;
  spec.joints = arm.joints;
  spec.p_tool_L_m = arm.tool_point_m;
  return spec;
}

}  // namespace aerowrench::test
