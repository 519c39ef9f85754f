#include "sim/aero/disturbance_drag.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "sim/aero/disturbance_wind.hpp"

namespace aerowrench::sim {
namespace {

using Eigen::Vector3d;

// An arbitrary steady flow for the tests.
class FieldFlow final : public AirFlow {
 public:
  explicit FieldFlow(std::function<Vector3d(const Vector3d&)> f) : f_(std::move(f)) {}
  void advance_to(double) override {}
  Vector3d air_velocity_W(const Vector3d& p) const override { return f_(p); }

 private:
  std::function<Vector3d(const Vector3d&)> f_;
};

void expect_near(const Vector3d& a, const Vector3d& b, double tol) {
  EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << ", expected " << b.transpose();
}

Wind uniform_wind(const Vector3d& v) {
  WindParams p;
  p.mean_velocity_W_mps = v;
  return Wind(p, Rng(0));
}

TEST(BodyDrag, QuadraticPerBodyAxisInUniformWind) {
  BodyDragParams p;
  p.air_density_kgpm3 = 1.2;
  p.drag_area_m2 = Vector3d(0.02, 0.03, 0.05);
  p.linear_coeff_Nspm = Vector3d(0.1, 0.2, 0.3);
  const BodyDrag drag(p);
  VehicleState s;
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2.0, Vector3d::UnitZ()));
  s.v_W_mps = Vector3d(0.0, 1.0, 0.0);  // flying along its own x at 1 m/s
  const Wind wind = uniform_wind(Vector3d(4.0, 0.0, -1.0));
  // Relative air in W: (4, −1, −1); in B (yaw 90°: x_B = y_W, y_B = −x_W): (−1, −4, −1).
  const Vector3d v_B(-1.0, -4.0, -1.0);
  const Vector3d f_B(0.1 * v_B.x() + 0.6 * 0.02 * 1.0 * v_B.x(),
                     0.2 * v_B.y() + 0.6 * 0.03 * 4.0 * v_B.y(),
                     0.3 * v_B.z() + 0.6 * 0.05 * 1.0 * v_B.z());
  const Vector3d f_W(-f_B.y(), f_B.x(), f_B.z());
  const Wrench w = drag.wrench(s, wind);
  expect_near(w.force_W_N, f_W, 1e-14);
  expect_near(w.torque_W_Nm, Vector3d::Zero(), 1e-15);
}

TEST(BodyDrag, SamplePointsShareTheCoefficientsAndGiveTorque) {
  BodyDragParams p;
  p.air_density_kgpm3 = 1.0;
  p.drag_area_m2 = Vector3d(0.04, 0.0, 0.0);
  p.sample_points_B_m = {Vector3d(0.0, 0.1, 0.0), Vector3d(0.0, -0.1, 0.0)};
  const BodyDrag drag(p);
  VehicleState s;
  // Air along +x only on the left half (y > 0): 3 m/s.
  const FieldFlow flow([](const Vector3d& q) { return Vector3d(q.y() > 0.0 ? 3.0 : 0.0, 0, 0); });
  const Wrench w = drag.wrench(s, flow);
  const double f = 0.5 * 1.0 * 0.04 * 9.0 / 2.0;  // half the area at the left point
  expect_near(w.force_W_N, Vector3d(f, 0.0, 0.0), 1e-15);
  // (0, 0.1, 0) × (f, 0, 0) = (0, 0, −0.1 f): the left side pushed back yaws the vehicle right.
  expect_near(w.torque_W_Nm, Vector3d(0.0, 0.0, -0.1 * f), 1e-15);
}

TEST(BodyDrag, RotationInStillAirIsDamped) {
  BodyDragParams p;
  p.linear_coeff_Nspm = Vector3d(0.5, 0.5, 0.5);
  p.drag_area_m2 = Vector3d::Zero();
  p.sample_points_B_m = {Vector3d(0.2, 0.0, 0.0), Vector3d(-0.2, 0.0, 0.0)};
  const BodyDrag drag(p);
  VehicleState s;
  s.omega_W_radps = Vector3d(0.0, 0.0, 1.5);
  CombinedAirFlow still;
  const Wrench w = drag.wrench(s, still);
  // Each point moves at 0.3 m/s tangentially; force −0.25·0.3 each, lever 0.2 m.
  expect_near(w.force_W_N, Vector3d::Zero(), 1e-15);
  expect_near(w.torque_W_Nm, Vector3d(0.0, 0.0, -2.0 * 0.2 * 0.25 * 0.3), 1e-15);
}

