#include "experiment/faults_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "runtime/faults/noise_burst.hpp"
#include "runtime/faults/rotor_thrust_loss.hpp"
#include "runtime/faults/sensor_dropout.hpp"
#include "runtime/faults/sensor_freeze.hpp"
#include "runtime/faults/servo_stall.hpp"

namespace aerowrench::experiment {
namespace {

using runtime::FaultSensor;

// The fault as its type (throws std::bad_cast when it is another).
template <class Fault>
const Fault& as(const std::shared_ptr<const runtime::Fault>& f) {
  return dynamic_cast<const Fault&>(*f);
}

const std::filesystem::path kSource(AEROWRENCH_SOURCE_DIR);
const std::filesystem::path kFile = kSource / "experiments" / "faults" / "test.yaml";

Scenario parse_with_faults(const std::string& faults, const std::string& urdf = "pelican_arm") {
  return parse_scenario("name: t\nrobot:\n  urdf: ../../urdf/" + urdf +
                            ".urdf\ntrajectory:\n  segments:\n    - {type: hover, duration_s: "
                            "1.0}\n" +
                            faults,
                        kFile);
}

std::string error_of(const std::string& faults, const std::string& urdf = "pelican_arm") {
  try {
    parse_with_faults(faults, urdf);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FaultsSpec, ReadsEveryKind) {
  const Scenario s = parse_with_faults(R"(faults:
  - {kind: rotor_thrust_loss, rotor: 3, remaining_fraction: 0.25, start_s: 1.5}
  - {kind: rotor_thrust_loss, rotor: 1, remaining_fraction: 0.0, start_s: 2.0, end_s: 2.5}
  - {kind: sensor_dropout, sensor: imu, start_s: 1.0, duration_s: 0.5}
  - {kind: sensor_freeze, sensor: motion_capture, start_s: 2.0, duration_s: 0.25}
  - {kind: noise_burst, sensor: imu, start_s: 3.0, duration_s: 1.0, noise_scale: 4.0}
  - {kind: servo_stall, joint: arm_joint_3, start_s: 0.5, duration_s: 2.0}
fault_detection:
  dropout_periods: 4
  rotor_lost_thrust_N: 0.8
)");
  const auto& f = s.sim.faults;
  ASSERT_EQ(f.size(), 6u);
  EXPECT_EQ(f[0]->kind(), "rotor_thrust_loss");
  EXPECT_EQ(as<runtime::RotorThrustLoss>(f[0]).rotor, 3);
  EXPECT_DOUBLE_EQ(as<runtime::RotorThrustLoss>(f[0]).remaining_fraction, 0.25);
  EXPECT_TRUE(std::isinf(f[0]->end_s));
  EXPECT_DOUBLE_EQ(f[1]->end_s, 2.5);
  EXPECT_EQ(f[2]->kind(), "sensor_dropout");
  EXPECT_EQ(as<runtime::SensorDropout>(f[2]).sensor, FaultSensor::imu);
  EXPECT_DOUBLE_EQ(f[2]->end_s, 1.5);
  EXPECT_EQ(f[3]->kind(), "sensor_freeze");
  EXPECT_EQ(as<runtime::SensorFreeze>(f[3]).sensor, FaultSensor::motion_capture);
  EXPECT_EQ(f[4]->kind(), "noise_burst");
  EXPECT_DOUBLE_EQ(as<runtime::NoiseBurst>(f[4]).noise_scale, 4.0);
  EXPECT_EQ(f[5]->kind(), "servo_stall");
  EXPECT_EQ(as<runtime::ServoStall>(f[5]).joint, "arm_joint_3");
  EXPECT_DOUBLE_EQ(f[5]->end_s, 2.5);
  EXPECT_EQ(s.sim.fault_detection.dropout_periods, 4);
  EXPECT_DOUBLE_EQ(s.sim.fault_detection.rotor_lost_thrust_N, 0.8);
  EXPECT_EQ(s.sim.fault_detection.freeze_periods, runtime::FaultDetectionParams{}.freeze_periods);
}

TEST(FaultsSpec, BadEntriesNameTheFileKeyValueAndWhatWasExpected) {
  const std::string file = kFile.string();
  struct Case {
    std::string faults, fragment;
  };
  const std::vector<Case> cases{
      {"faults:\n  - {kind: sensor_dropout, sensor: imu, start_s: 1.0, duration_s: 0.5, "
       "remaining_fraction: 0.5}\n",
       "key 'faults[0].remaining_fraction': unknown key"},
      {"faults:\n  - {kind: sensor_freeze, sensor: imu, start_s: 1.0}\n",
       "key 'faults[0].duration_s'"},
      {"faults:\n  - {kind: rotor_thrust_loss, rotor: 1, remaining_fraction: 0.5, start_s: 2.0, "
       "end_s: 1.0}\n",
       "faults[0].end_s = 1.000000: expected a time after start_s = 2.000000 s"},
      {"faults:\n  - {kind: rotor_thrust_loss, rotor: 0, remaining_fraction: 0.5, start_s: 2.0}\n",
       "key 'faults[0].rotor': 0: expected 1..4"},
      {"faults:\n  - {kind: noise_burst, sensor: imu, start_s: 1.0, duration_s: 1.0, "
       "noise_scale: 0.5}\n",
       "faults[0].noise_scale = 0.5: expected"},
      {"faults:\n  - {kind: sensor_dropout, sensor: mocap, start_s: -1.0, duration_s: 1.0}\n",
       "key 'faults[0].start_s': -1: expected a value >= 0"},
      {"faults:\n  - {kind: servo_stall, joint: arm_joint_9, start_s: 1.0, duration_s: 1.0}\n",
       "(servos: arm_joint_1, arm_joint_2, arm_joint_3, finger_left_joint, finger_right_joint); "
       "did you mean 'arm_joint_1'?"},
      {"fault_detection:\n  dropout_period: 3\n", "did you mean 'dropout_periods'?"},
      {"fault_detection:\n  noise_hits: 0\n", "fault_detection.noise_hits = 0: expected"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.faults);
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find(c.fragment), std::string::npos) << "for\n"
                                                           << c.faults << "got: " << message;
  }
}

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The shipped example: rotor 1 at 70 % from t = 5 s in hover, default sensors.
TEST(FaultsRun, RotorLossExampleIsDetectedAndTheVehicleSurvives) {
  const auto out = std::filesystem::temp_directory_path() / "aerowrench_faults_rotor_loss";
  std::filesystem::remove_all(out);
  RunOptions options;
  options.out_dir = out;
  const RunOutcome outcome =
      run_scenario(load_scenario(kSource / "experiments" / "faults" / "rotor_loss.yaml"), options);
  const nlohmann::json j = read_json(out / "summary.json");
  EXPECT_EQ(j["status"], "ok") << j["reason"];
  ASSERT_EQ(j["faults"].size(), 1u);
  const nlohmann::json& f = j["faults"][0];
  EXPECT_EQ(f["kind"], "rotor_thrust_loss");
  EXPECT_EQ(f["target"], "rotor 1");
  EXPECT_TRUE(f["end_s"].is_null());
  EXPECT_TRUE(f["detected"].get<bool>()) << f["detector"];
  EXPECT_GE(f["detected_at_s"].get<double>(), 5.0);
  EXPECT_LT(f["detected_at_s"].get<double>(), 5.5);
  for (const auto& e : j["fault_events"]) {
    EXPECT_GE(e["t_s"].get<double>(), 5.0) << "false alarm: " << e.dump();
  }
  // Settled after the fault (from t = 8 s): within 2 cm of the hover point on average.
  EXPECT_LT(outcome.metrics.mean_position_error_m, 0.02);
  std::filesystem::remove_all(out);
}

// The shipped servo stall: arm_joint_2 held from t = 3 s for 2 s while the arm is told to swing.
TEST(FaultsRun, ServoStallExampleIsDetectedAndTheJointDoesNotMove) {
  const auto out = std::filesystem::temp_directory_path() / "aerowrench_faults_servo_stall";
  std::filesystem::remove_all(out);
  RunOptions options;
  options.out_dir = out;
  run_scenario(load_scenario(kSource / "experiments" / "faults" / "servo_stall.yaml"), options);
  const nlohmann::json j = read_json(out / "summary.json");
  EXPECT_EQ(j["status"], "ok") << j["reason"];
  ASSERT_EQ(j["faults"].size(), 1u);
  const nlohmann::json& f = j["faults"][0];
  EXPECT_EQ(f["target"], "arm_joint_2");
  EXPECT_TRUE(f["detected"].get<bool>()) << f["detector"];
  EXPECT_GE(f["detected_at_s"].get<double>(), 3.0);
  EXPECT_LE(f["detected_at_s"].get<double>(), 5.0);

  std::ifstream log(out / "log.csv");
  std::string line;
  ASSERT_TRUE(std::getline(log, line));
  std::vector<std::string> header;
  for (std::stringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const auto column = std::find(header.begin(), header.end(), "q_arm_joint_2") - header.begin();
  ASSERT_LT(column, static_cast<long>(header.size()));
  double q_start = std::nan(""), max_dq = 0.0;
  while (std::getline(log, line)) {
    std::vector<double> values;
    for (std::stringstream cells(line); std::getline(cells, line, ',');) {
      values.push_back(std::strtod(line.c_str(), nullptr));
    }
    const double t = values[0];
    if (t < 3.0 - 1e-9 || t > 5.0 - 1e-9) continue;
    if (std::isnan(q_start)) q_start = values[column];
    max_dq = std::max(max_dq, std::abs(values[column] - q_start));
  }
  // The stalled servo holds its set point with its PD (kp = 10 × 3 N m/rad here) against the
  // load of the hovering vehicle and its pendulum: |Δq| ≤ Δτ/kp, a few mrad (measured 3.0 mrad);
  // the still hover of co_simulation_faults_test.cpp stays below 1 mrad.
  EXPECT_LT(max_dq, 5e-3);
  std::printf("servo stall: max |dq| %.5f rad during the stall\n", max_dq);
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace aerowrench::experiment
