#include "runtime/fault_injection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "runtime/faults/noise_burst.hpp"
#include "runtime/faults/rotor_thrust_loss.hpp"
#include "runtime/faults/sensor_dropout.hpp"
#include "runtime/faults/sensor_freeze.hpp"

namespace aerowrench::runtime {
namespace {

template <class Fault>
std::shared_ptr<Fault> sensor_fault(FaultSensor sensor, double start_s, double end_s) {
  auto f = std::make_shared<Fault>();
  f->sensor = sensor;
  f->start_s = start_s;
  f->end_s = end_s;
  return f;
}

// A state that changes every call (a vehicle moving along x and turning).
BodyStateWorld moving_state(double t_s) {
  BodyStateWorld s;
  s.p_W_m = Vec3(0.3 * t_s, 0.0, 1.0);
  s.v_W_mps = Vec3(0.3, 0.0, 0.0);
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * t_s, Vec3::UnitZ()));
  s.omega_W_radps = Vec3(0.0, 0.0, 0.1);
  return s;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}

TEST(FaultEffects, DropoutHoldsTheLastValueAndMarksTheSensorStale) {
  FaultEffects faults({sensor_fault<SensorDropout>(FaultSensor::motion_capture, 0.05, 0.08)},
                      SensorSuiteParams{}, 1);
  SampleFreshness fresh;
  BodyStateWorld before;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.01 * k;
    const BodyStateWorld truth = moving_state(t);
    const BodyStateWorld out = faults.apply_to_sample(t, truth, fresh);
    if (k == 4) before = out;
    const bool in_fault = k >= 5 && k < 8;
    EXPECT_EQ(fresh.motion_capture, !in_fault) << "k = " << k;
    EXPECT_TRUE(fresh.imu);
    if (in_fault) {
      EXPECT_TRUE(same_bits(out.p_W_m, before.p_W_m)) << "k = " << k;
      EXPECT_TRUE(same_bits(out.v_W_mps, before.v_W_mps));
      EXPECT_NEAR(out.q_W_B.angularDistance(truth.q_W_B), 0.0, 0.0);  // the IMU passes
    } else {
      EXPECT_TRUE(same_bits(out.p_W_m, truth.p_W_m)) << "k = " << k;
    }
  }
}

TEST(FaultEffects, FreezeKeepsSendingTheLastValue) {
  FaultEffects faults({sensor_fault<SensorFreeze>(FaultSensor::imu, 0.05, 0.2)},
                      SensorSuiteParams{}, 1);
  SampleFreshness fresh;
  const BodyStateWorld held = faults.apply_to_sample(0.04, moving_state(0.04), fresh);
  for (int k = 5; k < 20; ++k) {
    const BodyStateWorld out = faults.apply_to_sample(0.01 * k, moving_state(0.01 * k), fresh);
    EXPECT_TRUE(fresh.imu);
    EXPECT_TRUE(std::memcmp(out.q_W_B.coeffs().data(), held.q_W_B.coeffs().data(),
                            4 * sizeof(double)) == 0);
    EXPECT_TRUE(same_bits(out.omega_W_radps, held.omega_W_radps));
    EXPECT_TRUE(same_bits(out.p_W_m, moving_state(0.01 * k).p_W_m));  // motion capture passes
  }
}

TEST(FaultEffects, NoiseBurstScalesTheConfiguredStd) {
  // Added white noise of std σ·√(s² − 1): with s = 10 and σ_p = 0.5 mm, 4.975 mm per axis.
  SensorSuiteParams sensors;
  auto burst = sensor_fault<NoiseBurst>(FaultSensor::motion_capture, 0.0, 1e9);
  burst->noise_scale = 10.0;
  FaultEffects faults({burst}, sensors, 7);
  SampleFreshness fresh;
  const int n = 20000;
  double sum2 = 0.0;
  const BodyStateWorld truth = moving_state(0.0);
  for (int k = 0; k < n; ++k) {
    const BodyStateWorld out = faults.apply_to_sample(0.01 * k, truth, fresh);
    sum2 += (out.p_W_m - truth.p_W_m).squaredNorm() / 3.0;
  }
  const double expected = 0.5e-3 * std::sqrt(99.0);
  EXPECT_NEAR(std::sqrt(sum2 / n), expected, 0.02 * expected);  // 3·√(1/(2·3n)) ≈ 1.2 %
}

TEST(FaultEffects, NoiseFreeSensorsBurstWithTheDefaultStd) {
  SensorSuiteParams sensors;
  sensors.noise_free = true;
  sensors.imu.attitude_noise_std_rad = Vec3::Zero();
  const SensorSuiteParams nominal = nominal_sensor_noise(sensors);
  EXPECT_EQ(nominal.imu.attitude_noise_std_rad, ImuParams{}.attitude_noise_std_rad);
  EXPECT_EQ(nominal.motion_capture.position_noise_std_m,
            MotionCaptureParams{}.position_noise_std_m);
}

TEST(FaultEffects, OutsideTheWindowTheSampleIsUntouched) {
  FaultEffects faults({sensor_fault<NoiseBurst>(FaultSensor::imu, 1.0, 2.0)}, SensorSuiteParams{},
                      3);
  SampleFreshness fresh;
  for (double t : {0.0, 0.5, 0.99, 2.0, 3.0}) {
    const BodyStateWorld truth = moving_state(t);
    const BodyStateWorld out = faults.apply_to_sample(t, truth, fresh);
    EXPECT_TRUE(same_bits(out.omega_W_radps, truth.omega_W_radps)) << "t = " << t;
    EXPECT_TRUE(same_bits(out.p_W_m, truth.p_W_m)) << "t = " << t;
  }
}

TEST(Fault, ValidateNamesTheField) {
  RotorThrustLoss f;
  f.remaining_fraction = 1.5;
  try {
    f.validate("faults[0]");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("faults[0].remaining_fraction"), std::string::npos)
        << e.what();
  }
  f.remaining_fraction = 0.5;
  f.start_s = 2.0;
  f.end_s = 1.0;
  EXPECT_THROW(f.validate("faults[0]"), std::invalid_argument);
  f.end_s = 3.0;
  EXPECT_NO_THROW(f.validate("faults[0]"));
  NoiseBurst burst;
  burst.start_s = f.start_s;
  burst.end_s = f.end_s;
  burst.noise_scale = 1.0;
  EXPECT_THROW(burst.validate("faults[0]"), std::invalid_argument);
  EXPECT_EQ(RotorThrustLoss{}.target(), "rotor 1");
}

}  // namespace
}  // namespace aerowrench::runtime
