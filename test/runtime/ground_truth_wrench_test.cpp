// Tests of runtime/ground_truth_wrench: the unknown wrench of a motion known in closed form, and
// the momentum M(η)η̇ that begin_period takes over from the last end_period only at its state.

#include "runtime/ground_truth_wrench.hpp"

#include <gtest/gtest.h>

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {
namespace {

using control::Vec3;

constexpr double kDt_s = 1e-3;  // physics step
constexpr int kSteps = 10;      // per period

control::VehicleParams nominal() {
  control::VehicleParams p;
  p.mass_kg = 1.2;
  p.inertia_body_kgm2 = Vec3(3.4e-3, 3.6e-3, 4.7e-3).asDiagonal();
  p.gravity_mps2 = 9.81;
  return p;
}

// Falling freely (ṗ = g t, z down in Σi) while spinning at yaw_rate_radps about the vertical
// body axis, level.
BodyStatePaper falling_spin(double t_s, double yaw_rate_radps) {
  BodyStatePaper s;
  s.p_dot_I_mps = Vec3(0.0, 0.0, nominal().gravity_mps2 * t_s);
  s.p_I_m = 0.5 * t_s * s.p_dot_I_mps;
  s.eta_rad = Vec3(0.0, 0.0, 0.3 + yaw_rate_radps * t_s);
  s.eta_dot_radps = Vec3(0.0, 0.0, yaw_rate_radps);
  s.omega_B_radps = s.eta_dot_radps;  // Q(η) = I when level
  return s;
}

// One period from t0_s of the motion `state_at`, under thrust_N and torque_B_Nm, begun at
// `start` (the motion's state at t0_s unless a test says otherwise).
template <class StateAt>
control::Vec6 fly_period(GroundTruthWrench& truth, const BodyStatePaper& start, double t0_s,
                         StateAt state_at, double thrust_N, const Vec3& torque_B_Nm) {
  truth.begin_period(start, control::EulerTrig(start.eta_rad), thrust_N, torque_B_Nm);
  for (int i = 0; i < kSteps; ++i) {
    const BodyStatePaper s = state_at(t0_s + i * kDt_s);
    truth.add_step(to_paper_step(s, control::EulerTrig(s.eta_rad)), kDt_s);
  }
  const BodyStatePaper end = state_at(t0_s + kSteps * kDt_s);
  return truth.end_period(end, control::EulerTrig(end.eta_rad));
}

// A torque-free spin about a principal axis in free fall moves as if nothing acted on it: all the
// commanded thrust and torque are unknown wrench of the opposite sign, f_u = u R i₃ = [0 0 u]
// and τ_u = −Qᵀτ = −τ (level: Q = I). To 1e-12 of the command.
TEST(GroundTruthWrench, AFreeSpinInFreeFallLeavesTheWholeCommandUnexplained) {
  GroundTruthWrench truth(nominal());
  const auto motion = [](double t) { return falling_spin(t, 2.0); };
  const double thrust_N = 11.0;
  const Vec3 torque_B_Nm(0.02, -0.03, 0.01);
  const control::Vec6 w = fly_period(truth, motion(0.0), 0.0, motion, thrust_N, torque_B_Nm);
  EXPECT_LT((w.head<3>() - Vec3(0.0, 0.0, thrust_N)).norm(), 1e-12 * thrust_N);
  EXPECT_LT((w.tail<3>() + torque_B_Nm).norm(), 1e-12 * torque_B_Nm.norm());
}

// Rolling, pitching and yawing at once, so that M(η) changes with every angle and η̇ with time
// (kinematics only: the ground truth takes any sequence of states).
BodyStatePaper tumbling(double t_s) {
  BodyStatePaper s;
  s.p_dot_I_mps = Vec3(0.5 * t_s, -0.2, 1.0 + 3.0 * t_s);
  s.p_I_m = Vec3(0.1, 0.2, -1.0) + t_s * s.p_dot_I_mps;
  s.eta_rad = Vec3(0.3 + 0.8 * t_s, -0.4 + 0.5 * t_s * t_s, 1.0 + 1.5 * t_s);
  s.eta_dot_radps = Vec3(0.8, t_s, 1.5);
  s.omega_B_radps = control::euler_rate_to_body_rate(s.eta_rad) * s.eta_dot_radps;  // (1c)
  return s;
}

// Period after period the start's M(η)η̇ is the one the last end_period computed at that state;
// begun anywhere else (a test driving it by hand, a state moved between periods: another η̇, or
// another roll or pitch, on which M(η) depends) it is computed afresh. Either way each period
// equals a fresh GroundTruthWrench's, bit for bit, and a moved start changes the answer (so that
// the comparison can tell the two apart).
TEST(GroundTruthWrench, APeriodBegunAtAnotherStateThanTheLastEndIsItsOwn) {
  const double T = kSteps * kDt_s;
  const double thrust_N = 10.0;
  const Vec3 torque_B_Nm(0.01, 0.02, -0.01);
  const BodyStatePaper end_of_first = tumbling(T);
  BodyStatePaper other_rate = end_of_first, other_roll = end_of_first, other_pitch = end_of_first;
  other_rate.eta_dot_radps += Vec3(0.4, -0.2, 0.3);
  other_roll.eta_rad[0] += 0.2;
  other_pitch.eta_rad[1] += 0.2;
  GroundTruthWrench reference(nominal());
  const control::Vec6 unmoved =
      fly_period(reference, end_of_first, T, tumbling, thrust_N, torque_B_Nm);
  for (const BodyStatePaper& start : {end_of_first, other_rate, other_roll, other_pitch}) {
    GroundTruthWrench chained(nominal());
    fly_period(chained, tumbling(0.0), 0.0, tumbling, thrust_N, torque_B_Nm);
    const control::Vec6 second = fly_period(chained, start, T, tumbling, thrust_N, torque_B_Nm);
    GroundTruthWrench fresh(nominal());
    const control::Vec6 alone = fly_period(fresh, start, T, tumbling, thrust_N, torque_B_Nm);
    EXPECT_TRUE(second == alone) << second.transpose() << " vs " << alone.transpose();
    const bool moved = !(start.eta_rad == end_of_first.eta_rad &&
                         start.eta_dot_radps == end_of_first.eta_dot_radps);
    EXPECT_EQ(!(second == unmoved), moved) << second.transpose() << " vs " << unmoved.transpose();
  }
}

}  // namespace
}  // namespace aerowrench::runtime
