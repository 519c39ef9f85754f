#pragma once
// What an arm of the vehicle file (sim/model/vehicle_config.hpp, `arms`) turns into: the parameters
// of its gripper drive (sim/actuators/gripper_drive.hpp) and of the grasp monitor
// (sim/objects/grasp_monitor.hpp), with the defaults that need the URDF filled in:
//   finger_links  the finger joints' child links;
//   palm_link     the finger joints' parent link (the link the fingers slide on);
//   open_m        1 mm inside the finger joints' upper position limit (so that open fingers are
//                 not held by, and Bullet builds no rows for, their limit constraints).
// The configuration must have passed check_vehicle_config() against `model`.

#include "sim/actuators/gripper_drive.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/model/vehicle_config.hpp"
#include "sim/objects/grasp_monitor.hpp"

namespace aerowrench::sim {

// The drive of `gripper`: its finger joints, current limit and open position; the drive's
// gains and speeds keep their GripperDriveParams defaults.
GripperDriveParams gripper_drive_params(const GripperConfig& gripper, const UrdfModel& model);

// The monitor of `gripper`: its finger links and palm; thresholds keep their defaults.
GraspMonitorParams grasp_monitor_params(const GripperConfig& gripper, const UrdfModel& model);

}  // namespace aerowrench::sim
