#pragma once
// ZYX Euler-angle kinematics of the paper, Section 3: η = [φ θ ψ]ᵀ (roll, pitch, yaw),
// R(η) = Rz(ψ)Ry(θ)Rx(φ) maps body-frame vectors into the inertial frame Σi (z down), and
// ω_b = Q(η)η̇ is the body angular velocity, eq. (1c). Singular at θ = ±π/2 (Assumption 1).

#include "control/types.hpp"

namespace aerowrench::control {

// S(a) with S(a)b = a × b.
Mat3 skew(const Vec3& a);

// The sines and cosines of η, to build several of the matrices below at one η from one set.
struct EulerTrig {
  EulerTrig() = default;  // those of η = 0
  explicit EulerTrig(const Vec3& eta_rad);
  // Those of η = euler_from_rotation(R_I_B), read from the entries of R_I_B without a sine or a
  // cosine: with the bottom row [−sθ, sφcθ, cφcθ] and the first column cθ[cψ, sψ, ·]ᵀ of R(η),
  // (sφ, cφ) is the bottom row's last two entries over their length, (sψ, cψ) the first column's
  // first two over theirs, sθ = −R(2,0) and cθ = √(1 − sθ²) ≥ 0. Where the pitch is ±π/2 (the
  // singularity of Assumption 1) and a length is 0, the angles' own sines and cosines.
  explicit EulerTrig(const Mat3& R_I_B);
  double sin_phi = 0.0, cos_phi = 1.0, sin_theta = 0.0, cos_theta = 1.0, sin_psi = 0.0,
         cos_psi = 1.0;
};

// R_b(η), the rotation matrix printed under (1).
Mat3 rotation_from_euler(const Vec3& eta_rad);
Mat3 rotation_from_euler(const EulerTrig& trig);

// Q(η) of (1c): ω_b = Q(η)η̇.
Mat3 euler_rate_to_body_rate(const Vec3& eta_rad);
Mat3 euler_rate_to_body_rate(const EulerTrig& trig);

// Q(η)⁻¹: η̇ = Q(η)⁻¹ω_b, (1c) inverted in closed form; cθ ≠ 0.
Mat3 body_rate_to_euler_rate(const EulerTrig& trig);

// dQ/dt along η̇.
Mat3 euler_rate_to_body_rate_derivative(const Vec3& eta_rad, const Vec3& eta_dot_radps);
Mat3 euler_rate_to_body_rate_derivative(const EulerTrig& trig, const Vec3& eta_dot_radps);

// Inverse of rotation_from_euler for θ in (−π/2, π/2); φ, ψ in (−π, π].
Vec3 euler_from_rotation(const Mat3& R);

}  // namespace aerowrench::control
