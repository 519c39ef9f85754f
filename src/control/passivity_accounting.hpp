#pragma once
// The energy balance of the closed loop (20) of Section 5, per control period, with the true
// unknown wrench (docs/passivity.md).
//
// (20a) m ë_p + D_p ė_p + K_p e_p = u δ(η_d, e_η) + f̃ is passive from the port force u δ + f̃ to
// ė_p with the storage
//   S_p = ½ m ė_pᵀė_p + ½ e_pᵀK_p e_p,      Ṡ_p = ė_pᵀ(u δ + f̃) − ė_pᵀD_p ė_p.
// (20b) M(η) v̇_η + (C(η, η̇) + D_o) v_η + K_o e_η = τ̃, with v_η = ė_η + ν e_η, is passive from τ̃
// to v_η with the storage
//   S_o = ½ v_ηᵀM(η) v_η + ½ e_ηᵀK_o e_η,   Ṡ_o = v_ηᵀτ̃ − v_ηᵀD_o v_η − ν e_ηᵀK_o e_η,
// which needs Ṁ = C + Cᵀ (8). The paper's own Lyapunov function of Appendix B, (B.1), is
// V_2 = S_o + ν e_ηᵀD_o e_η; it has the same port v_ηᵀτ̃ and the dissipation of its Λ_2,
// ė_ηᵀD_o ė_η + ν² e_ηᵀD_o e_η + ν e_ηᵀK_o e_η (lyapunov_rotational_J gives it).
//
// Everything is evaluated on the true state against the controller's reference: e_p = p − p_d,
// e_η = η − η_d (e_ψ wrapped), with the η_d, η̇_d and u the controller computed at the sample.
// δ of (18) takes the attitude that satisfies (16), the inversion's output: (17) and so (20a)
// follow from (16) with it; the reference filter's lag behind it is part of u δ.
// f̃ = f_u − f̂ and τ̃ = τ_u − τ̂ take the estimate the controller fed forward (zero without
// compensation, Remark 4). On the continuous-time loop of (20) the balance
//   residual = dS/dt − (port power − dissipation)
// is zero; what a sampled implementation adds (zero-order hold, compute delay, the inversion's
// guards, a C without Ṁ − 2C skew such as the one printed under (4b)) shows in it. Motor lag,
// saturation and model mismatch are part of the unknown wrench, so they enter through f̃, τ̃.
// Frames: the paper's (Σi z down, Euler coordinates for moments).

#include "control/controller_params.hpp"
#include "control/euler_kinematics.hpp"
#include "control/types.hpp"

namespace aerowrench::control {

// The gains and nominal values the storage is built from: those the controller uses.
struct PassivityParams {
  double mass_kg = 1.2;                               // m of (20a) [kg]
  Mat3 inertia_body_kgm2 = Mat3::Identity();          // I_b of M(η) = QᵀI_bQ [kg m²]
  Vec3 position_stiffness_N_per_m = Vec3::Zero();     // K_p [N/m]
  Vec3 position_damping_Ns_per_m = Vec3::Zero();      // D_p [N s/m]
  Vec3 attitude_stiffness_Nm_per_rad = Vec3::Zero();  // K_o [N m/rad]
  Vec3 attitude_damping_Nms_per_rad = Vec3::Zero();   // D_o [N m s/rad]
  double coupling_per_s = 0.0;                        // ν of (14) [1/s]
};

// The params of a controller: its gains, the nominal m and I_b.
PassivityParams passivity_params(const ControllerParams& controller, double mass_kg,
                                 const Mat3& inertia_body_kgm2);

// One sample, paper frames.
struct PassivitySample {
  Vec3 p_I_m = Vec3::Zero();               // true p [m]
  Vec3 p_dot_I_mps = Vec3::Zero();         // true ṗ [m/s]
  Vec3 eta_rad = Vec3::Zero();             // true η [rad]
  Vec3 eta_dot_radps = Vec3::Zero();       // true η̇ [rad/s]
  Vec3 p_d_I_m = Vec3::Zero();             // p_d [m]
  Vec3 p_dot_d_I_mps = Vec3::Zero();       // ṗ_d [m/s]
  Vec3 eta_d_rad = Vec3::Zero();           // η_d of the controller [rad]
  Vec3 eta_dot_d_radps = Vec3::Zero();     // η̇_d of the controller [rad/s]
  Vec3 eta_inverted_d_rad = Vec3::Zero();  // (φ_d, θ_d, ψ_d) satisfying (16), unfiltered [rad]
  double thrust_N = 0.0;                   // u of the controller, (21a) [N]
  Vec3 f_u_I_N = Vec3::Zero();             // true unknown force f_u, (4a) [N]
  Vec3 tau_u_Nm = Vec3::Zero();            // true unknown moment τ_u, Euler coordinates (4b) [N m]
  Vec3 f_hat_used_I_N = Vec3::Zero();      // f̂_u fed forward in (16) (zero without) [N]
  Vec3 tau_hat_used_Nm = Vec3::Zero();     // τ̂_u fed forward in (15) (zero without) [N m]
};

// The terms of both balances at one sample.
struct PassivityTerms {
  double storage_translational_J = 0.0;      // S_p
  double storage_rotational_J = 0.0;         // S_o
  double port_power_translational_W = 0.0;   // ė_pᵀ(u δ + f̃)
  double port_power_rotational_W = 0.0;      // v_ηᵀτ̃
  double port_power_wrench_W = 0.0;          // ė_pᵀf̃ + v_ηᵀτ̃: the unknown wrench's share
  double dissipation_translational_W = 0.0;  // ė_pᵀD_p ė_p
  double dissipation_rotational_W = 0.0;     // v_ηᵀD_o v_η + ν e_ηᵀK_o e_η
  double lyapunov_rotational_J = 0.0;        // V_2 of (B.1) = S_o + ν e_ηᵀD_o e_η
};

PassivityTerms passivity_terms(const PassivitySample& sample, const PassivityParams& params);
// The same with trig = EulerTrig(sample.eta_rad), computed once by a caller that has it.
PassivityTerms passivity_terms(const PassivitySample& sample, const EulerTrig& trig,
                               const PassivityParams& params);

// The balance over one interval [t_{k−1}, t_k] of length interval_s [s] > 0:
//   residual = (S_k − S_{k−1})/Δt − ½[(P − D)_{k−1} + (P − D)_k]   (trapezoidal rule) [W],
// per subsystem. NaN when interval_s is not > 0.
struct PassivityBalance {
  double residual_translational_W = 0.0;
  double residual_rotational_W = 0.0;
};
PassivityBalance passivity_balance(const PassivityTerms& previous, const PassivityTerms& current,
                                   double interval_s);

}  // namespace aerowrench::control
