// Tests of control/passivity_accounting: the storages, port powers and dissipations against
// hand-computed values, and the balance on exact trajectories of the closed loops (20a), (20b):
// it closes at the trapezoidal rule's second order, and with the C printed under (4b) in (20b) it
// leaves v_ηᵀ(½Ṁ − C_printed)v_η.

#include "control/passivity_accounting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/euler_kinematics.hpp"
#include "control/nominal_model.hpp"

namespace aerowrench::control {
namespace {

PassivityParams params() {
  PassivityParams p;
  p.mass_kg = 1.2;
  p.inertia_body_kgm2 = Vec3(3.4e-3, 3.6e-3, 4.7e-3).asDiagonal();
  p.position_stiffness_N_per_m = Vec3(25.0, 30.0, 100.0);
  p.position_damping_Ns_per_m = Vec3(10.0, 12.0, 20.0);
  p.attitude_stiffness_Nm_per_rad = Vec3(0.98, 0.9, 0.39);
  p.attitude_damping_Nms_per_rad = Vec3(0.12, 0.11, 0.10);
  p.coupling_per_s = 2.0;
  return p;
}

TEST(PassivityAccounting, TranslationalTermsAreThoseOf20a) {
  const PassivityParams p = params();
  PassivitySample s;
  s.p_I_m = Vec3(0.1, 0.0, 0.2);
  s.p_dot_I_mps = Vec3(0.3, -0.1, 0.0);
  s.p_d_I_m = Vec3(0.0, 0.0, 0.0);
  s.eta_rad = Vec3(0.2, 0.0, 0.0);  // roll 0.2 rad against η_d = 0
  s.thrust_N = 12.0;
  s.f_u_I_N = Vec3(0.5, 0.25, -1.0);
  s.f_hat_used_I_N = Vec3(0.25, 0.0, -0.5);
  const PassivityTerms t = passivity_terms(s, p);
  // S_p = ½·1.2·(0.09 + 0.01) + ½(25·0.01 + 100·0.04).
  EXPECT_NEAR(t.storage_translational_J, 0.06 + 0.5 * (0.25 + 4.0), 1e-14);
  // δ = R(0) i3 − Rx(φ) i3 = (0, sin φ, 1 − cos φ) by (18); f̃ = (0.25, 0.25, −0.5).
  const Vec3 delta(0.0, std::sin(0.2), 1.0 - std::cos(0.2));
  const Vec3 force = 12.0 * delta + Vec3(0.25, 0.25, -0.5);
  EXPECT_NEAR(t.port_power_translational_W, 0.3 * force.x() - 0.1 * force.y(), 1e-14);
  EXPECT_NEAR(t.dissipation_translational_W, 10.0 * 0.09 + 12.0 * 0.01, 1e-14);
  // The wrench port: ė_pᵀf̃ (no attitude motion, v_η = ν e_η but τ̃ = 0).
  EXPECT_NEAR(t.port_power_wrench_W, 0.3 * 0.25 - 0.1 * 0.25, 1e-14);
}

TEST(PassivityAccounting, RotationalTermsAreThoseOf20b) {
  const PassivityParams p = params();
  PassivitySample s;
  s.eta_rad = Vec3(0.1, -0.05, 3.1);
  s.eta_d_rad = Vec3(0.0, 0.0, -3.1);  // e_ψ wraps to 6.2 − 2π
  s.eta_dot_radps = Vec3(0.4, -0.2, 0.3);
  s.eta_dot_d_radps = Vec3(0.1, 0.0, 0.0);
  s.tau_u_Nm = Vec3(0.01, -0.02, 0.005);
  s.tau_hat_used_Nm = Vec3(0.004, 0.0, 0.0);
  const PassivityTerms t = passivity_terms(s, p);
  const Vec3 e(0.1, -0.05, 6.2 - 2.0 * M_PI);
  const Vec3 v = Vec3(0.3, -0.2, 0.3) + 2.0 * e;
  const Mat3 Q = euler_rate_to_body_rate(s.eta_rad);
  const Mat3 M = Q.transpose() * p.inertia_body_kgm2 * Q;
  const Vec3& K = p.attitude_stiffness_Nm_per_rad;
  const Vec3& D = p.attitude_damping_Nms_per_rad;
  double eKe = 0.0, vDv = 0.0, eDe = 0.0;
  for (int i = 0; i < 3; ++i) {
    eKe += K(i) * e(i) * e(i);
    vDv += D(i) * v(i) * v(i);
    eDe += D(i) * e(i) * e(i);
  }
  EXPECT_NEAR(t.storage_rotational_J, 0.5 * v.dot(M * v) + 0.5 * eKe, 1e-15);
  EXPECT_NEAR(t.port_power_rotational_W, v.dot(Vec3(0.006, -0.02, 0.005)), 1e-15);
  EXPECT_NEAR(t.dissipation_rotational_W, vDv + 2.0 * eKe, 1e-15);
  EXPECT_NEAR(t.lyapunov_rotational_J, t.storage_rotational_J + 2.0 * eDe, 1e-15);
  // (B.1) written out: ½ x₂ᵀP₂x₂ with x₂ = [e_η; ė_η].
  const Vec3 e_dot(0.3, -0.2, 0.3);
  Mat3 top_left = Mat3(K.asDiagonal()) + 2.0 * 2.0 * Mat3(D.asDiagonal()) + 4.0 * M;
  const double V2 =
      0.5 * (e.dot(top_left * e) + 2.0 * 2.0 * e.dot(M * e_dot) + e_dot.dot(M * e_dot));
  EXPECT_NEAR(t.lyapunov_rotational_J, V2, 1e-15);
}

// An exact trajectory of (20a) and (20b), sampled every h, and the residuals of its balance.
struct Trajectory {
  using CoriolisFn = Mat3 (*)(const Vec3&, const Vec3&, const Mat3&);
  CoriolisFn coriolis = &euler_coriolis_matrix;

