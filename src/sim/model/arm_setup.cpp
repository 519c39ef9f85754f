#include "sim/model/arm_setup.hpp"

#include <algorithm>

namespace aerowrench::sim {
namespace {

constexpr double kOpenInsideLimit_m = 1e-3;  // open fingers this far inside their upper limit

const Joint& finger_joint(const UrdfModel& model, const GripperConfig& gripper, int finger) {
  return model.joints[static_cast<std::size_t>(
      model.joint_index(gripper.finger_joints.at(static_cast<std::size_t>(finger))))];
}

}  // namespace

GripperDriveParams gripper_drive_params(const GripperConfig& gripper, const UrdfModel& model) {
  GripperDriveParams params;
  params.finger_joints = gripper.finger_joints;
  params.max_force_N = gripper.max_force_N;
  if (gripper.open_m) {
    params.open_position_m = *gripper.open_m;
  } else {
    const double upper = std::min(finger_joint(model, gripper, 0).limits.upper,
                                  finger_joint(model, gripper, 1).limits.upper);
    params.open_position_m = upper - kOpenInsideLimit_m;
  }
  return params;
}

GraspMonitorParams grasp_monitor_params(const GripperConfig& gripper, const UrdfModel& model) {
  GraspMonitorParams params;
  params.finger_links = gripper.finger_links;
  if (params.finger_links.empty()) {
    for (int finger = 0; finger < 2; ++finger) {
      const Joint& joint = finger_joint(model, gripper, finger);
      params.finger_links.push_back(model.links[static_cast<std::size_t>(joint.child_link)].name);
    }
  }
  params.tool_link =
      gripper.palm_link.empty()
          ? model.links[static_cast<std::size_t>(finger_joint(model, gripper, 0).parent_link)].name
          : gripper.palm_link;
  return params;
}

}  // namespace aerowrench::sim