TEST(RotorDrag, MatchesRotorSFormulaForAMovingVehicle) {
  RotorDragParams p;  // Pelican: λ₁ = 8.06428e-5, hubs at 0.21 m, 5 cm above the COM
  const RotorDrag drag(p);
  VehicleState s;
  s.v_W_mps = Vector3d(1.0, 0.5, 0.3);
  const std::array<double, 4> w = {400.0, -410.0, 420.0, -430.0};  // the sign is ignored
  CombinedAirFlow still;
  const Wrench out = drag.wrench(s, w, still);
  // F_i = −λ₁ |ω_i| v⊥ with v⊥ = (1, 0.5, 0) for level rotors; torque Σ r_i × F_i.
  Vector3d force = Vector3d::Zero();
  Vector3d torque = Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vector3d f = -8.06428e-5 * std::abs(w[i]) * Vector3d(1.0, 0.5, 0.0);
    force += f;
    torque += p.hub_positions_B_m[i].cross(f);
  }
  expect_near(out.force_W_N, force, 1e-15);
  expect_near(out.torque_W_Nm, torque, 1e-16);
  EXPECT_NEAR(out.force_W_N.x(), -8.06428e-5 * 1660.0, 1e-15);
}

TEST(RotorDrag, IgnoresTheAxialComponentOfATiltedRotor) {
  RotorDragParams p;
  p.disc_radius_m = 0.0;
  const RotorDrag drag(p);
  VehicleState s;
  s.q_W_B = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3d(0.2, 1.0, 0.1).normalized()));
  const Wind wind = uniform_wind(Vector3d(3.0, -1.0, 0.5));
  const std::array<double, 4> w = {404.0, 404.0, 404.0, 404.0};
  const Wrench out = drag.wrench(s, w, wind);
  const Vector3d axis_W = s.q_W_B * Vector3d::UnitZ();
  EXPECT_NEAR(out.force_W_N.dot(axis_W), 0.0, 1e-15);
  const Vector3d v = wind.air_velocity_W(Vector3d::Zero());
  const Vector3d expected = 4.0 * 8.06428e-5 * 404.0 * (v - v.dot(axis_W) * axis_W);
  expect_near(out.force_W_N, expected, 1e-14);
}

// The four disc samples at R/√2 average a quadratic field exactly: for u = c y², the mean over
// a disc centred at y_h is c (y_h² + R²/4).
TEST(RotorDrag, DiscAverageIsExactForQuadraticFields) {
  RotorDragParams p;
  p.hub_positions_B_m = {Vector3d(0.0, 0.21, 0.0)};
  p.axes_B = {Vector3d::UnitZ()};
  p.disc_radius_m = 0.128;
  p.drag_coeff = 1e-4;
  const RotorDrag drag(p);
  const double c = 30.0;
  const FieldFlow flow([c](const Vector3d& q) { return Vector3d(c * q.y() * q.y(), 0.0, 0.0); });
  const std::array<double, 1> w = {500.0};
  const Wrench out = drag.wrench(VehicleState{}, w, flow);
  const double mean_u = c * (0.21 * 0.21 + 0.128 * 0.128 / 4.0);
  EXPECT_NEAR(out.force_W_N.x(), 1e-4 * 500.0 * mean_u, 1e-14);
}

TEST(RotorDrag, RejectsAWrongNumberOfRotorSpeeds) {
  const RotorDrag drag(RotorDragParams{});
  CombinedAirFlow still;
  const std::array<double, 3> w = {1.0, 2.0, 3.0};
  EXPECT_THROW(drag.wrench(VehicleState{}, w, still), std::invalid_argument);
}

TEST(DragParams, ValidateNamesTheField) {
  RotorDragParams rotor;
  rotor.axes_B.pop_back();
  try {
    rotor.validate("aero.rotor");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "aero.rotor.axes_B has 3 entries: expected one per hub in "
                 "aero.rotor.hub_positions_B_m (4)");
  }
  BodyDragParams body;
  body.drag_area_m2.z() = -0.1;
  try {
    body.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "body_drag.drag_area_m2[2] = -0.1: expected a finite value >= 0");
  }
  body = BodyDragParams{};
  body.sample_points_B_m.clear();
  EXPECT_THROW(BodyDrag{body}, std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
