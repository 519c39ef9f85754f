#include "runtime/ground_truth_wrench.hpp"

#include "control/euler_kinematics.hpp"
#include "control/nominal_model.hpp"

namespace aerowrench::runtime {

GroundTruthWrench::GroundTruthWrench(const control::VehicleParams& nominal) : nominal_(nominal) {}

void GroundTruthWrench::begin_period(const BodyStatePaper& state,
                                     const control::EulerTrig& eta_trig, double thrust_N,
                                     const control::Vec3& torque_B_Nm) {
  thrust_N_ = thrust_N;
  torque_B_Nm_ = torque_B_Nm;
  p_dot_start_ = state.p_dot_I_mps;
  if (has_end_ && state.eta_rad == eta_end_rad_ && state.eta_dot_radps == eta_dot_end_radps_) {
    momentum_eta_start_ = momentum_eta_end_;
  } else {
    momentum_eta_start_ = control::euler_inertia_matrix(eta_trig, nominal_.inertia_body_kgm2) *
                          state.eta_dot_radps;  // (7)
  }
  force_integral_.setZero();
  moment_integral_.setZero();
  duration_s_ = 0.0;
}

void GroundTruthWrench::add_step(const StepStatePaper& state, double dt_s) {
  force_integral_ += dt_s * thrust_N_ * state.R_I_B.col(2);  // u R i₃
  const control::Vec3 CT_eta_dot = control::euler_coriolis_transpose_times_rate(
      state.trig, state.Q, state.omega_B_radps, state.eta_dot_radps, nominal_.inertia_body_kgm2);
  moment_integral_ += dt_s * (CT_eta_dot + state.Q.transpose() * torque_B_Nm_);  // (9)
  duration_s_ += dt_s;
}

control::Vec6 GroundTruthWrench::end_period(const BodyStatePaper& state,
                                            const control::EulerTrig& eta_trig) {
  const double T = duration_s_;
  const control::Vec3 g_I(0.0, 0.0, nominal_.gravity_mps2);
  const control::Vec3 momentum_eta_end =
      control::euler_inertia_matrix(eta_trig, nominal_.inertia_body_kgm2) * state.eta_dot_radps;
  has_end_ = true;
  momentum_eta_end_ = momentum_eta_end;
  eta_end_rad_ = state.eta_rad;
  eta_dot_end_radps_ = state.eta_dot_radps;
  control::Vec6 wrench;
  wrench.head<3>() = nominal_.mass_kg * (state.p_dot_I_mps - p_dot_start_) / T -
                     nominal_.mass_kg * g_I + force_integral_ / T;                         // (4a)
  wrench.tail<3>() = (momentum_eta_end - momentum_eta_start_) / T - moment_integral_ / T;  // (4b)
  return wrench;
}

}  // namespace aerowrench::runtime
