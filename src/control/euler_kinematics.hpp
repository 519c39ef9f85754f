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
  explicit EulerTrig(const Vec3& eta_rad);
  double sin_phi, cos_phi, sin_theta, cos_theta, sin_psi, cos_psi;
};

// R_b(η), the rotation matrix printed under (1).
Mat3 rotation_from_euler(const Vec3& eta_rad);
Mat3 rotation_from_euler(const EulerTrig& trig);

// Q(η) of (1c): ω_b = Q(η)η̇.
Mat3 euler_rate_to_body_rate(const Vec3& eta_rad);
Mat3 euler_rate_to_body_rate(const EulerTrig& trig);

// dQ/dt along η̇.
Mat3 euler_rate_to_body_rate_derivative(const Vec3& eta_rad, const Vec3& eta_dot_radps);
Mat3 euler_rate_to_body_rate_derivative(const EulerTrig& trig, const Vec3& eta_dot_radps);

// Inverse of rotation_from_euler for θ in (−π/2, π/2); φ, ψ in (−π, π].
Vec3 euler_from_rotation(const Mat3& R);

}  // namespace aerowrench::control
