// Tests of the vehicle YAML: the shipped files parse and match their URDFs; every kind of bad
// file is rejected with a message naming the file, the line, the key and the value.

#include "sim/model/vehicle_config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {
namespace {

const std::filesystem::path kUrdfDir = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";

// A header that every inline test file shares (lines 1-4), then the given text.
std::string with_rotors(const std::string& rest = "") {
  return "model: pelican_arm.urdf\n"
         "rotors:\n"
         "  - {link: rotor_1, spin: ccw}\n"
         "  - {link: rotor_2, spin: cw}\n" +
         rest;
}

VehicleConfig parse(const std::string& text) {
  return parse_vehicle_config(text, kUrdfDir / "inline.yaml");
}

// The VehicleConfigError message of parsing `text` (and checking it against pelican_arm.urdf
// when `check`), or "" if nothing was thrown.
std::string rejection_of(const std::string& text, bool check = false) {
  try {
    const VehicleConfig config = parse(text);
    if (check) check_vehicle_config(config, parse_urdf_file(kUrdfDir / "pelican_arm.urdf"));
  } catch (const VehicleConfigError& error) {
    return error.what();
  }
  return "";
}

testing::AssertionResult contains(const std::string& message, const std::string& expected) {
  if (message.find(expected) != std::string::npos) return testing::AssertionSuccess();
  return testing::AssertionFailure()
         << "\"" << message << "\" does not contain \"" << expected << "\"";
}

const std::string kInline = (kUrdfDir / "inline.yaml").string();

TEST(VehicleConfig, ShippedFilesParseAndMatchTheirUrdfs) {
  for (const char* name : {"pelican", "pelican_pendulum", "pelican_arm", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const VehicleConfig config = load_vehicle_config(kUrdfDir / (std::string(name) + ".yaml"));
    EXPECT_EQ(config.model_path, kUrdfDir / (std::string(name) + ".urdf"));
    ASSERT_EQ(config.rotors.size(), 4u);
    const SpinDirection expected_spin[4] = {
        SpinDirection::counter_clockwise, SpinDirection::clockwise,
        SpinDirection::counter_clockwise, SpinDirection::clockwise};
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(config.rotors[i].link, "rotor_" + std::to_string(i + 1));
      EXPECT_EQ(config.rotors[i].spin, expected_spin[i]);
      EXPECT_EQ(config.rotors[i].thrust_coeff_Ns2, 1.8e-5);  // paper, Section 7.1
      EXPECT_EQ(config.rotors[i].drag_coeff_Nms2, 8.0e-7);
      EXPECT_EQ(config.rotors[i].max_speed_radps, 838.0);  // RotorS pelican.xacro
      EXPECT_EQ(config.rotors[i].time_constant_up_s, 0.0125);
      EXPECT_EQ(config.rotors[i].time_constant_down_s, 0.025);
    }
    const bool arm = std::string(name).find("arm") != std::string::npos;
    EXPECT_EQ(config.servos.size(), arm ? 5u : 0u);
    EXPECT_NO_THROW(check_vehicle_config(config, parse_urdf_file(config.model_path)));
  }
}

TEST(VehicleConfig, ArmServosCarryTheDatasheetLimits) {
  const VehicleConfig config = load_vehicle_config(kUrdfDir / "pelican_arm.yaml");
  ASSERT_EQ(config.servos.size(), 5u);
  EXPECT_EQ(config.servos[1].joint, "arm_joint_2");
  EXPECT_DOUBLE_EQ(config.servos[1].effort_limit, 3.8);  // XM430-W350, 11.1 V
  EXPECT_NEAR(config.servos[1].velocity_limit, 43.0 * 2.0 * M_PI / 60.0, 1e-12);
  EXPECT_DOUBLE_EQ(config.servos[0].effort_limit, 1.4);  // XL430-W250, 11.1 V
  EXPECT_NEAR(config.servos[0].velocity_limit, 57.0 * 2.0 * M_PI / 60.0, 1e-12);
  EXPECT_EQ(config.servos[4].joint, "finger_right_joint");
  EXPECT_EQ(config.servo_locations[0].line, 21);
}

TEST(VehicleConfig, RotorDefaultsApplyAndEntriesOverrideThem) {
  const VehicleConfig config = parse(
      "rotor_defaults: {time_constant_up_s: 0.02, max_speed_radps: 900}\n"
      "rotors:\n"
      "  - {link: rotor_1, spin: ccw}\n"
      "  - {link: rotor_2, spin: cw, max_speed_radps: 700}\n");
  ASSERT_EQ(config.rotors.size(), 2u);
  EXPECT_EQ(config.rotors[0].time_constant_up_s, 0.02);
  EXPECT_EQ(config.rotors[0].max_speed_radps, 900.0);
  EXPECT_EQ(config.rotors[1].max_speed_radps, 700.0);
  EXPECT_EQ(config.rotors[1].time_constant_down_s, 0.025);  // RotorParams default
  EXPECT_TRUE(config.model_path.empty());
  EXPECT_EQ(config.rotor_locations[1].line, 4);
  EXPECT_EQ(config.rotor_locations[1].column, 5);
}

TEST(VehicleConfig, RejectsUnknownKeysWithTheirLocation) {
  const std::string top = rejection_of(with_rotors("rotor_default: {}\n"));
  EXPECT_TRUE(contains(top, kInline + ":5:1: rotor_default: unknown key"));
  EXPECT_TRUE(contains(top, "rotor_defaults"));  // lists what is allowed

  const std::string rotor = rejection_of("rotors:\n  - {link: rotor_1, spin: ccw, thrust: 2}\n");
  // An unknown key is reported where the key starts ("thrust" at column 32).
  EXPECT_TRUE(contains(rotor, ":2:32: rotors[0].thrust: unknown key"));

  const std::string servo = rejection_of(with_rotors(
      "servos:\n"
      "  - {joint: arm_joint_1, kp: 1, kd: 0.1, effort_limit: 1, velocity_limit: 1, ki: 3}\n"));
  EXPECT_TRUE(contains(servo, ":6:78: servos[0].ki: unknown key"));
}

TEST(VehicleConfig, RejectsDuplicateAndNonScalarKeysNamingBothLines) {
  const std::string twice = rejection_of(with_rotors("rotor_defaults: {}\nrotor_defaults: {}\n"));
  EXPECT_TRUE(contains(twice, kInline + ":6:1: key 'rotor_defaults': duplicate key: first given "
                                        "at line 5, again at line 6"))
      << twice;
  const std::string nested = rejection_of("rotors:\n  - {link: rotor_1, spin: ccw, spin: cw}\n");
  EXPECT_TRUE(contains(nested, "key 'rotors[0].spin': duplicate key: first given at line 2"))
      << nested;
  const std::string list_key = rejection_of("? [a, b]\n: 1\n");
  EXPECT_TRUE(contains(list_key, "a mapping key is a list: expected a name")) << list_key;
}

TEST(VehicleConfig, RejectsBadValuesNamingKeyAndValue) {
  EXPECT_TRUE(contains(rejection_of("rotors:\n  - {link: rotor_1, spin: up}\n"),
                       ":2:27: rotors[0].spin = 'up': expected 'ccw' or 'cw'"));
  EXPECT_TRUE(
      contains(rejection_of("rotors:\n  - {link: rotor_1, spin: cw, drag_coeff_Nms2: abc}\n"),
               ":2:48: rotors[0].drag_coeff_Nms2 = 'abc': expected a finite number"));
  EXPECT_TRUE(
      contains(rejection_of("rotors:\n  - {link: rotor_1, spin: cw, min_speed_radps: .nan}\n"),
               "rotors[0].min_speed_radps = '.nan': expected a finite number"));
  EXPECT_TRUE(contains(rejection_of("rotors:\n  - {link: [a, b], spin: cw}\n"),
                       "rotors[0].link = a sequence: expected a non-empty name"));
}

TEST(VehicleConfig, RangeErrorsPointAtTheOffendingField) {
  // The time constant is on line 4 of the entry, column 25.
  const std::string local = rejection_of(
      "rotors:\n"
      "  - link: rotor_1\n"
      "    spin: ccw\n"
      "    time_constant_up_s: -0.01\n");
  EXPECT_TRUE(contains(local, kInline + ":4:25: rotors[0].time_constant_up_s = -0.01"));
  EXPECT_TRUE(contains(local, "> 0"));

  // A bad default is reported where the default is written.
  const std::string from_default = rejection_of(
      "rotor_defaults:\n"
      "  min_speed_radps: 900\n"
      "rotors:\n"
      "  - {link: rotor_1, spin: ccw}\n");
  EXPECT_TRUE(contains(from_default, ":4:5: rotors[0].max_speed_radps = 838"));

  const std::string servo = rejection_of(with_rotors(
      "servos:\n"
      "  - {joint: arm_joint_1, kp: -1, kd: 0.1, effort_limit: 1, velocity_limit: 1}\n"));
  // A value out of range is reported where the value starts ("-1" at column 30).
  EXPECT_TRUE(contains(servo, ":6:30: servos[0].kp = -1: expected a finite value >= 0"));
}

TEST(VehicleConfig, RejectsMissingAndMalformedSections) {
  EXPECT_TRUE(contains(rejection_of("model: pelican.urdf\n"), "rotors: missing"));
  EXPECT_TRUE(contains(rejection_of("rotors: []\n"),
                       ":1:9: rotors = a sequence: expected a "
                       "non-empty sequence"));
  EXPECT_TRUE(contains(rejection_of("rotors:\n  - {spin: cw}\n"), ":2:5: rotors[0].link: missing"));
  EXPECT_TRUE(contains(rejection_of("rotors:\n  - {link: rotor_1}\n"), "rotors[0].spin: missing"));
  EXPECT_TRUE(contains(rejection_of("rotors:\n  - rotor_1\n"),
                       ":2:5: rotors[0] = 'rotor_1': expected a mapping"));
  EXPECT_TRUE(contains(rejection_of(with_rotors("servos:\n  - {joint: arm_joint_1, kp: 1}\n")),
                       ":6:5: servos[0].kd: missing"));
  EXPECT_TRUE(contains(rejection_of(with_rotors("servos: {joint: a}\n")),
                       "servos = a mapping: expected a sequence"));
  EXPECT_TRUE(contains(rejection_of("rotor_defaults: {link: rotor_1}\nrotors: []\n"),
                       "rotor_defaults.link"));
  EXPECT_TRUE(contains(rejection_of("- a\n- b\n"), "expected a mapping with the key rotors"));
}

TEST(VehicleConfig, ReportsYamlSyntaxErrorsWithTheirLine) {
  const std::string message = rejection_of("rotors:\n  - {link: rotor_1, spin: ccw\n");
  EXPECT_TRUE(contains(message, kInline + ":"));
  EXPECT_TRUE(contains(message, "YAML syntax error"));
}

TEST(VehicleConfig, ResolvesTheModelRelativeToTheFileAndRejectsAMissingOne) {
  EXPECT_EQ(parse(with_rotors()).model_path, kUrdfDir / "pelican_arm.urdf");
  const std::string message = rejection_of("model: no_such.urdf\nrotors: []\n");
  EXPECT_TRUE(contains(message, ":1:8: model = 'no_such.urdf': no such file"));
  EXPECT_TRUE(contains(message, (kUrdfDir / "no_such.urdf").string()));
}

TEST(VehicleConfig, ReportsAFileThatCannotBeOpened) {
  try {
    load_vehicle_config(kUrdfDir / "missing_vehicle.yaml");
    FAIL() << "no exception";
  } catch (const VehicleConfigError& error) {
    EXPECT_TRUE(contains(error.what(), "missing_vehicle.yaml: cannot open"));
  }
}

TEST(VehicleConfig, CheckRejectsRotorLinksTheModelLacks) {
  const std::string message =
      rejection_of(with_rotors("  - {link: rotor_5, spin: ccw}\n"), /*check=*/true);
  EXPECT_TRUE(contains(message, kInline + ":5:5: rotors[2].link = 'rotor_5': no such link in"));
  EXPECT_TRUE(contains(message, "pelican_arm.urdf"));
  EXPECT_TRUE(contains(rejection_of(with_rotors("  - {link: rotor_1, spin: ccw}\n"), true),
                       "rotors[2].link = 'rotor_1': used by an earlier rotor"));
}

TEST(VehicleConfig, CheckRejectsServoJointsThatAreMissingOrFixed) {
  const auto servo = [](const std::string& joint, double effort = 1.0, double velocity = 1.0) {
    return with_rotors("servos:\n  - {joint: " + joint +
                       ", kp: 1, kd: 0.1, effort_limit: " + std::to_string(effort) +
                       ", velocity_limit: " + std::to_string(velocity) + "}\n");
  };
  EXPECT_EQ(rejection_of(servo("arm_joint_2"), true), "");
  EXPECT_TRUE(contains(rejection_of(servo("arm_joint_9"), true),
                       ":6:5: servos[0].joint = 'arm_joint_9': no such joint in"));
  EXPECT_TRUE(contains(rejection_of(servo("rotor_1_joint"), true),
                       "servos[0].joint = 'rotor_1_joint': the joint is fixed in"));
  // arm_joint_2 is an XM430-W350: <limit effort="3.8" velocity="4.50...">.
  EXPECT_TRUE(contains(rejection_of(servo("arm_joint_2", 4.1), true),
                       "servos[0].effort_limit = 4.1: exceeds the <limit effort=\"3.8\"> of joint "
                       "'arm_joint_2'"));
  EXPECT_TRUE(contains(rejection_of(servo("arm_joint_2", 3.8, 4.82), true),
                       "servos[0].velocity_limit = 4.82: exceeds the <limit velocity="));
  const std::string twice = with_rotors(
      "servos:\n"
      "  - {joint: arm_joint_1, kp: 1, kd: 0.1, effort_limit: 1, velocity_limit: 1}\n"
      "  - {joint: arm_joint_1, kp: 1, kd: 0.1, effort_limit: 1, velocity_limit: 1}\n");
  EXPECT_TRUE(contains(rejection_of(twice, true),
                       ":7:5: servos[1].joint = 'arm_joint_1': used by an earlier servo"));
}

// A number as text that reads back to the same double.
std::string exact(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// Constants in the units people publish: per rpm², and fitted from a thrust/torque curve.
TEST(VehicleConfig, RotorConstantsInRpmUnitsAndCurvesConvertToSi) {
  const double rad_per_rpm = 2.0 * 3.14159265358979323846 / 60.0;
  const VehicleConfig rpm =
      parse(with_rotors("rotor_defaults:\n  thrust_coeff_N_per_rpm2: 3.16e-10\n"
                        "  drag_coeff_Nm_per_rpm2: 7.94e-12\n  max_speed_rpm: 21702.6\n"
                        "  min_speed_rpm: 1000\n"));
  EXPECT_NEAR(rpm.rotors[0].thrust_coeff_Ns2, 3.16e-10 / (rad_per_rpm * rad_per_rpm), 1e-20);
  EXPECT_NEAR(rpm.rotors[1].drag_coeff_Nms2, 7.94e-12 / (rad_per_rpm * rad_per_rpm), 1e-22);
  EXPECT_NEAR(rpm.rotors[0].max_speed_radps, 21702.6 * rad_per_rpm, 1e-9);
  EXPECT_NEAR(rpm.rotors[0].min_speed_radps, 1000 * rad_per_rpm, 1e-9);
  // A curve T = k w² sampled at three speeds (in rpm) gives k back; a non-quadratic one is refused.
  const double k = 2e-5, w1 = 3000 * rad_per_rpm, w2 = 6000 * rad_per_rpm;
  const std::string curve = "    thrust_curve: {speed_rpm: [0, 3000, 6000], thrust_N: [0, " +
                            exact(k * w1 * w1) + ", " + exact(k * w2 * w2) + "]}\n";
  const VehicleConfig fitted = parse(
      "model: pelican_arm.urdf\nrotors:\n  - link: rotor_1\n"
      "    spin: ccw\n" +
      curve);
  EXPECT_NEAR(fitted.rotors[0].thrust_coeff_Ns2, k, 1e-9 * k);
  EXPECT_TRUE(contains(rejection_of(with_rotors("rotor_defaults:\n  torque_curve: {speed_radps: "
                                                "[100, 200, 300], torque_Nm: [1, 1, 1]}\n")),
                       "not quadratic in the speed"));
  EXPECT_TRUE(contains(rejection_of(with_rotors("rotor_defaults:\n  thrust_curve: {speed_radps: "
                                                "[100, 200], thrust_N: [1]}\n")),
                       "1 values: expected the same number"));
}

TEST(VehicleConfig, RejectsTheSameQuantityGivenInTwoUnits) {
  EXPECT_TRUE(contains(
      rejection_of(with_rotors("rotor_defaults: {thrust_coeff_Ns2: 1e-5, "
                               "thrust_coeff_N_per_rpm2: 1e-10}\n")),
      "rotor_defaults.thrust_coeff_N_per_rpm2 and rotor_defaults.thrust_coeff_Ns2 give the same "
      "quantity"));
  EXPECT_TRUE(contains(rejection_of(with_rotors("rotor_defaults: {max_speed_radps: 800, "
                                                "max_speed_rpm: 8000}\n")),
                       "give the same quantity"));
  // Defaults in one unit, an entry in another: the entry wins.
  const VehicleConfig mixed = parse(
      "model: pelican_arm.urdf\nrotor_defaults: {max_speed_radps: 800}\nrotors:\n"
      "  - {link: rotor_1, spin: ccw, max_speed_rpm: 6000}\n");
  EXPECT_NEAR(mixed.rotors[0].max_speed_radps, 6000 * 2.0 * 3.14159265358979323846 / 60.0, 1e-9);
}

TEST(VehicleConfig, HubIsTheLinkOriginOrItsInertialOrigin) {
  EXPECT_EQ(parse(with_rotors()).rotors[0].hub, RotorHub::link_origin);
  EXPECT_EQ(parse(with_rotors("rotor_defaults: {hub: inertial_origin}\n")).rotors[1].hub,
            RotorHub::inertial_origin);
  EXPECT_TRUE(contains(rejection_of(with_rotors("rotor_defaults: {hub: centre}\n")),
                       "rotor_defaults.hub = 'centre': expected 'link_origin'"));
}

TEST(VehicleConfig, ShippedArmFilesDeclareTheArmAndItsGripper) {
  for (const char* name : {"pelican_arm", "pelican_arm_pendulum"}) {
    SCOPED_TRACE(name);
    const VehicleConfig config = load_vehicle_config(kUrdfDir / (std::string(name) + ".yaml"));
    ASSERT_EQ(config.arms.size(), 1u);
    const ArmConfig& arm = config.arms[0];
    EXPECT_EQ(arm.joints, (std::vector<std::string>{"arm_joint_1", "arm_joint_2", "arm_joint_3"}));
    EXPECT_EQ(arm.tool_link, "arm_link_3");
    // Finger joints 0.0805 m below joint 3, the finger domes 0.025 m below the finger frames.
    EXPECT_NEAR(arm.tool_point_m.z(), -(0.0805 + 0.025), 1e-12);
    ASSERT_TRUE(arm.gripper.has_value());
    EXPECT_EQ(arm.gripper->finger_joints,
              (std::vector<std::string>{"finger_left_joint", "finger_right_joint"}));
    EXPECT_NO_THROW(check_vehicle_config(config, parse_urdf_file(config.model_path)));
  }
}

TEST(VehicleConfig, CheckRejectsArmsTheModelCannotCarry) {
  const std::string servos =
      "servos:\n"
      "  - {joint: arm_joint_1, kp: 1, kd: 0.1, effort_limit: 1, velocity_limit: 1}\n"
      "  - {joint: arm_joint_2, kp: 1, kd: 0.1, effort_limit: 1, velocity_limit: 1}\n";
  const auto arm = [&](const std::string& body) {
    return rejection_of(with_rotors(servos + "arms:\n  - " + body + "\n"), true);
  };
  EXPECT_EQ(arm("{joints: [arm_joint_1, arm_joint_2], tool_point_m: [0, 0, -0.1]}"), "");
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1, arm_joint_3], tool_point_m: [0, 0, 0]}"),
                       "arms[0].joints[1] = 'arm_joint_3': has no servo"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1, elbow], tool_point_m: [0, 0, 0]}"),
                       "arms[0].joints[1] = 'elbow': no such joint"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0]}"),
                       "arms[0].tool_point_m: 2 numbers: expected 3"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0, 0], tool_link: hand}"),
                       "arms[0].tool_link = 'hand': no such link"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0, 0], home: [0, 1]}"),
                       "arms[0].home: 2 values for 1 joints"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0, 0], gripper: "
                           "{finger_joints: [arm_joint_2, finger_right_joint]}}"),
                       "finger_joints[0] = 'arm_joint_2': the joint is revolute"));
  EXPECT_TRUE(contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0, 0], gripper: "
                           "{finger_joints: [finger_left_joint]}}"),
                       "finger_joints: 1 joints: expected two"));
  EXPECT_TRUE(
      contains(arm("{joints: [arm_joint_1], tool_point_m: [0, 0, 0], gripper: "
                   "{finger_joints: [finger_left_joint, finger_right_joint], open_m: 0.5}}"),
               "open_m = 0.5: outside the limits"));
}

}  // namespace
}  // namespace aerowrench::sim
