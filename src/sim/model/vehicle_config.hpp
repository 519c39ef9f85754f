#pragma once
// The actuators of a vehicle — rotors and servos — and its arms, read from a YAML file beside
// its URDF (urdf/pelican.yaml, urdf/pelican_arm.yaml, ...):
//
//   model: pelican_arm.urdf          # optional; relative to this file
//   rotor_defaults:                  # optional; any rotor key but `link`, used when a rotor
//     thrust_coeff_Ns2: 1.8e-5       #   does not give it (else the RotorParams default)
//     ...
//   rotors:                          # required, >= 1 entry, in command order (rotor 1 first)
//     - {link: rotor_1, spin: ccw}   # link and spin required; spin "ccw" | "cw" seen from above
//   servos:                          # optional; every key required
//     - {joint: arm_joint_1, kp: 1.0, kd: 0.05, effort_limit: 1.4, velocity_limit: 5.97}
//   arms:                            # optional; the first one is the arm tasks use
//     - name: arm                    # optional (default arm_<index>)
//       joints: [arm_joint_1, arm_joint_2, arm_joint_3]   # root outwards, each servoed
//       tool_link: arm_link_3        # optional; default the last joint's child link
//       tool_point_m: [0, 0, -0.103] # the tool point in tool_link's frame [m]
//       home: [0, 0, 0]              # optional; retract target per joint [rad or m]
//       gripper:                     # optional; a two-finger gripper drive
//       (sim/actuators/gripper_drive.hpp)
//         finger_joints: [finger_left_joint, finger_right_joint]   # two prismatic, + opens
//         finger_links: [finger_left, finger_right]   # optional; default the joints' children
//         palm_link: arm_link_3      # optional; default the finger joints' parent link
//         open_m: 0.029              # optional; default 1 mm inside the upper limit
//         max_force_N: 10.0          # optional; current limit per finger [N]
//
// Rotor keys: link, spin, hub, time_constant_up_s, time_constant_down_s (RotorParams) and each
// of these in one of its units (the unit is in the key; at most one per mapping):
//   thrust: thrust_coeff_Ns2 [N/(rad/s)²], thrust_coeff_N_per_rpm2 [N/rpm²], or
//           thrust_curve: {speed_radps | speed_rpm: [...], thrust_N: [...]} (fitted by ρ w²)
//   drag:   drag_coeff_Nms2 [N m/(rad/s)²], drag_coeff_Nm_per_rpm2 [N m/rpm²], or
//           torque_curve: {speed_radps | speed_rpm: [...], torque_Nm: [...]} (fitted by c w²)
//   speeds: min_speed_radps | min_speed_rpm, max_speed_radps | max_speed_rpm.
// A curve whose quadratic fit leaves an rms residual above 10 % of its largest value is refused.
// hub: link_origin (default: the thrust acts at the rotor link's frame origin) or
// inertial_origin (at the origin of its <inertial>, where PyBullet-style files such as cf2x put
// a massless propeller link). Servo keys: joint, kp, kd, effort_limit, velocity_limit
// (ServoParams, SI units of the joint). Unknown keys are errors.
// Every error is a VehicleConfigError whose message starts with "<file>:<line>:<column>: " and
// names the key, the value and what was expected.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/actuators/rotor_model.hpp"
#include "sim/actuators/servo_model.hpp"
#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {

class VehicleConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SourceLocation {
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
};

// A two-finger gripper on an arm. Names resolved against the URDF by check_vehicle_config().
struct GripperConfig {
  std::vector<std::string> finger_joints;  // two prismatic joints, positive opening
  std::vector<std::string> finger_links;   // the links that touch the object (default: children)
  std::string palm_link;                   // the link the fingers slide on (default: parent)
  std::optional<double> open_m;            // finger position when open [m]
  double max_force_N = 10.0;               // current limit per finger [N], > 0
};

// A serial arm: the chain tasks reach with, its tool point and (optionally) its gripper.
struct ArmConfig {
  std::string name;
  std::vector<std::string> joints;                         // moving joints, root outwards
  std::string tool_link;                                   // empty: the last joint's child link
  Eigen::Vector3d tool_point_m = Eigen::Vector3d::Zero();  // in tool_link's frame [m]
  std::vector<double> home;                                // retract targets (empty: zeros)
  std::optional<GripperConfig> gripper;
  SourceLocation location;  // of the arms entry
};

struct VehicleConfig {
  std::filesystem::path source_path;  // the YAML file (or the name given to parse_...)
  std::filesystem::path model_path;   // absolute URDF path from `model:`; empty without one
  std::vector<RotorParams> rotors;    // validated
  std::vector<ServoParams> servos;    // validated
  std::vector<SourceLocation> rotor_locations;  // of each `rotors` entry
  std::vector<SourceLocation> servo_locations;  // of each `servos` entry
  std::vector<ArmConfig> arms;                  // validated against the URDF by check_...()
};

// Reads, parses and validates a vehicle file. Throws VehicleConfigError.
VehicleConfig load_vehicle_config(const std::filesystem::path& yaml_path);

// Same for YAML text; `source_path` is used in messages and as the base of `model:`.
VehicleConfig parse_vehicle_config(const std::string& yaml_text,
                                   const std::filesystem::path& source_path);

// Checks a configuration against the robot it is for: every rotor link exists, every servo
// joint exists and moves (revolute, continuous or prismatic), no link or joint is used twice,
// and a servo's effort_limit / velocity_limit do not exceed the URDF <limit> effort / velocity
// when the URDF gives one (> 0). Arms: every joint exists, moves and has a servo, the tool link
// exists, home has one entry per joint; a gripper's finger joints are two prismatic joints and
// its links exist. Throws VehicleConfigError naming both files.
void check_vehicle_config(const VehicleConfig& config, const UrdfModel& model);

}  // namespace aerowrench::sim
