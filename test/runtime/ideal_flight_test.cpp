// Closed-loop tests of the controller stack (estimator (12), controller (14)–(21), mixer (3))
// flying the ideal rigid body of runtime/ideal_plant at 100 Hz with a zero-order hold: hover
// from an offset, a circle, a constant unknown wrench with and without compensation
// (Remark 9: without it the position offset is f_u/K_p), and non-finite controller inputs.

#include "runtime/ideal_flight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {
namespace {

using control::FlatReference;

IdealFlightConfig pelican(double duration_s, int delay_periods = 0) {
  IdealFlightConfig config;  // nominal = true body = the paper's Pelican; default gains
  config.stack.period_s = 0.01;
  config.stack.delay_periods = delay_periods;
  config.duration_s = duration_s;
  return config;
}

ReferenceFn hold(const Vec3& p_d_I_m, double psi_d_rad) {
  return [=](double) {
    FlatReference r;
    r.p_d_I_m = p_d_I_m;
    r.psi_d_rad = psi_d_rad;
    return r;
  };
}

// Mean of p − p_d over the samples with t in [t_begin, t_end].
Vec3 mean_position_error(const IdealFlightResult& result, double t_begin, double t_end) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (const IdealFlightSample& s : result.samples) {
    if (s.t_s < t_begin || s.t_s > t_end) continue;
    sum += s.state.p_I_m - s.reference.p_d_I_m;
    ++n;
  }
  return sum / n;
}

// From 0.4 m and 0.25 rad of yaw away, at rest, the vehicle settles on the reference. The
// slowest closed-loop mode of the default gains decays at ≈ 3.3 /s (docs/gains.md: ρ ≈ 0.967
// per 10 ms period without motor lag), so after 10 s the offset is below e^{−33}·0.4 m; 1e-6 m
// leaves room for the lightly damped modes' amplitude. With one period of compute delay the same
// holds.
TEST(IdealFlight, HoverConvergesFromAnOffset) {
  for (int delay : {0, 1}) {
    SCOPED_TRACE(testing::Message() << "delay " << delay);
    const Vec3 p_d(0.5, -0.3, -1.5);  // Σi, z down: 1.5 m up
    const double psi_d = 0.3;
    IdealPlantState initial;
    initial.p_I_m = p_d + Vec3(0.3, -0.2, 0.2);
    initial.q_I_B = quaternion_from_euler(Vec3(0.0, 0.0, psi_d - 0.25));
    const IdealFlightResult result = fly_ideal(pelican(10.0, delay), initial, hold(p_d, psi_d));
    const IdealFlightSample& last = result.samples.back();
    EXPECT_LT((last.state.p_I_m - p_d).norm(), 1e-6);
    EXPECT_LT(last.state.p_dot_I_mps.norm(), 1e-6);
    EXPECT_NEAR(last.state.eta_rad[2], psi_d, 1e-6);
    EXPECT_LT(last.state.eta_rad.head<2>().norm(), 1e-6);
    // It moved there without saturating or leaving the tilt limit's range.
    double max_tilt = 0.0;
    for (const IdealFlightSample& s : result.samples) {
      max_tilt = std::max(max_tilt, s.state.eta_rad.head<2>().cwiseAbs().maxCoeff());
      EXPECT_FALSE(s.response.allocation.saturated) << s.t_s;
    }
    EXPECT_LT(max_tilt, 0.6);
    EXPECT_GT(max_tilt, 0.01);  // the offset did make it tilt
  }
}

