#pragma once
// Inner loop of Section 5, (14)–(15):
//   η̇_r = η̇_d − ν e_η                                                    (14)
//   τ_b = Q(η)^{−T} (M(η) η̈_r + C(η, η̇) η̇_r − τ̂_u − D_o v_η − K_o e_η)    (15)
// with e_η = η − η_d (e_ψ wrapped into (−π, π]), ė_η = η̇ − η̇_d, η̈_r = η̈_d − ν ė_η and
// v_η = ė_η + ν e_η. M and C are the nominal model's (nominal_model.hpp; C is the corrected
// factorization with Ṁ = C + Cᵀ, which the passivity of (20b) needs). With the nominal model and
// τ_u = τ̂_u this gives the closed loop (20b): M v̇_η + (C + D_o) v_η + K_o e_η = 0.
// Singular at θ = ±π/2 (Q is not invertible; Assumption 1).

#include "control/attitude_reference_filter.hpp"
#include "control/controller_params.hpp"
#include "control/nominal_model.hpp"
#include "control/types.hpp"

namespace aerowrench::control {

struct AttitudeControlResult {
  Vec3 torque_B_Nm = Vec3::Zero();      // τ_b, (15), body frame (z down)
  Vec3 e_eta_rad = Vec3::Zero();        // e_η (e_ψ wrapped)
  Vec3 e_eta_dot_radps = Vec3::Zero();  // ė_η
  Vec3 v_eta_radps = Vec3::Zero();      // v_η = ė_η + ν e_η
};

// eta_rad, eta_dot_radps: measured η, η̇. tau_hat_u_Nm: τ̂_u of (12) in Euler coordinates
// (pass zero to drop the compensation, Remark 4). inertia_body_kgm2: nominal I_b. coriolis: the
// C of (15); only a demonstration of the paper's misprint passes the printed one
// (docs/passivity.md: it breaks the passivity of (20b)).
AttitudeControlResult attitude_control(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                       const AttitudeReference& reference, const Vec3& tau_hat_u_Nm,
                                       const AttitudeGains& gains, const Mat3& inertia_body_kgm2,
                                       CoriolisMatrixFn coriolis = &euler_coriolis_matrix);

}  // namespace aerowrench::control
