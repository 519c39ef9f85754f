#include "runtime/fault_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/fault_injection.hpp"
#include "runtime/faults/noise_burst.hpp"
#include "runtime/faults/servo_stall.hpp"
#include "runtime/sensor_suite.hpp"

namespace aerowrench::runtime {
namespace {

constexpr double kT = 0.01;  // control period [s]
constexpr double kL = 0.21;  // arm length [m]

BodyStateWorld moving_state(double t_s) {
  BodyStateWorld s;
  s.p_W_m = Vec3(0.3 * t_s, 0.1 * std::sin(t_s), 1.0);
  s.v_W_mps = Vec3(0.3, 0.1 * std::cos(t_s), 0.0);
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * t_s, Vec3::UnitZ()));
  s.omega_W_radps = Vec3(0.0, 0.0, 0.2);
  return s;
}

FaultDetector detector(const FaultDetectionParams& p = {}) {
  // The Pelican's "+" (paper body frame): rotor 1 back, 2 left, 3 front, 4 right at kL.
  const std::vector<Eigen::Vector2d> hubs = {{-kL, 0.0}, {0.0, -kL}, {kL, 0.0}, {0.0, kL}};
  return FaultDetector(p, kT, nominal_sensor_noise(SensorSuiteParams{}), hubs, {"arm_joint_2"});
}

std::shared_ptr<ServoStall> stall_of(std::string joint, double start_s, double end_s) {
  auto f = std::make_shared<ServoStall>();
  f->joint = std::move(joint);
  f->start_s = start_s;
  f->end_s = end_s;
  return f;
}

// Noisy samples from the real sensor models, with `edit` applied per period.
template <class Edit>
FaultDetector run_sensors(int periods, Edit edit, std::uint64_t seed = 1) {
  FaultDetector d = detector();
  SensorSuite sensors(SensorSuiteParams{}, seed);
  BodyStateWorld last;
  for (int k = 0; k < periods; ++k) {
    const double t = k * kT;
    BodyStateWorld y = sensors.measure(t, moving_state(t));
    SampleFreshness fresh;
    edit(k, y, last, fresh);
    d.observe_sample(t, y, fresh);
    last = y;
  }
  return d;
}

TEST(FaultDetector, NoAlarmOnTenSecondsOfNominalNoise) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FaultDetector d = run_sensors(
        1000, [](int, BodyStateWorld&, const BodyStateWorld&, SampleFreshness&) {}, seed);
    EXPECT_TRUE(d.events().empty()) << "seed " << seed << ": " << d.events().front().message;
  }
}

TEST(FaultDetector, DropoutIsDetectedWithinNPlusOnePeriodsAndNotBefore) {
  const FaultDetectionParams p;
  const FaultDetector d = run_sensors(
      100, [](int k, BodyStateWorld& y, const BodyStateWorld& last, SampleFreshness& fresh) {
        if (k >= 50 && k < 60) {
          y.p_W_m = last.p_W_m;
          y.v_W_mps = last.v_W_mps;
          fresh.motion_capture = false;
        }
      });
  ASSERT_EQ(d.events().size(), 1u);
  const FaultEvent& e = d.events()[0];
  EXPECT_EQ(e.kind, DetectorKind::sensor_dropout);
  EXPECT_EQ(e.target, "motion_capture");
  EXPECT_GE(e.t_s, 0.50 - 1e-9);
  EXPECT_LE(e.t_s, 0.50 + (p.dropout_periods + 1) * kT + 1e-9);
}

TEST(FaultDetector, FreezeIsDetectedAfterFreezePeriodsIdenticalSamples) {
  const FaultDetectionParams p;
  const FaultDetector d =
      run_sensors(100, [](int k, BodyStateWorld& y, const BodyStateWorld& last, SampleFreshness&) {
        if (k >= 50 && k < 70) {
          y.q_W_B = last.q_W_B;
          y.omega_W_radps = last.omega_W_radps;
        }
      });
  ASSERT_GE(d.events().size(), 1u);
  const FaultEvent& e = d.events()[0];
  EXPECT_EQ(e.kind, DetectorKind::sensor_freeze);
  EXPECT_EQ(e.target, "imu");
  EXPECT_NEAR(e.t_s, 0.50 + (p.freeze_periods - 1) * kT, 1e-9);
  // The jump back to live data at the end is one innovation: not a noise burst.
  for (const FaultEvent& other : d.events()) EXPECT_NE(other.kind, DetectorKind::noise_burst);
}

