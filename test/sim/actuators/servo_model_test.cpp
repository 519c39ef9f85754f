// Tests of the servo model: the torque-speed envelope by hand, the implicit torque as the root of
// its own equation, and a servo on a fixed-base hinge in Bullet: it reaches its target, never
// exceeds its limits, and the torque it reports is the torque the joint received.

#include "sim/actuators/servo_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

// An XL430-W250-like servo: 1.4 N m stall, 5.97 rad/s no-load.
ServoParams xl430(const std::string& joint = "hinge") {
  ServoParams p;
  p.joint = joint;
  p.kp = 2.0;
  p.kd = 0.05;
  p.effort_limit = 1.4;
  p.velocity_limit = 5.97;
  return p;
}

TEST(ServoModel, EnvelopeIsTheDcMotorLine) {
  const ServoParams p = xl430();
  EXPECT_DOUBLE_EQ(servo_torque_upper_limit(p, 0.0), 1.4);
  EXPECT_DOUBLE_EQ(servo_torque_lower_limit(p, 0.0), -1.4);
  // Half the no-load speed: half the stall torque left in the direction of motion, full torque
  // (clamped) against it.
  EXPECT_NEAR(servo_torque_upper_limit(p, 0.5 * 5.97), 0.7, 1e-15);
  EXPECT_DOUBLE_EQ(servo_torque_lower_limit(p, 0.5 * 5.97), -1.4);
  EXPECT_NEAR(servo_torque_upper_limit(p, 5.97), 0.0, 1e-15);
  // Beyond the no-load speed the motor brakes.
  EXPECT_LT(servo_torque_upper_limit(p, 7.0), 0.0);
  // The PD inside the envelope, and clamped by it.
  EXPECT_NEAR(servo_torque_explicit(p, 0.0, 0.0, 0.1), 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(servo_torque_explicit(p, 0.0, 0.0, 3.0), 1.4);
  EXPECT_NEAR(servo_torque_explicit(p, 0.0, 0.5 * 5.97, 3.0), 0.7, 1e-15);
}

// τ = clamp(kp (q* − q − dt v⁺) − kd v⁺, lo(v⁺), hi(v⁺)) with v⁺ = v + dt τ / I: the returned τ
// satisfies it, across the PD and both envelope branches.
TEST(ServoModel, ImplicitTorqueSolvesItsEquation) {
  const ServoParams p = xl430();
  const double dt = 1e-3;
  for (const double I : {1e-5, 1e-4, 1e-3, 1e-2}) {
    for (const double v : {-8.0, -3.0, 0.0, 2.0, 5.9, 7.0}) {
      for (const double target : {-2.0, -0.01, 0.0, 0.3, 2.0}) {
        const double q = 0.1;
        const double tau = servo_torque_implicit(p, q, v, target, I, dt);
        const double v_plus = v + dt * tau / I;
        const double pd = p.kp * (target - q - dt * v_plus) - p.kd * v_plus;
        const double expected = std::clamp(pd, servo_torque_lower_limit(p, v_plus),
                                           servo_torque_upper_limit(p, v_plus));
        EXPECT_NEAR(tau, expected, 1e-12) << "I " << I << " v " << v << " target " << target;
        EXPECT_LE(std::abs(tau), p.effort_limit + 1e-15);
      }
    }
  }
  // Infinite inertia: the explicit envelope with the predicted position.
  EXPECT_NEAR(servo_torque_implicit(p, 0.0, 0.0, 0.1, std::numeric_limits<double>::infinity(), dt),
              0.2, 1e-15);
}

TEST(ServoModel, RejectsBadParameters) {
  ServoParams p = xl430();
  p.kp = -1.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = xl430();
  p.velocity_limit = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = xl430();
  p.joint.clear();
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

// A 0.1 kg arm 0.1 m long (I about the hinge = 1.0e-3 kg m²) on a fixed base, horizontal axis,
// no gravity: a step of the target to 1 rad.
std::string hinge_urdf() {
  return "<robot name=\"servo_bench\"><link name=\"base\"/><link name=\"arm\"><inertial>"
         "<origin xyz=\"0.1 0 0\"/><mass value=\"0.1\"/>"
         "<inertia ixx=\"1e-5\" ixy=\"0\" ixz=\"0\" iyy=\"1e-5\" iyz=\"0\" izz=\"1e-5\"/>"
         "</inertial></link><joint name=\"hinge\" type=\"revolute\"><parent link=\"base\"/>"
         "<child link=\"arm\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"-2\" upper=\"2\" effort=\"1.4\" velocity=\"5.97\"/></joint></robot>";
}

TEST(ServoModel, ServoReachesItsTargetWithinItsLimitsAndReportsItsTorque) {
  for (const ServoDiscretization mode :
       {ServoDiscretization::implicit_velocity, ServoDiscretization::explicit_torque}) {
    SCOPED_TRACE(mode == ServoDiscretization::implicit_velocity ? "implicit" : "explicit");
    WorldSettings settings;
    settings.ground_plane = false;
    settings.gravity_W.setZero();
    World world(settings);
    RobotOptions options;
    options.fixed_base = true;
    Robot& robot = world.add_robot(parse_urdf_string(hinge_urdf(), "servo_bench.urdf"), options);
    ServoSetOptions servo_options;
    servo_options.discretization = mode;
    ServoSet servos({xl430()}, robot, servo_options);
    EXPECT_EQ(servos.targets()[0], 0.0);  // holds its start pose
    servos.set_target(0, 1.0);
    const double I = 0.1 * 0.1 * 0.1 + 1e-5;  // about the hinge [kg m²]
    const double dt = 1e-3;
    double max_speed = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double v0 = robot.joint_velocity(0);
      servos.apply(robot, dt);
      world.step(dt);
      const double tau = servos.applied_torques()[0];
      // The reported torque is what the joint received: I·Δv/dt (a single free coordinate).
      ASSERT_NEAR(I * (robot.joint_velocity(0) - v0) / dt, tau, 1e-9) << "step " << k;
      ASSERT_LE(std::abs(tau), 1.4 + 1e-12);
      max_speed = std::max(max_speed, std::abs(robot.joint_velocity(0)));
    }
    EXPECT_NEAR(robot.joint_position(0), 1.0, 1e-3);
    EXPECT_LT(max_speed, 5.97);  // the envelope leaves no torque at the no-load speed
    EXPECT_GT(max_speed, 1.0);   // guard: it moved
    // A target beyond the URDF limit is clamped to it, like a servo's position limit.
    servos.set_target(0, 3.0);
    EXPECT_EQ(servos.targets()[0], 2.0);
  }
}

TEST(ServoModel, ServoOnAFixedJointIsRejected) {
  World world;
  Robot& robot =
      world.load_robot(std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf");
  EXPECT_THROW(ServoSet({xl430("rotor_1_joint")}, robot), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
