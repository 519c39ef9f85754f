#include "sim/actuators/gripper_drive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {

void GripperDriveParams::validate(std::string_view prefix) const {
  if (finger_joints.size() != 2) {
    throw std::invalid_argument(std::string(prefix) +
                                ".finger_joints: " + std::to_string(finger_joints.size()) +
                                " joints: expected 2 (the two fingers)");
  }
  check::require_positive(check::field(prefix, "max_force_N"), max_force_N);
  check::require_positive(check::field(prefix, "closing_speed_mps"), closing_speed_mps);
  check::require_positive(check::field(prefix, "opening_speed_mps"), opening_speed_mps);
  check::require_positive(check::field(prefix, "open_gain_per_s"), open_gain_per_s);
  check::require_positive(check::field(prefix, "velocity_gain_Nspm"), velocity_gain_Nspm);
  check::require_positive(check::field(prefix, "integral_gain_Npm"), integral_gain_Npm);
  check::require_positive(check::field(prefix, "gear_stiffness_Npm"), gear_stiffness_Npm);
  check::require_positive(check::field(prefix, "gear_damping_Nspm"), gear_damping_Nspm);
  check::require_finite(check::field(prefix, "open_position_m"), open_position_m, "m");
}

GripperDrive::GripperDrive(const Robot& robot, const GripperDriveParams& params) : params_(params) {
  params_.validate();
  for (const std::string& name : params_.finger_joints) {
    const int j = robot.joint_index(name);
    if (robot.model().joints[static_cast<std::size_t>(j)].type != JointType::prismatic) {
      throw std::invalid_argument("gripper.finger_joints: '" + name +
                                  "' is not prismatic: expected a sliding finger joint");
    }
    joints_.push_back(j);
  }
  applied_ = Eigen::VectorXd::Zero(2);
}

void GripperDrive::close(double force_N) {
  if (!closing_) integral_ = 0.0;
  closing_ = true;
  grip_force_N_ = std::clamp(std::isfinite(force_N) ? force_N : 0.0, 0.0, params_.max_force_N);
}

void GripperDrive::open() {
  if (closing_) integral_ = 0.0;
  closing_ = false;
  grip_force_N_ = 0.0;
}

void GripperDrive::apply(Robot& robot, double dt_s) {
  const double limit = closing_ ? grip_force_N_ : params_.max_force_N;
  const double x0 = robot.joint_position(joints_[0]), x1 = robot.joint_position(joints_[1]);
  const double v0 = robot.joint_velocity(joints_[0]), v1 = robot.joint_velocity(joints_[1]);
  const double x = 0.5 * (x0 + x1), v = 0.5 * (v0 + v1);
  const double v_ref = closing_
                           ? -params_.closing_speed_mps
                           : std::clamp(params_.open_gain_per_s * (params_.open_position_m - x),
                                        -params_.opening_speed_mps, params_.opening_speed_mps);
  const double error = v_ref - v;
  integral_ = std::clamp(integral_ + params_.integral_gain_Npm * dt_s * error, -limit, limit);
  const double common = std::clamp(params_.velocity_gain_Nspm * error + integral_, -limit, limit);
  const double differential =
      params_.gear_stiffness_Npm * (x0 - x1) + params_.gear_damping_Nspm * (v0 - v1);
  applied_[0] = common - differential;
  applied_[1] = common + differential;
  robot.apply_joint_torque(joints_[0], applied_[0]);
  robot.apply_joint_torque(joints_[1], applied_[1]);
}

}  // namespace aerowrench::sim
