// Tests of control/rotor_mixer: (3) against the rotor layout (positions × thrust forces plus
// reaction torques), the round trip speeds → (3) → mixer, the saturation priority on infeasible
// requests, and that the speed limits always hold.

#include "control/rotor_mixer.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "check/parameter_check.hpp"

namespace aerowrench::control {
namespace {

const VehicleParams kVehicle{};
const RotorLimits kLimits{100.0, 838.0};

// Sum of r_i × f_i with f_i = −ρ w_i² z_b (thrust along −z_b) and reaction torques: rotors 1, 3
// counter-clockwise seen from above → +c w² about z_b (down); rotors 2, 4 clockwise → −c w².
Vec4 wrench_from_layout(const Vec4& w) {
  const double l = kVehicle.arm_length_m, rho = kVehicle.thrust_coeff_Ns2,
               c = kVehicle.drag_coeff_Nms2;
  const Vec3 position[4] = {
      {-l, 0, 0}, {0, -l, 0}, {l, 0, 0}, {0, l, 0}};  // back, left, front, right
  const double spin_sign[4] = {1.0, -1.0, 1.0, -1.0};
  double thrust = 0.0;
  Vec3 torque = Vec3::Zero();
  for (int i = 0; i < 4; ++i) {
    const Vec3 force(0.0, 0.0, -rho * w(i) * w(i));
    thrust += -force.z();
    torque += position[i].cross(force) + Vec3(0.0, 0.0, spin_sign[i] * c * w(i) * w(i));
  }
  return Vec4(thrust, torque.x(), torque.y(), torque.z());
}

Vec4 random_speeds(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> speed(lo, hi);
  return Vec4(speed(rng), speed(rng), speed(rng), speed(rng));
}

void expect_within_limits(const Vec4& w, const RotorLimits& limits) {
  for (int i = 0; i < 4; ++i) {
    EXPECT_GE(w(i), limits.min_speed_radps) << "rotor " << i + 1;
    EXPECT_LE(w(i), limits.max_speed_radps) << "rotor " << i + 1;
  }
}

TEST(RotorMixer, ForwardMapMatchesTheRotorLayout) {
  std::mt19937 rng(21);
  const RotorMixer mixer(kVehicle, kLimits);
  for (int i = 0; i < 200; ++i) {
    const Vec4 w = random_speeds(rng, 0.0, 838.0);
    const Vec4 expected = wrench_from_layout(w);
    EXPECT_LT((mixer.wrench_from_speeds(w) - expected).norm(), 1e-12 * expected.norm());
    EXPECT_LT((wrench_from_rotor_speeds(w, kVehicle) - expected).norm(), 1e-12 * expected.norm());
  }
  // Sign checks by hand: faster front rotor pitches the nose up (+τθ); faster left rotor rolls
  // right (+τφ, right side down); faster rotor 1 yaws clockwise seen from above (+τψ about down).
  const Vec4 hover = Vec4::Constant(400.0);
  EXPECT_GT(mixer.wrench_from_speeds(hover + Vec4(0, 0, 10, 0))(2), 0.0);
  EXPECT_GT(mixer.wrench_from_speeds(hover + Vec4(0, 10, 0, 0))(1), 0.0);
  EXPECT_GT(mixer.wrench_from_speeds(hover + Vec4(10, 0, 0, 0))(3), 0.0);
}

TEST(RotorMixer, FeasibleRequestsRoundTrip) {
  std::mt19937 rng(22);
  for (MixerPriority priority :
       {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
    const RotorMixer mixer(kVehicle, kLimits, priority);
    for (int i = 0; i < 1000; ++i) {
      const Vec4 w = random_speeds(rng, 101.0, 837.0);
      const Vec4 request = mixer.wrench_from_speeds(w);
      const MixerOutput out = mixer.mix(request(0), request.tail<3>());
      EXPECT_FALSE(out.report.saturated);
      EXPECT_LT((out.rotor_speeds_radps - w).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((mixer.wrench_from_speeds(out.rotor_speeds_radps) - request).cwiseAbs().maxCoeff(),
                1e-9);
      EXPECT_LT(out.report.given_up.cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(RotorMixer, HugeYawTorqueGivesUpYawOnly) {
  const RotorMixer mixer(kVehicle, kLimits);
  const double hover_N = kVehicle.mass_kg * kVehicle.gravity_mps2;
  const Vec3 torque(0.05, -0.08, 2.0);  // yaw far beyond c·(w_max² − w_min²)·2 ≈ 1.1 N m
  const MixerOutput out = mixer.mix(hover_N, torque);
  const MixerReport& r = out.report;
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.achieved(0), hover_N, 1e-9);
  EXPECT_NEAR(r.achieved(1), torque(0), 1e-9);
  EXPECT_NEAR(r.achieved(2), torque(1), 1e-9);
  EXPECT_GT(r.achieved(3), 0.0);
  EXPECT_LT(r.achieved(3), torque(2));
  EXPECT_NEAR(r.given_up(3), torque(2) - r.achieved(3), 1e-12);
  EXPECT_TRUE(r.rotor_at_limit[0] || r.rotor_at_limit[1] || r.rotor_at_limit[2] ||
              r.rotor_at_limit[3]);
  expect_within_limits(out.rotor_speeds_radps, kLimits);
  // Maximal: a little more yaw than achieved is already infeasible at this thrust and roll/pitch.
  const MixerOutput more = mixer.mix(hover_N, Vec3(torque(0), torque(1), r.achieved(3) * 1.001));
  EXPECT_TRUE(more.report.saturated);
}

TEST(RotorMixer, ThrustFirstScalesRollPitchTogetherAndKeepsThrust) {
  const RotorMixer mixer(kVehicle, kLimits, MixerPriority::thrust_roll_pitch_yaw);
  const double thrust = 45.0;  // near the 50.6 N maximum
  const Vec3 torque(1.0, 0.6, 0.01);
  const MixerOutput out = mixer.mix(thrust, torque);
  const MixerReport& r = out.report;
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.achieved(0), thrust, 1e-9);
  const double ratio = r.achieved(1) / torque(0);
  EXPECT_GT(ratio, 0.0);
  EXPECT_LT(ratio, 1.0);
  EXPECT_NEAR(r.achieved(2) / torque(1), ratio, 1e-9);  // torque direction kept
  expect_within_limits(out.rotor_speeds_radps, kLimits);
}

TEST(RotorMixer, RollPitchFirstKeepsAttitudeTorqueAndGivesUpThrust) {
  const RotorMixer mixer(kVehicle, kLimits, MixerPriority::roll_pitch_thrust_yaw);
  const double thrust = 45.0;
  const Vec3 torque(1.0, 0.6, 0.0);
  const MixerOutput out = mixer.mix(thrust, torque);
  const MixerReport& r = out.report;
  EXPECT_TRUE(r.saturated);
  EXPECT_NEAR(r.achieved(1), torque(0), 1e-9);
  EXPECT_NEAR(r.achieved(2), torque(1), 1e-9);
  EXPECT_LT(r.achieved(0), thrust);
  EXPECT_GT(r.given_up(0), 0.0);
  expect_within_limits(out.rotor_speeds_radps, kLimits);
}

TEST(RotorMixer, InfeasibleThrustSaturatesAllRotors) {
  const RotorMixer mixer(kVehicle, kLimits);
  const MixerOutput high = mixer.mix(100.0, Vec3::Zero());
  EXPECT_TRUE(high.report.saturated);
  EXPECT_LT((high.rotor_speeds_radps - Vec4::Constant(838.0)).norm(), 1e-9);
  const MixerOutput low = mixer.mix(-3.0, Vec3(0.1, 0.0, 0.0));
  EXPECT_TRUE(low.report.saturated);
  EXPECT_LT((low.rotor_speeds_radps - Vec4::Constant(100.0)).norm(), 1e-9);
  for (bool at_limit : low.report.rotor_at_limit) EXPECT_TRUE(at_limit);
}

TEST(RotorMixer, LimitsAlwaysHoldAndReportIsConsistent) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> thrust(-20.0, 80.0), torque(-3.0, 3.0);
  for (MixerPriority priority :
       {MixerPriority::thrust_roll_pitch_yaw, MixerPriority::roll_pitch_thrust_yaw}) {
    const RotorMixer mixer(kVehicle, kLimits, priority);
    for (int i = 0; i < 5000; ++i) {
      const double u = thrust(rng);
      const Vec3 tau(torque(rng), torque(rng), torque(rng));
      const MixerOutput out = mixer.mix(u, tau);
      expect_within_limits(out.rotor_speeds_radps, kLimits);
      const MixerReport& r = out.report;
      EXPECT_LT((r.achieved - mixer.wrench_from_speeds(out.rotor_speeds_radps)).norm(), 1e-12);
      EXPECT_LT((r.requested - r.achieved - r.given_up).norm(), 1e-12);
      if (!r.saturated) {
        EXPECT_LT(r.given_up.cwiseAbs().maxCoeff(), 1e-9);
      }
      // Whatever is kept keeps its sign: the mixer never reverses a torque.
      for (int k = 1; k < 4; ++k) {
        EXPECT_GE(r.achieved(k) * r.requested(k), -1e-12);
        EXPECT_LE(std::abs(r.achieved(k)), std::abs(r.requested(k)) + 1e-9);
      }
    }
  }
}

// Independent check of the priority order by a generic search: s = t·1 + α d_rp + β d_y must lie
// in the box. For fixed (t, α) the feasible β form an interval (one linear constraint pair per
// rotor); the feasible α for fixed t form an interval [0, α*] (convexity), found by bisection.
struct Parts {
  double t;
  Vec4 d_rp, d_y;
};
Parts split(double u, const Vec3& tau) {
  const double l = kVehicle.arm_length_m, rho = kVehicle.thrust_coeff_Ns2,
               c = kVehicle.drag_coeff_Nms2;
  const double a = tau(1) / (2 * l * rho), b = tau(0) / (2 * l * rho), k = tau(2) / (4 * c);
  return {u / (4 * rho), Vec4(-a, b, a, -b), Vec4(k, -k, k, -k)};
}
// The largest β in [0, 1] feasible at (t, α), or −1 if none.
// The box is widened by 1e-9 s_max to absorb rounding in the (t, α) recovered from a result.
double max_beta(const Parts& p, double t, double alpha) {
  const double slack = 1e-9 * kLimits.max_speed_radps * kLimits.max_speed_radps;
  const double s_min = kLimits.min_speed_radps * kLimits.min_speed_radps - slack;
  const double s_max = kLimits.max_speed_radps * kLimits.max_speed_radps + slack;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double base = t + alpha * p.d_rp(i), q = p.d_y(i);
    if (q == 0.0) {
      if (base < s_min || base > s_max) return -1.0;
      continue;
    }
    const double b1 = (s_min - base) / q, b2 = (s_max - base) / q;
    lo = std::max(lo, std::min(b1, b2));
    hi = std::min(hi, std::max(b1, b2));
  }
  return lo <= hi ? hi : -1.0;
}
double max_alpha(const Parts& p, double t) {
  if (max_beta(p, t, 1.0) >= 0.0) return 1.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (max_beta(p, t, mid) >= 0.0 ? lo : hi) = mid;
  }
  return lo;
}

TEST(RotorMixer, ThrustFirstPriorityMatchesAGenericSearch) {
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> thrust(2.0, 55.0), torque(-1.5, 1.5);
  const RotorMixer mixer(kVehicle, kLimits, MixerPriority::thrust_roll_pitch_yaw);
  const double s_min = kLimits.min_speed_radps * kLimits.min_speed_radps;
  const double s_max = kLimits.max_speed_radps * kLimits.max_speed_radps;
  int partial_roll_pitch = 0, partial_yaw = 0;
  for (int i = 0; i < 3000; ++i) {
    const double u = thrust(rng);
    const Vec3 tau(torque(rng), torque(rng), 0.3 * torque(rng));
    const MixerOutput out = mixer.mix(u, tau);
    const Parts p = split(u, tau);
    const double t = std::clamp(p.t, s_min, s_max);
    const double alpha = max_alpha(p, t), beta = max_beta(p, t, alpha);
    const Vec4& got = out.report.achieved;
    EXPECT_NEAR(got(0), 4 * kVehicle.thrust_coeff_Ns2 * t, 1e-9) << i;
    EXPECT_NEAR(got(1), alpha * tau(0), 1e-6) << i;
    EXPECT_NEAR(got(2), alpha * tau(1), 1e-6) << i;
    EXPECT_NEAR(got(3), beta * tau(2), 1e-6) << i;
    partial_roll_pitch += alpha < 1.0;
    partial_yaw += alpha == 1.0 && beta < 1.0;
  }
  EXPECT_GT(partial_roll_pitch, 100);  // the sample exercised both kinds of saturation
  EXPECT_GT(partial_yaw, 100);
}

TEST(RotorMixer, RollPitchFirstPriorityMatchesAGenericSearch) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> thrust(-5.0, 60.0), torque(-3.0, 3.0);
  const RotorMixer mixer(kVehicle, kLimits, MixerPriority::roll_pitch_thrust_yaw);
  const double s_min = kLimits.min_speed_radps * kLimits.min_speed_radps;
  const double s_max = kLimits.max_speed_radps * kLimits.max_speed_radps;
  const double step = 1e-6 * s_max;  // a nudge of t towards the request
  int thrust_moved = 0;
  for (int i = 0; i < 3000; ++i) {
    const double u = thrust(rng);
    const Vec3 tau(torque(rng), torque(rng), 0.3 * torque(rng));
    const MixerOutput out = mixer.mix(u, tau);
    const Parts p = split(u, tau);
    const Vec4& got = out.report.achieved;
    const double t = got(0) / (4 * kVehicle.thrust_coeff_Ns2);
    // Roll/pitch scaled only by the width of the speed range.
    const double span = std::max(std::abs(p.d_rp(0)), std::abs(p.d_rp(1)));
    const double alpha = std::min(1.0, 0.5 * (s_max - s_min) / span);
    EXPECT_NEAR(got(1), alpha * tau(0), 1e-6) << i;
    EXPECT_NEAR(got(2), alpha * tau(1), 1e-6) << i;
    ASSERT_GE(max_beta(p, t, alpha), 0.0) << i;
    // t is as near the request as any feasible t: one step closer is infeasible.
    if (std::abs(t - p.t) > step) {
      ++thrust_moved;
      const double closer = t + (p.t > t ? step : -step);
      EXPECT_LT(max_beta(p, closer, alpha * (1.0 - 1e-9)), 0.0) << i;
    }
    EXPECT_NEAR(got(3), max_beta(p, t, alpha) * tau(2), 1e-6) << i;
  }
  EXPECT_GT(thrust_moved, 100);
}

TEST(RotorMixer, NonFiniteRequestGivesMinimumSpeedAndFlag) {
  const RotorMixer mixer(kVehicle, kLimits);
  const MixerOutput out = mixer.mix(std::nan(""), Vec3::Zero());
  EXPECT_TRUE(out.report.input_invalid);
  EXPECT_TRUE(out.rotor_speeds_radps.allFinite());
  EXPECT_LT((out.rotor_speeds_radps - Vec4::Constant(100.0)).norm(), 1e-12);
}

TEST(RotorLimits, ValidateNamesTheField) {
  RotorLimits limits{-1.0, 838.0};
  try {
    limits.validate();
    FAIL() << "negative minimum speed accepted";
  } catch (const check::ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_limits.min_speed_radps"), std::string::npos);
  }
  limits = RotorLimits{500.0, 400.0};
  EXPECT_THROW(limits.validate(), check::ParameterError);
  EXPECT_NO_THROW(RotorLimits{}.validate());
}

}  // namespace
}  // namespace aerowrench::control