// The circle of the paper's case study A: r = 0.83 m at 0.5 m/s (ω = 0.6 rad/s, centripetal
// acceleration a = rω² = 0.30 m/s²), with the exact flat-output derivatives as feed-forward.
// The vehicle starts on the circle with the reference velocity, level. The remaining error is
// the lag of the tilt behind µ: mainly the reference filter's 2ζ/ω_n = 0.1 s, i.e. an
// acceleration error ≈ a ω · 0.1 s = 0.018 m/s², which the outer loop turns into
// |e| ≈ m · 0.018/|K_p − mω² + jD_pω| ≈ 0.9 mm, turning at ω: |ė| ≈ 0.5 mm/s. Tolerances: 3 mm
// and 2 mm/s (×3 for the inner loop and the hold, which the estimate leaves out).
TEST(IdealFlight, TracksTheCircle) {
  const double radius = 0.83, speed = 0.5, omega = speed / radius;
  const Vec3 centre(0.2, 0.1, -1.2);
  const ReferenceFn circle = [=](double t) {
    FlatReference r;
    const double c = std::cos(omega * t), s = std::sin(omega * t);
    r.p_d_I_m = centre + radius * Vec3(c, s, 0.0);
    r.p_dot_d_I_mps = radius * omega * Vec3(-s, c, 0.0);
    r.p_ddot_d_I_mps2 = -radius * omega * omega * Vec3(c, s, 0.0);
    r.psi_d_rad = 0.0;
    return r;
  };
  IdealPlantState initial;
  initial.p_I_m = circle(0.0).p_d_I_m;
  initial.p_dot_I_mps = circle(0.0).p_dot_d_I_mps;
  const IdealFlightResult result = fly_ideal(pelican(16.0), initial, circle);
  double worst_position = 0.0, worst_velocity = 0.0, largest_error_early = 0.0;
  for (const IdealFlightSample& s : result.samples) {
    const double e = (s.state.p_I_m - s.reference.p_d_I_m).norm();
    if (s.t_s < 4.0) {
      largest_error_early = std::max(largest_error_early, e);
      continue;  // the start from level decays (≈ 3.3 /s)
    }
    worst_position = std::max(worst_position, e);
    worst_velocity =
        std::max(worst_velocity, (s.state.p_dot_I_mps - s.reference.p_dot_d_I_mps).norm());
  }
  RecordProperty("worst_position_error_m", std::to_string(worst_position));
  RecordProperty("worst_velocity_error_mps", std::to_string(worst_velocity));
  EXPECT_LT(worst_position, 3e-3);
  EXPECT_LT(worst_velocity, 2e-3);
  EXPECT_GT(worst_position, 1e-5);  // a real lag, not a comparison with itself
  // The flown path is the circle: radius from the centre within the same 3 mm.
  const IdealFlightSample& last = result.samples.back();
  EXPECT_NEAR((last.state.p_I_m - centre).head<2>().norm(), radius, 3e-3);
}

// Remark 9: a constant unknown force, estimated and compensated, leaves no position error;
// without compensation (Remark 4) the outer loop (19) balances it at rest with
// K_p e_p = f_u, so e_p = f_u/K_p per axis (K_p = diag(25, 25, 100) N/m). Both are exact
// steady states of the ideal plant; after 15 s the transients (≥ 3.3 /s) are below 1e-21 of the
// offset.
TEST(IdealFlight, ConstantForceOffsetIsRemovedByCompensationOrEqualsForceOverKp) {
  const Vec3 force_I(0.5, -0.3, 0.4);  // [N], Σi
  const ExternalWrenchFn external = [&](double, const IdealPlantState&) {
    return ExternalWrench{force_I, Vec3::Zero()};
  };
  const Vec3 p_d(0.0, 0.0, -1.0);
  IdealPlantState initial;
  initial.p_I_m = p_d;
  for (bool compensate : {true, false}) {
    SCOPED_TRACE(testing::Message() << "compensate " << compensate);
    IdealFlightConfig config = pelican(15.0);
    config.stack.controller.compensate_estimated_wrench = compensate;
    const IdealFlightResult result = fly_ideal(config, initial, hold(p_d, 0.0), external);
    const Vec3 offset = mean_position_error(result, 14.0, 15.0);
    const Vec3 kp = config.stack.controller.position.stiffness_N_per_m;
    const Vec3 expected = compensate ? Vec3::Zero() : Vec3(force_I.cwiseQuotient(kp));
    RecordProperty(compensate ? "offset_compensated_m" : "offset_uncompensated_m",
                   std::to_string(offset.norm()));
    EXPECT_LT((offset - expected).norm(), 1e-6) << offset.transpose();
    // The estimator recovers the force either way (Corollary 1); only its use differs.
    EXPECT_LT((result.samples.back().response.wrench_estimate.head<3>() - force_I).norm(), 1e-6);
    // Without compensation the offset is what Remark 9 says (0.02, −0.012, 0.004 m), not 0.
    if (!compensate) {
      EXPECT_GT(offset.norm(), 0.02);
    }
  }
}

// A constant body moment as well (an off-axis pendulum at rest, case B): with compensation the
// estimate converges to its Euler-coordinate form Qᵀτ_u,B and both the attitude error and the
// position error vanish.
TEST(IdealFlight, ConstantWrenchWithCompensationLeavesNoError) {
  const Vec3 force_I(-0.4, 0.3, -0.5), moment_B(0.012, -0.009, 0.004);
  const ExternalWrenchFn external = [&](double, const IdealPlantState&) {
    return ExternalWrench{force_I, moment_B};
  };
  const Vec3 p_d(0.3, -0.2, -1.0);
  IdealPlantState initial;
  initial.p_I_m = p_d;
  const IdealFlightResult result = fly_ideal(pelican(15.0), initial, hold(p_d, 0.4), external);
  const IdealFlightSample& last = result.samples.back();
  EXPECT_LT((last.state.p_I_m - p_d).norm(), 1e-6);
  EXPECT_LT(last.response.controller.e_eta_rad.norm(), 1e-6);
  const Vec3 moment_euler = euler_moment_from_body(last.state.eta_rad, moment_B);
  EXPECT_LT((last.response.wrench_estimate.tail<3>() - moment_euler).norm(), 1e-8);
  EXPECT_LT((last.response.wrench_estimate.head<3>() - force_I).norm(), 1e-6);
}

