// Tests of control/passivity_controller: hover equilibrium, frame signs of the outer loop, the
// compensation switch of Remark 4 (off ignores r; on applies exactly −f̂_u/m and −τ̂_u), and that
// a non-finite value in any input field gives a finite, flagged output without corrupting the
// controller's state (later outputs equal those of a twin that never saw the bad input).

#include "control/passivity_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "check/parameter_check.hpp"
#include "control/euler_kinematics.hpp"

namespace aerowrench::control {
namespace {

constexpr double kPeriod = 0.01;  // [s]

ControllerInput hover_input() {
  ControllerInput in;
  in.state.p_I_m = Vec3(0.5, -0.3, -2.0);
  in.reference.p_d_I_m = in.state.p_I_m;
  in.state.eta_rad = Vec3(0.0, 0.0, 0.4);
  in.reference.psi_d_rad = 0.4;
  return in;
}

// A generic flying input: every field non-zero.
ControllerInput generic_input(int k) {
  ControllerInput in;
  in.state.p_I_m = Vec3(0.1, -0.2, -1.5) + 0.01 * k * Vec3(1.0, 0.5, -0.2);
  in.state.p_dot_I_mps = Vec3(0.3, -0.1, 0.05);
  in.state.eta_rad = Vec3(0.05, -0.04, 0.3 + 0.001 * k);
  in.state.eta_dot_radps = Vec3(0.2, -0.1, 0.05);
  in.reference.p_d_I_m = Vec3(0.2, -0.1, -1.6);
  in.reference.p_dot_d_I_mps = Vec3(0.25, 0.0, 0.0);
  in.reference.p_ddot_d_I_mps2 = Vec3(0.1, -0.05, 0.02);
  in.reference.psi_d_rad = 0.32;
  in.reference.psi_dot_d_radps = 0.02;
  in.reference.psi_ddot_d_radps2 = -0.01;
  in.wrench_estimate << 0.3, -0.2, 0.5, 0.004, -0.003, 0.002;
  return in;
}

bool output_finite(const ControllerOutput& o) {
  return std::isfinite(o.thrust_N) && o.torque_B_Nm.allFinite() && o.eta_d_rad.allFinite() &&
         o.eta_dot_d_radps.allFinite() && o.eta_ddot_d_radps2.allFinite() &&
         o.eta_raw_d_rad.allFinite() && o.mu_I_mps2.allFinite() && o.mu_bar_I_mps2.allFinite() &&
         o.e_p_I_m.allFinite() && o.e_p_dot_I_mps.allFinite() && o.e_eta_rad.allFinite() &&
         o.e_eta_dot_radps.allFinite();
}

void expect_same_command(const ControllerOutput& a, const ControllerOutput& b) {
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.torque_B_Nm, b.torque_B_Nm);
  EXPECT_EQ(a.eta_d_rad, b.eta_d_rad);
  EXPECT_EQ(a.eta_dot_d_radps, b.eta_dot_d_radps);
  EXPECT_EQ(a.eta_ddot_d_radps2, b.eta_ddot_d_radps2);
}

TEST(PassivityController, HoverAtTheReferenceNeedsWeightAndNoTorque) {
  const VehicleParams vehicle;
  PassivityController controller(vehicle, ControllerParams{}, kPeriod);
  const ControllerInput in = hover_input();
  controller.reset(in.state);
  for (int k = 0; k < 10; ++k) {
    const ControllerOutput out = controller.update(in);
    EXPECT_NEAR(out.thrust_N, vehicle.mass_kg * vehicle.gravity_mps2, 1e-12);
    EXPECT_LT(out.torque_B_Nm.norm(), 1e-15);
    EXPECT_LT((out.eta_d_rad - in.state.eta_rad).norm(), 1e-15);
    EXPECT_FALSE(out.flags.input_invalid || out.flags.safe_command || out.flags.thrust_floored);
  }
}

TEST(PassivityController, OuterLoopSignsInTheZDownFrame) {
  const VehicleParams vehicle;
  PassivityController controller(vehicle, ControllerParams{}, kPeriod);
  ControllerInput in = hover_input();
  in.state.eta_rad.z() = in.reference.psi_d_rad = 0.0;
  controller.reset(in.state);
  const auto raw = [&](const Vec3& offset_I_m) {
    ControllerInput moved = in;
    moved.state.p_I_m += offset_I_m;
    controller.reset(moved.state);
    return controller.update(moved);
  };
  // Ahead of the reference (+x): accelerate backwards, nose up (θ_d > 0).
  EXPECT_GT(raw(Vec3(0.2, 0.0, 0.0)).eta_raw_d_rad(1), 0.01);
  // Right of the reference (+y): accelerate left, roll left (φ_d < 0).
  EXPECT_LT(raw(Vec3(0.0, 0.2, 0.0)).eta_raw_d_rad(0), -0.01);
  // Below the reference (+z, z down): more thrust than the weight.
  EXPECT_GT(raw(Vec3(0.0, 0.0, 0.2)).thrust_N, vehicle.mass_kg * vehicle.gravity_mps2 + 1.0);
}

TEST(PassivityController, CompensationOffIgnoresTheEstimate) {
  ControllerParams params;
  params.compensate_estimated_wrench = false;
  PassivityController with_r(VehicleParams{}, params, kPeriod);
  PassivityController without_r(VehicleParams{}, params, kPeriod);
  for (int k = 0; k < 30; ++k) {
    ControllerInput in = generic_input(k);
    const ControllerOutput a = with_r.update(in);
    in.wrench_estimate.setZero();
    const ControllerOutput b = without_r.update(in);
    expect_same_command(a, b);
    EXPECT_EQ(a.mu_bar_I_mps2, a.mu_I_mps2);
    EXPECT_FALSE(a.compensated);
  }
}

TEST(PassivityController, CompensationOnAppliesTheEstimate) {
  const VehicleParams vehicle;
  PassivityController on(vehicle, ControllerParams{}, kPeriod);
  ControllerParams off_params;
  off_params.compensate_estimated_wrench = false;
  PassivityController off(vehicle, off_params, kPeriod);
  ControllerInput in = generic_input(0);
  on.reset(in.state);
  off.reset(in.state);
  // Moment estimate only: the torques differ by exactly −Q^{−T} τ̂_u (same µ̄, same filter).
  in.wrench_estimate.head<3>().setZero();
  const ControllerOutput a = on.update(in), b = off.update(in);
  EXPECT_TRUE(a.compensated);
  const Mat3 Q = euler_rate_to_body_rate(in.state.eta_rad);
  EXPECT_LT((Q.transpose() * (a.torque_B_Nm - b.torque_B_Nm) + in.wrench_estimate.tail<3>()).norm(),
            1e-15);
  // Force estimate: µ̄ = µ − f̂_u/m.
  ControllerInput force = generic_input(0);
  const ControllerOutput c = on.update(force);
  EXPECT_LT(
      (c.mu_bar_I_mps2 - (c.mu_I_mps2 - force.wrench_estimate.head<3>() / vehicle.mass_kg)).norm(),
      1e-15);
}

// Every scalar field of ControllerInput, by name, for the NaN/inf sweep.
std::vector<std::pair<std::string, std::function<double&(ControllerInput&)>>> input_fields() {
  std::vector<std::pair<std::string, std::function<double&(ControllerInput&)>>> fields;
  const auto vec = [&](const std::string& name, std::function<Vec3&(ControllerInput&)> get) {
    for (int i = 0; i < 3; ++i) {
      fields.emplace_back(name + "[" + std::to_string(i) + "]",
                          [get, i](ControllerInput& in) -> double& { return get(in)(i); });
    }
  };
  vec("state.p_I_m", [](ControllerInput& in) -> Vec3& { return in.state.p_I_m; });
  vec("state.p_dot_I_mps", [](ControllerInput& in) -> Vec3& { return in.state.p_dot_I_mps; });
  vec("state.eta_rad", [](ControllerInput& in) -> Vec3& { return in.state.eta_rad; });
  vec("state.eta_dot_radps", [](ControllerInput& in) -> Vec3& { return in.state.eta_dot_radps; });
  vec("reference.p_d_I_m", [](ControllerInput& in) -> Vec3& { return in.reference.p_d_I_m; });
  vec("reference.p_dot_d_I_mps",
      [](ControllerInput& in) -> Vec3& { return in.reference.p_dot_d_I_mps; });
  vec("reference.p_ddot_d_I_mps2",
      [](ControllerInput& in) -> Vec3& { return in.reference.p_ddot_d_I_mps2; });
  fields.emplace_back("reference.psi_d_rad",
                      [](ControllerInput& in) -> double& { return in.reference.psi_d_rad; });
  fields.emplace_back("reference.psi_dot_d_radps",
                      [](ControllerInput& in) -> double& { return in.reference.psi_dot_d_radps; });
  fields.emplace_back("reference.psi_ddot_d_radps2", [](ControllerInput& in) -> double& {
    return in.reference.psi_ddot_d_radps2;
  });
  for (int i = 0; i < 6; ++i) {
    fields.emplace_back("wrench_estimate[" + std::to_string(i) + "]",
                        [i](ControllerInput& in) -> double& { return in.wrench_estimate(i); });
  }
  return fields;
}

TEST(PassivityController, NonFiniteInputGivesFiniteFlaggedOutputAndKeepsState) {
  const VehicleParams vehicle;
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  const auto fields = input_fields();
  ASSERT_EQ(fields.size(), 30u);
  for (const auto& [name, field] : fields) {
    for (double bad : bad_values) {
      SCOPED_TRACE(name + " = " + std::to_string(bad));
      PassivityController controller(vehicle, ControllerParams{}, kPeriod);
      PassivityController twin(vehicle, ControllerParams{}, kPeriod);
      for (int k = 0; k < 5; ++k) {
        controller.update(generic_input(k));
        twin.update(generic_input(k));
      }
      ControllerInput in = generic_input(5);
      field(in) = bad;
      const ControllerOutput out = controller.update(in);
      EXPECT_TRUE(output_finite(out));
      EXPECT_TRUE(out.flags.input_invalid);
      const bool is_state = name.rfind("state.", 0) == 0;
      const bool is_reference = name.rfind("reference.", 0) == 0;
      EXPECT_EQ(out.flags.state_invalid, is_state);
      EXPECT_EQ(out.flags.reference_invalid, is_reference);
      EXPECT_EQ(out.flags.estimate_invalid, !is_state && !is_reference);
      if (is_state) {
        // Safe command; the twin simply skips this period.
        EXPECT_TRUE(out.flags.safe_command);
        EXPECT_DOUBLE_EQ(out.thrust_N, vehicle.mass_kg * vehicle.gravity_mps2);
        EXPECT_EQ(out.torque_B_Nm, Vec3::Zero());
      } else if (is_reference) {
        // The last valid reference is used: the twin is fed it.
        ControllerInput held = generic_input(5);
        held.reference = generic_input(4).reference;
        expect_same_command(out, twin.update(held));
      } else {
        // This period without compensation: the twin runs it with compensation off.
        twin.set_compensation(false);
        expect_same_command(out, twin.update(generic_input(5)));
        twin.set_compensation(true);
        EXPECT_FALSE(out.compensated);
      }
      for (int k = 6; k < 12; ++k) {
        const ControllerOutput a = controller.update(generic_input(k));
        const ControllerOutput b = twin.update(generic_input(k));
        EXPECT_FALSE(a.flags.input_invalid);
        expect_same_command(a, b);
      }
    }
  }
}

TEST(PassivityController, OverflowingCommandGivesSafeCommandAndKeepsState) {
  const VehicleParams vehicle;
  PassivityController controller(vehicle, ControllerParams{}, kPeriod);
  PassivityController twin(vehicle, ControllerParams{}, kPeriod);
  controller.update(generic_input(0));
  twin.update(generic_input(0));
  ControllerInput in = generic_input(1);
  in.state.p_dot_I_mps.x() = 1e308;  // finite, but D_p ė_p overflows
  const ControllerOutput out = controller.update(in);
  EXPECT_TRUE(out.flags.output_invalid);
  EXPECT_TRUE(out.flags.safe_command);
  EXPECT_FALSE(out.flags.input_invalid);
  EXPECT_TRUE(output_finite(out));
  expect_same_command(controller.update(generic_input(2)), twin.update(generic_input(2)));
}

TEST(PassivityController, RejectsInvalidConstruction) {
  EXPECT_THROW(PassivityController(VehicleParams{}, ControllerParams{}, 0.0),
               check::ParameterError);
  ControllerParams params;
  params.inversion.max_tilt_rad = 2.0;
  EXPECT_THROW(PassivityController(VehicleParams{}, params, kPeriod), check::ParameterError);
  VehicleParams vehicle;
  vehicle.mass_kg = -1.0;
  EXPECT_THROW(PassivityController(vehicle, ControllerParams{}, kPeriod), check::ParameterError);
}

}  // namespace
}  // namespace aerowrench::control
