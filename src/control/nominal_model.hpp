#pragma once
// The nominal rotational model (4b) of the paper in Euler-angle coordinates:
// M(η)η̈ + C(η, η̇)η̇ = Q(η)ᵀτ_b + τ_u, with M(η) = Q(η)ᵀ I_b Q(η).
//
// C is NOT the closed form printed under (4b). That one, QᵀS(Qη̇)I_bQ + QᵀI_bQ̇, gives the right
// C(η, η̇)η̇ but satisfies neither (8) Ṁ = C + Cᵀ nor vᵀ(Ṁ − 2C)v = 0 for arbitrary v, which the
// estimator (12) (its Cᵀη̇ term) and the passivity of (15) rely on. With ω = Qη̇ the body-frame
// rigid-body term ω × I_bω is written as −S(I_bω)ω, whose matrix −S(I_bω) is skew-symmetric:
//   C(η, η̇) = −Qᵀ S(I_b Q η̇) Q + Qᵀ I_b Q̇.
// Then Ṁ − 2C = (Q̇ᵀI_bQ − QᵀI_bQ̇) + 2QᵀS(I_bω)Q is skew and C + Cᵀ = Ṁ, for every v.

#include "control/euler_kinematics.hpp"
#include "control/types.hpp"

namespace aerowrench::control {

// A factorization C(η, η̇) [kg m²/s] of (4b) at the attitude whose sines and cosines are `trig`:
// euler_coriolis_matrix, or, only to demonstrate the paper's misprint,
// euler_coriolis_matrix_as_printed. (The callers have the trig of η already: the controller and
// the estimator form it once per sample.)
using CoriolisMatrixFn = Mat3 (*)(const EulerTrig& trig, const Vec3& eta_dot_radps,
                                  const Mat3& inertia_body_kgm2);

// M(η) = Qᵀ I_b Q, (4b).
Mat3 euler_inertia_matrix(const Vec3& eta_rad, const Mat3& inertia_body_kgm2);
Mat3 euler_inertia_matrix(const EulerTrig& trig, const Mat3& inertia_body_kgm2);

// dM/dt along η̇.
Mat3 euler_inertia_matrix_derivative(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                     const Mat3& inertia_body_kgm2);

// C(η, η̇) satisfying (6), (8) and skew-symmetry of Ṁ − 2C (see the file comment).
Mat3 euler_coriolis_matrix(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                           const Mat3& inertia_body_kgm2);
Mat3 euler_coriolis_matrix(const EulerTrig& trig, const Vec3& eta_dot_radps,
                           const Mat3& inertia_body_kgm2);

// C(η, η̇)ᵀη̇ of that factorization without forming C: with ω = Qη̇ and h = I_bω,
//   Cᵀη̇ = QᵀS(h)Qη̇ + Q̇ᵀI_bQη̇ = Qᵀ(h × ω) + Q̇ᵀh   (the estimator's (12) and (4b) by (8)).
Vec3 euler_coriolis_transpose_times_rate(const EulerTrig& trig, const Vec3& eta_dot_radps,
                                         const Mat3& inertia_body_kgm2);
// The same with Q(η) and ω = Q η̇ [rad/s] already at hand.
Vec3 euler_coriolis_transpose_times_rate(const EulerTrig& trig, const Mat3& Q,
                                         const Vec3& omega_B_radps, const Vec3& eta_dot_radps,
                                         const Mat3& inertia_body_kgm2);

// The closed form printed under (4b). Kept only so tests can show it fails (8); never use it.
Mat3 euler_coriolis_matrix_as_printed(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                      const Mat3& inertia_body_kgm2);
Mat3 euler_coriolis_matrix_as_printed(const EulerTrig& trig, const Vec3& eta_dot_radps,
                                      const Mat3& inertia_body_kgm2);

}  // namespace aerowrench::control