// Non-finite numbers in any controller input, one period at a time: nothing non-finite leaves
// the stack (rotor speeds, thrust, torque, estimate), the period is flagged, and the flight
// recovers (the safe command is hover thrust and no torque for that period).
TEST(IdealFlight, NonFiniteControllerInputIsFlaggedAndNeverReachesTheRotors) {
  struct Field {
    std::string name;
    std::function<double&(BodyStatePaper&, FlatReference&)> ref;
  };
  std::vector<Field> fields;
  for (int i = 0; i < 3; ++i) {
    const std::string axis = std::to_string(i);
    fields.push_back({"p_I_m[" + axis + "]",
                      [i](BodyStatePaper& s, FlatReference&) -> double& { return s.p_I_m[i]; }});
    fields.push_back(
        {"p_dot_I_mps[" + axis + "]",
         [i](BodyStatePaper& s, FlatReference&) -> double& { return s.p_dot_I_mps[i]; }});
    fields.push_back({"eta_rad[" + axis + "]",
                      [i](BodyStatePaper& s, FlatReference&) -> double& { return s.eta_rad[i]; }});
    fields.push_back(
        {"eta_dot_radps[" + axis + "]",
         [i](BodyStatePaper& s, FlatReference&) -> double& { return s.eta_dot_radps[i]; }});
    fields.push_back({"p_d_I_m[" + axis + "]",
                      [i](BodyStatePaper&, FlatReference& r) -> double& { return r.p_d_I_m[i]; }});
    fields.push_back(
        {"p_dot_d_I_mps[" + axis + "]",
         [i](BodyStatePaper&, FlatReference& r) -> double& { return r.p_dot_d_I_mps[i]; }});
    fields.push_back(
        {"p_ddot_d_I_mps2[" + axis + "]",
         [i](BodyStatePaper&, FlatReference& r) -> double& { return r.p_ddot_d_I_mps2[i]; }});
  }
  fields.push_back(
      {"psi_d_rad", [](BodyStatePaper&, FlatReference& r) -> double& { return r.psi_d_rad; }});
  fields.push_back({"psi_dot_d_radps", [](BodyStatePaper&, FlatReference& r) -> double& {
                      return r.psi_dot_d_radps;
                    }});
  fields.push_back({"psi_ddot_d_radps2", [](BodyStatePaper&, FlatReference& r) -> double& {
                      return r.psi_ddot_d_radps2;
                    }});

  const Vec3 p_d(0.0, 0.0, -1.0);
  IdealPlantState initial;
  initial.p_I_m = p_d + Vec3(0.05, -0.05, 0.02);  // moving when it happens
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()};
  constexpr int kCorrupt = 50;  // three consecutive periods from here
  for (const Field& field : fields) {
    for (double bad : bad_values) {
      SCOPED_TRACE(testing::Message() << field.name << " = " << bad);
      const MeasurementFn corrupt = [&](int k, BodyStatePaper& s, FlatReference& r) {
        if (k >= kCorrupt && k < kCorrupt + 3) field.ref(s, r) = bad;
      };
      const IdealFlightResult result =
          fly_ideal(pelican(6.0), initial, hold(p_d, 0.0), ExternalWrenchFn{}, corrupt);
      for (const IdealFlightSample& s : result.samples) {
        const ControlResponse& out = s.response;
        ASSERT_TRUE(out.rotor_speed_cmd_radps.allFinite()) << s.t_s;
        ASSERT_TRUE(std::isfinite(out.thrust_cmd_N) && out.torque_cmd_B_Nm.allFinite()) << s.t_s;
        ASSERT_TRUE(out.wrench_estimate.allFinite()) << s.t_s;
        ASSERT_TRUE(s.applied.allFinite()) << s.t_s;
        const int k = static_cast<int>(std::lround(s.t_s / 0.01));
        const bool corrupted = k >= kCorrupt && k < kCorrupt + 3;
        EXPECT_EQ(out.controller.flags.input_invalid, corrupted) << s.t_s;
      }
      EXPECT_LT((result.samples.back().state.p_I_m - p_d).norm(), 1e-3);
    }
  }
}

TEST(IdealFlight, RejectsBadConfigurationNamingTheField) {
  IdealFlightConfig config = pelican(1.0);
  config.stack.delay_periods = -1;
  try {
    fly_ideal(config, IdealPlantState{}, hold(Vec3::Zero(), 0.0));
    FAIL() << "negative delay accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ideal_flight.stack.delay_periods = -1"),
              std::string::npos)
        << e.what();
  }
  config = pelican(0.0);
  EXPECT_THROW(fly_ideal(config, IdealPlantState{}, hold(Vec3::Zero(), 0.0)),
               std::invalid_argument);
  EXPECT_THROW(fly_ideal(pelican(1.0), IdealPlantState{}, ReferenceFn{}), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::runtime