TEST(FaultDetector, NoiseBurstOfScaleTenIsDetectedWithinItsFirstTenthOfASecond) {
  auto burst = std::make_shared<NoiseBurst>();
  burst->sensor = FaultSensor::motion_capture;
  burst->noise_scale = 10.0;
  burst->start_s = 5.0;
  burst->end_s = 5.5;
  FaultEffects faults({burst}, SensorSuiteParams{}, 11);
  const FaultDetector d =
      run_sensors(1000, [&](int k, BodyStateWorld& y, const BodyStateWorld&, SampleFreshness& f) {
        y = faults.apply_to_sample(k * kT, y, f);
      });
  ASSERT_GE(d.events().size(), 1u);
  const FaultEvent& e = d.events()[0];
  EXPECT_EQ(e.kind, DetectorKind::noise_burst);
  EXPECT_EQ(e.target, "motion_capture");
  EXPECT_GE(e.t_s, 5.0 - 1e-9);
  EXPECT_LE(e.t_s, 5.1);
}

TEST(FaultDetector, AMomentStepIsReadAsTheLostThrustOfTheRightRotor) {
  const FaultDetectionParams p;
  // A lost thrust ΔT at rotor 2 (left, r = (0, −l) in the paper body frame) is a downward force
  // there: τ = r × (0, 0, ΔT) = (−l·ΔT, 0, 0).
  for (const auto& [delta_T, detected] : {std::pair{1.0, true}, std::pair{0.2, false}}) {
    FaultDetector d = detector();
    const control::Vec3 offset(0.05, -0.02, 0.01);  // a constant unknown moment before
    for (int k = 0; k < 400; ++k) {
      control::Vec6 w = control::Vec6::Zero();
      w.tail<3>() = offset;
      if (k >= 200) w[3] += -kL * delta_T;
      d.observe_estimate(k * kT, w);
    }
    ASSERT_EQ(d.events().size(), detected ? 1u : 0u) << "ΔT = " << delta_T;
    if (!detected) continue;
    EXPECT_EQ(d.events()[0].target, "rotor 2");
    EXPECT_NEAR(d.events()[0].t_s, 2.0 + (p.rotor_periods - 1) * kT, 1e-9);
  }
}

TEST(FaultDetector, ServoStallIsATrackingErrorWithoutMotion) {
  const FaultDetectionParams p;
  FaultDetector d = detector();
  Eigen::VectorXd target(1), q(1), qd(1);
  target << 1.0;
  // Moving towards the target: no stall; then stuck at 0.5.
  for (int k = 0; k < 50; ++k) {
    q << 0.01 * k;
    qd << 1.0;
    d.observe_servos(k * kT, target, q, qd);
  }
  EXPECT_TRUE(d.events().empty());
  for (int k = 50; k < 80; ++k) {
    q << 0.5;
    qd << 0.0;
    d.observe_servos(k * kT, target, q, qd);
  }
  ASSERT_EQ(d.events().size(), 1u);
  EXPECT_EQ(d.events()[0].target, "arm_joint_2");
  EXPECT_NEAR(d.events()[0].t_s, 0.50 + (p.servo_periods - 1) * kT, 1e-9);
}

TEST(MatchFaults, AnEventBeforeTheStartIsNotTheFaultsDetection) {
  const auto stall = stall_of("arm_joint_2", 1.0, 2.0);
  const std::vector<FaultEvent> events{{DetectorKind::servo_stall, "arm_joint_2", 0.5, "early"},
                                       {DetectorKind::servo_stall, "arm_joint_1", 1.2, "other"},
                                       {DetectorKind::servo_stall, "arm_joint_2", 1.3, "this"}};
  const auto records = match_faults({stall}, events, FaultDetectionParams{});
  ASSERT_EQ(records.size(), 1u);
  EXPECT_TRUE(records[0].detected);
  EXPECT_DOUBLE_EQ(records[0].detected_at_s, 1.3);
  EXPECT_EQ(records[0].detector, "this");
  const auto none = match_faults({stall}, {}, FaultDetectionParams{});
  EXPECT_FALSE(none[0].detected);
  EXPECT_TRUE(std::isnan(none[0].detected_at_s));
}

TEST(FaultDetectionParams, ValidateNamesTheField) {
  FaultDetectionParams p;
  p.noise_window_periods = 1;
  p.noise_hits = 2;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fault_detection.noise_window_periods = 1"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aerowrench::runtime
