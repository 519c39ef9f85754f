#pragma once
// The gripper of urdf/pelican_arm.yaml's arm, as the co-simulation builds it
// (sim/model/arm_setup.hpp): for tests that drive or watch it without a scenario.

#include <filesystem>

#include "sim/model/arm_setup.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::test {

inline sim::GripperConfig pelican_arm_gripper() {
  return *sim::load_vehicle_config(std::filesystem::path(AEROWRENCH_SOURCE_DIR) /
                                   "urdf/pelican_arm.yaml")
              .arms.at(0)
              .gripper;
}

inline sim::GripperDriveParams pelican_arm_gripper_drive(const sim::UrdfModel& model) {
  return sim::gripper_drive_params(pelican_arm_gripper(), model);
}

inline sim::GraspMonitorParams pelican_arm_grasp_monitor(const sim::UrdfModel& model) {
  return sim::grasp_monitor_params(pelican_arm_gripper(), model);
}

}  // namespace aerowrench::test
