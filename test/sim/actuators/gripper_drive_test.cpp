// Tests of the gripper drive on the pelican_arm fingers (fixed base): free, the fingers close at
// the set speed and open back to the open position; blocked by the other finger (closed, no
// object) they press with exactly the set force, never more than max_force_N; bad parameters
// and non-prismatic joints are rejected.

#include "sim/actuators/gripper_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/world/world.hpp"
#include "support/pelican_arm_gripper.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kDt = 1e-3;

struct Rig {
  World world;
  Robot& robot;
  GripperDrive drive;
  Rig()
      : robot(world.load_robot(
            std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican_arm.urdf", fixed_at_1m())),
        drive(robot, test::pelican_arm_gripper_drive(robot.model())) {
    robot.set_joint_position(robot.joint_index("finger_left_joint"), 0.03);
    robot.set_joint_position(robot.joint_index("finger_right_joint"), 0.03);
  }
  static RobotOptions fixed_at_1m() {
    RobotOptions options;
    options.fixed_base = true;
    options.X_WB.translation() = Eigen::Vector3d(0, 0, 1);
    return options;
  }
  void step() {
    drive.apply(robot, kDt);
    world.step(kDt);
  }
  double left() const { return robot.joint_position("finger_left_joint"); }
  double left_velocity() const { return robot.joint_velocity("finger_left_joint"); }
};

TEST(GripperDrive, ClosesAtSpeedPressesWithTheForceAndOpens) {
  Rig rig;
  rig.drive.close(4.0);
  for (int k = 0; k < 100; ++k) rig.step();
  // Free: tracking the closing speed (0.05 m/s) after a transient of a few ms.
  EXPECT_NEAR(rig.left_velocity(), -0.05, 2e-3);
  EXPECT_LT(rig.drive.applied_forces().cwiseAbs().maxCoeff(), 4.0);
  // Closed without an object, the joint limits at 0 block the fingers (pads 2 mm apart): the
  // integral saturates and each finger presses with the grip force, symmetric.
  for (int k = 0; k < 900; ++k) rig.step();
  EXPECT_NEAR(rig.left(), 0.0, 1e-3);
  EXPECT_NEAR(rig.drive.applied_forces()[0], -4.0, 1e-3);
  EXPECT_NEAR(rig.drive.applied_forces()[1], -4.0, 1e-3);
  EXPECT_NEAR(rig.left(), rig.robot.joint_position("finger_right_joint"), 1e-6);
  // More than the current limit is clamped.
  rig.drive.close(25.0);
  EXPECT_DOUBLE_EQ(rig.drive.grip_force_N(), 10.0);
  for (int k = 0; k < 200; ++k) rig.step();
  EXPECT_NEAR(rig.drive.applied_forces().sum(), -20.0, 1e-3);
  rig.drive.open();
  for (int k = 0; k < 1500; ++k) rig.step();
  EXPECT_NEAR(rig.left(), test::pelican_arm_gripper_drive(rig.robot.model()).open_position_m, 5e-4);
  EXPECT_NEAR(rig.left_velocity(), 0.0, 1e-3);
}

TEST(GripperDrive, RejectsBadInput) {
  Rig rig;
  const GripperDriveParams good = test::pelican_arm_gripper_drive(rig.robot.model());
  GripperDriveParams params = good;
  params.velocity_gain_Nspm = 0.0;
  EXPECT_THROW(GripperDrive(rig.robot, params), std::invalid_argument);
  params = good;
  params.finger_joints = {"arm_joint_1", "finger_left_joint"};
  EXPECT_THROW(GripperDrive(rig.robot, params), std::invalid_argument);
}

// The differential mode at the lightest arm pose found (the fold of pick_and_place, wrist bent
// back): its effective mass m_d (measured with a unit force pair), the stability bound of
// the header, and a 2 cm/s kick of ḋ decaying to nothing within 60 steps without ever growing
// (b_g = 4 N s/m: |λ| = 0.93 per step, ḋ still 2e-4 m/s after 60 steps).
TEST(GripperDrive, DifferentialModeIsDampedAtTheLightestArmPose) {
  WorldSettings no_gravity;
  no_gravity.gravity_W.setZero();
  World world(no_gravity);
  Robot& robot = world.load_robot(
      std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican_arm.urdf", Rig::fixed_at_1m());
  const Eigen::Vector3d q_fold(0.0, 0.16, -1.635);  // [rad]
  for (int j = 0; j < 3; ++j) {
    robot.set_joint_position(robot.joint_index("arm_joint_" + std::to_string(j + 1)), q_fold[j]);
  }
  const int left = robot.joint_index("finger_left_joint");
  const int right = robot.joint_index("finger_right_joint");
  auto differential_velocity = [&] {
    return robot.joint_velocity(left) - robot.joint_velocity(right);
  };
  for (int j : {left, right}) robot.set_joint_position(j, 0.02);
  robot.apply_joint_torque(left, 1.0);
  robot.apply_joint_torque(right, -1.0);
  world.step(kDt);
  const double m_d = 2.0 * kDt / differential_velocity();  // d̈ = 2 f / m_d [kg]
  EXPECT_GT(m_d, 0.004);
  EXPECT_LT(m_d, 0.008);
  GripperDriveParams params = test::pelican_arm_gripper_drive(robot.model());
  params.open_position_m = 0.02;  // held open away from the limits (0 and 0.03 m)
  EXPECT_GT(m_d, 1.5 * (kDt * params.gear_damping_Nspm + kDt * kDt * params.gear_stiffness_Npm / 2))
      << "m_d = " << m_d << " kg";
  GripperDrive drive(robot, params);
  for (int j : {left, right}) {
    robot.set_joint_position(j, 0.02);
    robot.set_joint_velocity(j, 0.0);
  }
  robot.set_joint_velocity(left, 0.01);
  robot.set_joint_velocity(right, -0.01);
  const double kick = differential_velocity();
  for (int k = 0; k < 60; ++k) {
    drive.apply(robot, kDt);
    world.step(kDt);
    ASSERT_LE(std::abs(differential_velocity()), std::abs(kick)) << "step " << k;
  }
  EXPECT_LT(std::abs(differential_velocity()), 1e-6);
  EXPECT_LT(std::abs(robot.joint_position(left) - robot.joint_position(right)), 1e-5);
}

}  // namespace
}  // namespace aerowrench::sim
