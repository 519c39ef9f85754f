#include "control/passivity_accounting.hpp"

#include <cmath>
#include <limits>

#include "control/angle_wrap.hpp"
#include "control/euler_kinematics.hpp"
#include "control/nominal_model.hpp"

namespace aerowrench::control {

PassivityParams passivity_params(const ControllerParams& controller, double mass_kg,
                                 const Mat3& inertia_body_kgm2) {
  PassivityParams p;
  p.mass_kg = mass_kg;
  p.inertia_body_kgm2 = inertia_body_kgm2;
  p.position_stiffness_N_per_m = controller.position.stiffness_N_per_m;
  p.position_damping_Ns_per_m = controller.position.damping_Ns_per_m;
  p.attitude_stiffness_Nm_per_rad = controller.attitude.stiffness_Nm_per_rad;
  p.attitude_damping_Nms_per_rad = controller.attitude.damping_Nms_per_rad;
  p.coupling_per_s = controller.attitude.coupling_per_s;
  return p;
}

PassivityTerms passivity_terms(const PassivitySample& s, const PassivityParams& params) {
  return passivity_terms(s, EulerTrig(s.eta_rad), params);
}

PassivityTerms passivity_terms(const PassivitySample& s, const EulerTrig& trig,
                               const PassivityParams& params) {
  const Vec3& K_p = params.position_stiffness_N_per_m;
  const Vec3& D_p = params.position_damping_Ns_per_m;
  const Vec3& K_o = params.attitude_stiffness_Nm_per_rad;
  const Vec3& D_o = params.attitude_damping_Nms_per_rad;
  const double nu = params.coupling_per_s;

  const Vec3 e_p = s.p_I_m - s.p_d_I_m;                  // e_p, before (17)
  const Vec3 e_p_dot = s.p_dot_I_mps - s.p_dot_d_I_mps;  // ė_p
  Vec3 e_eta = s.eta_rad - s.eta_d_rad;                  // e_η, (14)
  e_eta(2) = wrap_to_pi(e_eta(2));
  const Vec3 v_eta = s.eta_dot_radps - s.eta_dot_d_radps + nu * e_eta;  // v_η = ė_η + ν e_η

  const Vec3 i3(0.0, 0.0, 1.0);
  const Vec3 delta =
      rotation_from_euler(s.eta_inverted_d_rad) * i3 - rotation_from_euler(trig) * i3;  // (18)
  const Vec3 f_tilde = s.f_u_I_N - s.f_hat_used_I_N;                    // f̃, before (17)
  const Vec3 tau_tilde = s.tau_u_Nm - s.tau_hat_used_Nm;                // τ̃, after (20)
  const Mat3 M = euler_inertia_matrix(trig, params.inertia_body_kgm2);  // M(η), (4b)

  PassivityTerms t;
  t.storage_translational_J =
      0.5 * params.mass_kg * e_p_dot.squaredNorm() + 0.5 * e_p.dot(K_p.cwiseProduct(e_p));
  t.storage_rotational_J = 0.5 * v_eta.dot(M * v_eta) + 0.5 * e_eta.dot(K_o.cwiseProduct(e_eta));
  t.port_power_translational_W = e_p_dot.dot(s.thrust_N * delta + f_tilde);  // (20a), right side
  t.port_power_rotational_W = v_eta.dot(tau_tilde);                          // (20b), right side
  t.port_power_wrench_W = e_p_dot.dot(f_tilde) + v_eta.dot(tau_tilde);
  t.dissipation_translational_W = e_p_dot.dot(D_p.cwiseProduct(e_p_dot));
  t.dissipation_rotational_W =
      v_eta.dot(D_o.cwiseProduct(v_eta)) + nu * e_eta.dot(K_o.cwiseProduct(e_eta));
  t.lyapunov_rotational_J =
      t.storage_rotational_J + nu * e_eta.dot(D_o.cwiseProduct(e_eta));  // (B.1)
  return t;
}

PassivityBalance passivity_balance(const PassivityTerms& previous, const PassivityTerms& current,
                                   double interval_s) {
  PassivityBalance b;
  if (!(interval_s > 0.0)) {
    b.residual_translational_W = b.residual_rotational_W = std::numeric_limits<double>::quiet_NaN();
    return b;
  }
  const auto supplied = [](double port_W, double dissipation_W) { return port_W - dissipation_W; };
  b.residual_translational_W =
      (current.storage_translational_J - previous.storage_translational_J) / interval_s -
      0.5 * (supplied(previous.port_power_translational_W, previous.dissipation_translational_W) +
             supplied(current.port_power_translational_W, current.dissipation_translational_W));
  b.residual_rotational_W =
      (current.storage_rotational_J - previous.storage_rotational_J) / interval_s -
      0.5 * (supplied(previous.port_power_rotational_W, previous.dissipation_rotational_W) +
             supplied(current.port_power_rotational_W, current.dissipation_rotational_W));
  return b;
}

}  // namespace aerowrench::control
