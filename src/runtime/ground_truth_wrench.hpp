#pragma once
// The unknown wrench the estimator is trying to find (docs/design.md "Ground truth for the
// estimator"): the residual of the nominal model (4) under the commanded inputs,
//   f_u = m p̈ − m g + u R(η) i₃                     from (4a), Σi [N]
//   τ_u = M(η)η̈ + C(η, η̇)η̇ − Q(η)ᵀτ_b              from (4b), Euler coordinates [N m]
// averaged over a control period so it compares with a 100 Hz estimate. With (8),
// M η̈ + C η̇ = d(M η̇)/dt − Cᵀη̇, so the period averages are exact differences of momentum,
//   f̄_u = m Δṗ/T − m g + ⟨u R i₃⟩,   τ̄_u = Δ(M η̇)/T − ⟨Cᵀη̇ + Qᵀτ_b⟩,
// with ⟨·⟩ the mean over the physics steps of the period (states at the start of each step,
// as Bullet's semi-implicit step uses them). m, I_b, g are the nominal ones the controller knows.

#include "control/euler_kinematics.hpp"
#include "control/types.hpp"
#include "control/vehicle_params.hpp"
#include "runtime/frame_adapter.hpp"

namespace aerowrench::runtime {

class GroundTruthWrench {
 public:
  explicit GroundTruthWrench(const control::VehicleParams& nominal);

  // At t_k: the state, eta_trig = control::EulerTrig(state.eta_rad), and the command acting over
  // [t_k, t_{k+1}]. At the state the last end_period was given, it reuses that M(η)η̇.
  void begin_period(const BodyStatePaper& state, const control::EulerTrig& eta_trig,
                    double thrust_N, const control::Vec3& torque_B_Nm);
  // At the start of every physics step of the period: the state and the step's length dt_s [s].
  void add_step(const StepStatePaper& state, double dt_s);
  // At t_{k+1}: [f̄_u Σi [N]; τ̄_u [N m]] over the period; eta_trig as in begin_period.
  control::Vec6 end_period(const BodyStatePaper& state, const control::EulerTrig& eta_trig);

 private:
  control::VehicleParams nominal_;
  double thrust_N_ = 0.0;
  control::Vec3 torque_B_Nm_ = control::Vec3::Zero();
  control::Vec3 p_dot_start_ = control::Vec3::Zero();
  control::Vec3 momentum_eta_start_ = control::Vec3::Zero();  // M(η)η̇ at t_k
  control::Vec3 force_integral_ = control::Vec3::Zero();      // ∫ u R i₃ dt
  control::Vec3 moment_integral_ = control::Vec3::Zero();     // ∫ (Cᵀη̇ + Qᵀτ) dt
  double duration_s_ = 0.0;
  // M(η)η̇ at the state of the last end_period, and that state's η, η̇.
  bool has_end_ = false;
  control::Vec3 momentum_eta_end_ = control::Vec3::Zero();
  control::Vec3 eta_end_rad_ = control::Vec3::Zero();
  control::Vec3 eta_dot_end_radps_ = control::Vec3::Zero();
};

}  // namespace aerowrench::runtime
