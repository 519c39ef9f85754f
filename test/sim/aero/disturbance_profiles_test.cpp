#include "sim/aero/disturbance_profiles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

// A general attitude (no zero components) to catch frame mix-ups.
Eigen::Quaterniond general_attitude() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vector3d(0.3, -0.5, 0.8).normalized()));
}

void expect_near(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << ", expected " << b.transpose();
}

TEST(ConstantWrench, ForceAtTheComIsExact) {
  ConstantWrenchParams p;
  p.force_W_N = Vector3d(0.8, -0.1, 0.25);
  p.torque_W_Nm = Vector3d(0.01, 0.02, -0.03);
  ConstantWrench d(p);
  VehicleState s;
  s.q_W_B = general_attitude();
  for (double t : {0.0, 1.5, 100.0}) {
    const Wrench w = d.wrench(t, s, {});
    EXPECT_EQ(w.force_W_N, p.force_W_N);
    EXPECT_EQ(w.torque_W_Nm, p.torque_W_Nm);
  }
}

TEST(ConstantWrench, ForceAtAPointAddsLeverArmTorque) {
  ConstantWrenchParams p;
  p.force_W_N = Vector3d(0.0, 0.0, -1.5);   // a 0.153 kg load hanging ...
  p.point_B_m = Vector3d(0.15, 0.0, -0.1);  // ... 15 cm forward, 10 cm below the COM
  const Eigen::Quaterniond q = general_attitude();
  const Wrench w = constant_wrench(p, q);
  const Vector3d r_W = q.toRotationMatrix() * p.point_B_m;
  // r × f by hand: (r_y f_z − r_z f_y, r_z f_x − r_x f_z, r_x f_y − r_y f_x) with f = (0, 0, f_z).
  const Vector3d expected(r_W.y() * p.force_W_N.z(), -r_W.x() * p.force_W_N.z(), 0.0);
  EXPECT_EQ(w.force_W_N, p.force_W_N);  // passed through unchanged: exact
  expect_near(w.torque_W_Nm, expected, 1e-15);
  // Level attitude: r × f = (0, −r_x f_z, 0) = (0, 0.225, 0).
  const Wrench level = constant_wrench(p, Eigen::Quaterniond::Identity());
  expect_near(level.torque_W_Nm, Vector3d(0.0, 0.225, 0.0), 1e-15);
}

TEST(StepWrench, ActiveOnHalfOpenInterval) {
  StepWrenchParams p;
  p.force_W_N = Vector3d(1.0, 2.0, 3.0);
  p.torque_W_Nm = Vector3d(-0.1, 0.0, 0.1);
  p.start_s = 2.0;
  p.end_s = 5.0;
  StepWrench d(p);
  VehicleState s;
  EXPECT_EQ(d.wrench(1.999, s, {}).force_W_N, Vector3d::Zero());
  EXPECT_EQ(d.wrench(2.0, s, {}).force_W_N, p.force_W_N);
  EXPECT_EQ(d.wrench(2.0, s, {}).torque_W_Nm, p.torque_W_Nm);
  EXPECT_EQ(d.wrench(4.999, s, {}).force_W_N, p.force_W_N);
  EXPECT_EQ(d.wrench(5.0, s, {}).force_W_N, Vector3d::Zero());
  EXPECT_EQ(d.wrench(5.0, s, {}).torque_W_Nm, Vector3d::Zero());
}

TEST(StepWrench, WithoutEndStaysOn) {
  StepWrenchParams p;
  p.force_W_N = Vector3d(0.5, 0.0, 0.0);
  p.start_s = 1.0;
  EXPECT_EQ(step_wrench(p, 1e9, Eigen::Quaterniond::Identity()).force_W_N, p.force_W_N);
}

TEST(SinusoidalWrench, MatchesTheFormula) {
  SinusoidalWrenchParams p;
  p.force_offset_W_N = Vector3d(0.1, 0.0, -0.2);
  p.force_amplitude_W_N = Vector3d(0.5, 0.25, 0.0);
  p.torque_offset_W_Nm = Vector3d(0.0, 0.01, 0.0);
  p.torque_amplitude_W_Nm = Vector3d(0.0, 0.0, 0.02);
  p.frequency_hz = 0.5;
  p.phase_rad = std::numbers::pi / 6.0;
  SinusoidalWrench d(p);
  VehicleState s;
  // t = 0: sin(π/6) = 1/2; t = 1/3 s: sin(π/3 + π/6) = 1; t = 1 s: sin(π + π/6) = −1/2.
  struct Case {
    double t, sine;
  };
  for (const Case c : {Case{0.0, 0.5}, Case{1.0 / 3.0, 1.0}, Case{1.0, -0.5}}) {
    const Wrench w = d.wrench(c.t, s, {});
    expect_near(w.force_W_N, p.force_offset_W_N + c.sine * p.force_amplitude_W_N, 1e-15);
    expect_near(w.torque_W_Nm, p.torque_offset_W_Nm + c.sine * p.torque_amplitude_W_Nm, 1e-15);
  }
}

TEST(WrenchProfiles, ValidateNamesTheField) {
  StepWrenchParams step;
  step.start_s = 3.0;
  step.end_s = 3.0;
  try {
    StepWrench d(step);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "step.end_s = 3: expected a value > 3");
  }
  SinusoidalWrenchParams sine;
  sine.frequency_hz = -1.0;
  EXPECT_THROW(sine.validate(), std::invalid_argument);
  ConstantWrenchParams constant;
  constant.force_W_N.x() = NAN;
  try {
    constant.validate("disturbances[2]");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "disturbances[2].force_W_N[0] = nan: expected a finite value");
  }
}

TEST(VehicleState, PointKinematics) {
  VehicleState s;
  s.p_W_m = Vector3d(1.0, 2.0, 3.0);
  s.v_W_mps = Vector3d(0.1, 0.0, 0.0);
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3d::UnitZ()));
  s.omega_W_radps = Vector3d(0.0, 0.0, 2.0);
  // Body x (forward) points along world y after a yaw of 90°.
  expect_near(s.point_position_W(Vector3d(0.5, 0.0, 0.0)), Vector3d(1.0, 2.5, 3.0), 1e-15);
  // ω × r = (0, 0, 2) × (0, 0.5, 0) = (−1, 0, 0).
  expect_near(s.point_velocity_W(Vector3d(0.5, 0.0, 0.0)), Vector3d(-0.9, 0.0, 0.0), 1e-15);
}

}  // namespace
}  // namespace aerowrench::sim