  PassivitySample at(double t) const {
    const PassivityParams p = params();
    const double w = 3.0, nu = p.coupling_per_s;
    PassivitySample s;
    // e_p(t) analytic; the port force is what (20a) needs for it: f_u = m ë + D ė + K e (u = 0:
    // the attitude coupling u δ is tested above).
    const Vec3 e(0.2 * std::sin(w * t), 0.1 * std::cos(w * t), 0.05 * std::sin(2 * w * t));
    const Vec3 e_dot(0.2 * w * std::cos(w * t), -0.1 * w * std::sin(w * t),
                     0.1 * w * std::cos(2 * w * t));
    const Vec3 e_ddot(-0.2 * w * w * std::sin(w * t), -0.1 * w * w * std::cos(w * t),
                      -0.2 * w * w * std::sin(2 * w * t));
    s.p_d_I_m = Vec3(1.0, 0.0, -1.0);
    s.p_dot_d_I_mps = Vec3(0.5, 0.0, 0.0);
    s.p_I_m = s.p_d_I_m + e;
    s.p_dot_I_mps = s.p_dot_d_I_mps + e_dot;
    s.f_u_I_N = p.mass_kg * e_ddot + p.position_damping_Ns_per_m.cwiseProduct(e_dot) +
                p.position_stiffness_N_per_m.cwiseProduct(e);
    s.thrust_N = 0.0;
    // η(t) analytic around a constant η_d; τ_u = τ̃ of (20b) for it.
    s.eta_d_rad = Vec3(0.05, -0.1, 0.3);
    const Vec3 a(0.3, 0.2, 0.8);
    s.eta_rad = s.eta_d_rad + Vec3(a(0) * std::sin(w * t), a(1) * std::cos(1.5 * w * t),
                                   a(2) * std::sin(0.5 * w * t));
    s.eta_dot_radps = Vec3(a(0) * w * std::cos(w * t), -a(1) * 1.5 * w * std::sin(1.5 * w * t),
                           a(2) * 0.5 * w * std::cos(0.5 * w * t));
    const Vec3 eta_ddot(-a(0) * w * w * std::sin(w * t),
                        -a(1) * 2.25 * w * w * std::cos(1.5 * w * t),
                        -a(2) * 0.25 * w * w * std::sin(0.5 * w * t));
    s.eta_dot_d_radps = Vec3::Zero();
    const Vec3 e_eta = s.eta_rad - s.eta_d_rad;
    const Vec3 v = s.eta_dot_radps + nu * e_eta;
    const Vec3 v_dot = eta_ddot + nu * s.eta_dot_radps;
    const Mat3 M = euler_inertia_matrix(s.eta_rad, p.inertia_body_kgm2);
    const Mat3 C = coriolis(s.eta_rad, s.eta_dot_radps, p.inertia_body_kgm2);
    s.tau_u_Nm = M * v_dot + C * v + p.attitude_damping_Nms_per_rad.cwiseProduct(v) +
                 p.attitude_stiffness_Nm_per_rad.cwiseProduct(e_eta);  // (20b) solved for τ̃
    return s;
  }
};

struct Residuals {
  double translational_rms = 0.0, rotational_rms = 0.0;
  double translational_power_rms = 0.0, rotational_power_rms = 0.0;  // of P − D
  std::vector<double> rotational;
  std::vector<PassivitySample> samples;
};

Residuals residuals(const Trajectory& trajectory, double h, double duration) {
  const PassivityParams p = params();
  Residuals r;
  const int n = static_cast<int>(std::lround(duration / h));
  PassivityTerms previous = passivity_terms(trajectory.at(0.0), p);
  r.samples.push_back(trajectory.at(0.0));
  for (int k = 1; k <= n; ++k) {
    const PassivitySample s = trajectory.at(k * h);
    const PassivityTerms current = passivity_terms(s, p);
    const PassivityBalance b = passivity_balance(previous, current, h);
    r.translational_rms += b.residual_translational_W * b.residual_translational_W;
    r.rotational_rms += b.residual_rotational_W * b.residual_rotational_W;
    const double p_p = current.port_power_translational_W - current.dissipation_translational_W;
    const double p_o = current.port_power_rotational_W - current.dissipation_rotational_W;
    r.translational_power_rms += p_p * p_p;
    r.rotational_power_rms += p_o * p_o;
    r.rotational.push_back(b.residual_rotational_W);
    r.samples.push_back(s);
    previous = current;
  }
  r.translational_rms = std::sqrt(r.translational_rms / n);
  r.rotational_rms = std::sqrt(r.rotational_rms / n);
  r.translational_power_rms = std::sqrt(r.translational_power_rms / n);
  r.rotational_power_rms = std::sqrt(r.rotational_power_rms / n);
  return r;
}

TEST(PassivityAccounting, BalanceOfTheExactClosedLoopClosesAtSecondOrder) {
  const Trajectory exact;
  const Residuals coarse = residuals(exact, 4e-3, 4.0);
  const Residuals fine = residuals(exact, 2e-3, 4.0);
  // The trapezoidal rule: the residual is the quadrature error, O(h²): halving h divides it by 4.
  EXPECT_NEAR(coarse.translational_rms / fine.translational_rms, 4.0, 0.2);
  EXPECT_NEAR(coarse.rotational_rms / fine.rotational_rms, 4.0, 0.2);
  // Against the power the balance moves (rms of P − D): below 1e-4 of it at h = 2 ms, where the
  // trapezoidal error h²/12 · (P − D)'' is about (2 ms)²/12 · (9 /s)² ≈ 3e-5 of it.
  EXPECT_LT(fine.translational_rms, 1e-4 * fine.translational_power_rms);
  EXPECT_LT(fine.rotational_rms, 1e-4 * fine.rotational_power_rms);
}

TEST(PassivityAccounting, PrintedCoriolisLeavesItsNonSkewPart) {
  // (20b) with the C printed under (4b): Ṡ_o − (v_ηᵀτ̃ − D) = v_ηᵀ(½Ṁ − C_printed)v_η ≠ 0.
  Trajectory printed;
  printed.coriolis = &euler_coriolis_matrix_as_printed;
  const double h = 1e-3;
  const Residuals r = residuals(printed, h, 4.0);
  const PassivityParams p = params();
  const auto leak = [&](const PassivitySample& s) {
    const Vec3 v = s.eta_dot_radps + p.coupling_per_s * (s.eta_rad - s.eta_d_rad);
    const Mat3 M_dot =
        euler_inertia_matrix_derivative(s.eta_rad, s.eta_dot_radps, p.inertia_body_kgm2);
    const Mat3 C =
        euler_coriolis_matrix_as_printed(s.eta_rad, s.eta_dot_radps, p.inertia_body_kgm2);
    return v.dot((0.5 * M_dot - C) * v);
  };
  double leak_squares = 0.0, error_squares = 0.0;
  for (std::size_t k = 0; k < r.rotational.size(); ++k) {
    const double expected = 0.5 * (leak(r.samples[k]) + leak(r.samples[k + 1]));
    leak_squares += expected * expected;
    error_squares += (r.rotational[k] - expected) * (r.rotational[k] - expected);
  }
  const double leak_rms = std::sqrt(leak_squares / r.rotational.size());
  const double error_rms = std::sqrt(error_squares / r.rotational.size());
  // The leak is far above the quadrature error of the exact loop at this h (< 1e-6 W at 2 ms).
  EXPECT_GT(leak_rms, 1e-4);
  EXPECT_LT(error_rms, 1e-3 * leak_rms);
}

}  // namespace
}  // namespace aerowrench::control
