// Faults injected into the Bullet co-simulation (runtime/faults/, runtime/fault_injection.hpp) and
// what the runtime's detectors report (runtime/fault_detection.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "runtime/co_simulation.hpp"
#include "runtime/faults/noise_burst.hpp"
#include "runtime/faults/rotor_thrust_loss.hpp"
#include "runtime/faults/sensor_dropout.hpp"
#include "runtime/faults/sensor_freeze.hpp"
#include "runtime/faults/servo_stall.hpp"
#include "runtime/sensor_suite.hpp"
#include "sim/aero/disturbance_profiles.hpp"
#include "sim/model/vehicle_config.hpp"

namespace aerowrench::runtime {
namespace {

const std::filesystem::path kUrdf = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf";
const Eigen::Vector3d kHover(0.0, 0.0, 1.0);

CoSimulationConfig hover_config(const std::string& model) {
  CoSimulationConfig config;
  config.urdf_path = kUrdf / (model + ".urdf");
  config.vehicle_path = kUrdf / (model + ".yaml");
  config.initial_position_W_m = kHover;
  config.fault_sensors.noise_free = true;
  return config;
}

std::vector<LogRow> fly(CoSimulation& co_simulation, double duration_s, RunStatus& status) {
  std::vector<LogRow> rows;
  status = co_simulation.run(
      duration_s,
      [](double) {
        ReferenceWorld r;
        r.p_W_m = kHover;
        return r;
      },
      [&](const LogRow& row) { rows.push_back(row); });
  return rows;
}

std::shared_ptr<RotorThrustLoss> rotor_loss(int rotor, double remaining, double start_s) {
  auto f = std::make_shared<RotorThrustLoss>();
  f->rotor = rotor;
  f->remaining_fraction = remaining;
  f->start_s = start_s;
  return f;
}

template <class Fault>
std::shared_ptr<Fault> sensor_fault(FaultSensor sensor, double start_s, double duration_s) {
  auto f = std::make_shared<Fault>();
  f->sensor = sensor;
  f->start_s = start_s;
  f->end_s = start_s + duration_s;
  return f;
}

std::shared_ptr<ServoStall> stall(std::string joint, double start_s, double end_s) {
  auto f = std::make_shared<ServoStall>();
  f->joint = std::move(joint);
  f->start_s = start_s;
  f->end_s = end_s;
  return f;
}

// No event of `kind` before start_s (with ideal sensors a symmetric hover keeps the attitude
// bit-identical, which the freeze detector rightly flags: other kinds are not checked).
void expect_no_event_before(const RunStatus& status, double start_s, DetectorKind kind) {
  for (const FaultEvent& e : status.fault_events) {
    if (e.kind == kind) {
      EXPECT_GE(e.t_s, start_s - 1e-9) << "false alarm: " << to_string(e.kind) << " " << e.target
                                       << " at " << e.t_s << " s: " << e.message;
    }
  }
}

// Rotor 1 (back, r = (−l, 0, 0) in the paper body frame) keeps 70 % of its thrust from t = 2 s:
// the lost 0.3·ρ_u·w₁² pushes down at the back, τ = r × (0, 0, ΔT) = (0, l·ΔT, 0) (paper, y
// right). Ideal sensors; the compensating controller holds the hover.
TEST(CoSimulationFaults, RotorThrustLossIsEstimatedAsTheLostThrustMomentAndDetected) {
  CoSimulationConfig config = hover_config("pelican");
  config.faults = {rotor_loss(1, 0.7, 2.0)};
  CoSimulation co_simulation(config, {});
  RunStatus status;
  const std::vector<LogRow> rows = fly(co_simulation, 8.0, status);
  ASSERT_EQ(status.status, "ok") << status.reason;

  const double rho = sim::load_vehicle_config(config.vehicle_path).rotors[0].thrust_coeff_Ns2;
  const double l = config.controller.nominal.arm_length_m;
  double w1_squared = 0.0, tau_x = 0.0, tau_y = 0.0, max_error_m = 0.0;
  int n = 0;
  for (const LogRow& r : rows) {
    if (r.t_s >= 2.0) max_error_m = std::max(max_error_m, r.e_p_norm_m);
    if (r.t_s < 7.0) continue;
    w1_squared += r.rotor_applied_radps[0] * r.rotor_applied_radps[0];
    tau_x += r.estimate_paper[3];
    tau_y += r.estimate_paper[4];
    ++n;
  }
  ASSERT_GT(n, 50);
  const double expected_tau_y = 0.3 * rho * (w1_squared / n) * l;
  EXPECT_NEAR(tau_y / n, expected_tau_y, 0.10 * expected_tau_y);
  EXPECT_LT(std::abs(tau_x / n), 0.10 * expected_tau_y);
  // The compensated vehicle stays within 10 cm of the hover point through the fault.
  EXPECT_LT(max_error_m, 0.10);

  ASSERT_EQ(status.faults.size(), 1u);
  const FaultRecord& record = status.faults[0];
  EXPECT_TRUE(record.detected) << record.detector;
  EXPECT_GE(record.detected_at_s, 2.0);
  EXPECT_LT(record.detected_at_s, 2.5);  // the estimator (ω_n = 7 rad/s) needs ~0.2 s
  expect_no_event_before(status, 2.0, DetectorKind::rotor_thrust_loss);
  std::printf(
      "rotor 1 at 0.7: tau_y %.4f N m (expected %.4f), tau_x %.4f, max |e_p| %.4f m, "
      "detected at %.3f s: %s\n",
      tau_y / n, expected_tau_y, tau_x / n, max_error_m, record.detected_at_s,
      record.detector.c_str());
}

// A slow yaw torque keeps the attitude changing: the IMU's truth is never bit-identical twice.
TEST(CoSimulationFaults, DropoutAndFreezeOfIdealSensorsAreDetected) {
  CoSimulationConfig config = hover_config("pelican");
  sim::SinusoidalWrenchParams wobble;
  wobble.torque_amplitude_W_Nm = Eigen::Vector3d(0.0, 0.0, 0.01);
  wobble.frequency_hz = 0.5;
  wobble.phase_rad = 0.5 * M_PI;  // full torque from t = 0
  std::vector<std::unique_ptr<sim::Disturbance>> disturbances;
  disturbances.push_back(std::make_unique<sim::SinusoidalWrench>(wobble));
  const FaultDetectionParams p;
  const double T = config.controller.period_s;
  config.faults = {sensor_fault<SensorDropout>(FaultSensor::motion_capture, 1.0, 0.3),
                   sensor_fault<SensorFreeze>(FaultSensor::imu, 2.0, 0.3)};
  CoSimulation co_simulation(config, std::move(disturbances));
  RunStatus status;
  fly(co_simulation, 3.0, status);
  ASSERT_EQ(status.status, "ok") << status.reason;
  ASSERT_EQ(status.faults.size(), 2u);
  const FaultRecord &dropout = status.faults[0], &freeze = status.faults[1];
  EXPECT_TRUE(dropout.detected);
  EXPECT_GE(dropout.detected_at_s, 1.0 - 1e-9);
  EXPECT_LE(dropout.detected_at_s, 1.0 + (p.dropout_periods + 1) * T + 1e-9);
  EXPECT_TRUE(freeze.detected);
  EXPECT_GE(freeze.detected_at_s, 2.0 - 1e-9);
  EXPECT_LE(freeze.detected_at_s, 2.0 + (p.freeze_periods + 1) * T + 1e-9);
  expect_no_event_before(status, 1.0, DetectorKind::sensor_dropout);
  expect_no_event_before(status, 2.0, DetectorKind::sensor_freeze);
}

// A stalled servo holds the position it had; with the arm holding its pose it is not commanded
// to move, so the stall is not detectable and is reported so.
TEST(CoSimulationFaults, AStalledServoHoldsItsPosition) {
  CoSimulationConfig config = hover_config("pelican_arm");
  config.faults = {stall("arm_joint_2", 1.0, 3.0)};
  CoSimulation co_simulation(config, {});
  const auto& names = co_simulation.logged_joint_names();
  const auto joint = std::find(names.begin(), names.end(), "arm_joint_2") - names.begin();
  RunStatus status;
  const std::vector<LogRow> rows = fly(co_simulation, 3.5, status);
  ASSERT_EQ(status.status, "ok") << status.reason;
  double q_start = std::nan(""), max_dq = 0.0;
  for (const LogRow& r : rows) {
    if (r.t_s < 1.0 - 1e-9 || r.t_s > 3.0) continue;
    if (std::isnan(q_start)) q_start = r.joint_q[joint];
    max_dq = std::max(max_dq, std::abs(r.joint_q[joint] - q_start));
  }
  EXPECT_LT(max_dq, 1e-3);
  ASSERT_EQ(status.faults.size(), 1u);
  EXPECT_FALSE(status.faults[0].detected);
}

TEST(CoSimulationFaults, UnknownRotorOrJointIsAnErrorListingTheValidOnes) {
  CoSimulationConfig config = hover_config("pelican_arm");
  config.faults = {rotor_loss(5, 0.5, 1.0)};
  try {
    CoSimulation co_simulation(config, {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faults[0].rotor = 5: expected 1..4"), std::string::npos)
        << e.what();
  }
  config.faults = {stall("elbow", 1.0, 2.0)};
  try {
    CoSimulation co_simulation(config, {});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("arm_joint_1, arm_joint_2"), std::string::npos)
        << e.what();
  }
}

TEST(CoSimulationFaults, ANoiseBurstRunIsBitIdenticalAndDetected) {
  auto run = [] {
    CoSimulationConfig config = hover_config("pelican");
    config.fault_sensors = SensorSuiteParams{};
    config.fault_seed = 5;
    auto burst = sensor_fault<NoiseBurst>(FaultSensor::imu, 1.0, 0.5);
    burst->noise_scale = 8.0;
    config.faults = {burst};
    CoSimulation co_simulation(config, {}, std::make_unique<SensorSuite>(config.fault_sensors, 5));
    RunStatus status;
    std::vector<LogRow> rows = fly(co_simulation, 2.0, status);
    return std::pair{rows, status};
  };
  const auto [a, status] = run();
  const auto [b, unused] = run();
  ASSERT_EQ(status.status, "ok") << status.reason;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(a[i].p_W_m.data(), b[i].p_W_m.data(), 3 * sizeof(double)), 0) << i;
    ASSERT_EQ(
        std::memcmp(a[i].estimate_paper.data(), b[i].estimate_paper.data(), 6 * sizeof(double)), 0)
        << i;
  }
  ASSERT_EQ(status.faults.size(), 1u);
  EXPECT_TRUE(status.faults[0].detected);
  EXPECT_GE(status.faults[0].detected_at_s, 1.0 - 1e-9);
  EXPECT_LE(status.faults[0].detected_at_s, 1.1);
  for (DetectorKind kind : {DetectorKind::noise_burst, DetectorKind::sensor_freeze,
                            DetectorKind::sensor_dropout, DetectorKind::rotor_thrust_loss}) {
    expect_no_event_before(status, 1.0, kind);
  }
}

}  // namespace
}  // namespace aerowrench::runtime
