#include "control/attitude_controller.hpp"

#include "control/angle_wrap.hpp"
#include "control/euler_kinematics.hpp"
#include "control/nominal_model.hpp"

namespace aerowrench::control {

AttitudeControlResult attitude_control(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                       const AttitudeReference& reference, const Vec3& tau_hat_u_Nm,
                                       const AttitudeGains& gains, const Mat3& inertia_body_kgm2,
                                       CoriolisMatrixFn coriolis) {
  const double nu = gains.coupling_per_s;
  AttitudeControlResult result;
  result.e_eta_rad = eta_rad - reference.eta_d_rad;
  result.e_eta_rad(2) = wrap_to_pi(result.e_eta_rad(2));
  result.e_eta_dot_radps = eta_dot_radps - reference.eta_dot_d_radps;
  const Vec3 eta_dot_r = reference.eta_dot_d_radps - nu * result.e_eta_rad;           // (14)
  const Vec3 eta_ddot_r = reference.eta_ddot_d_radps2 - nu * result.e_eta_dot_radps;  // (15)
  result.v_eta_radps = result.e_eta_dot_radps + nu * result.e_eta_rad;                // (15)

  const EulerTrig trig(eta_rad);
  const Mat3 M = euler_inertia_matrix(trig, inertia_body_kgm2);
  const Mat3 C = coriolis(trig, eta_dot_radps, inertia_body_kgm2);
  const Vec3 euler_torque = M * eta_ddot_r + C * eta_dot_r - tau_hat_u_Nm -
                            gains.damping_Nms_per_rad.cwiseProduct(result.v_eta_radps) -
                            gains.stiffness_Nm_per_rad.cwiseProduct(result.e_eta_rad);  // (15)

  // τ_b = Q^{−T} euler_torque. With η̇ = W ω_b, W = Q^{−1}
  //   W = [1  sφ tθ  cφ tθ;  0  cφ  −sφ;  0  sφ/cθ  cφ/cθ],  so τ_b = Wᵀ euler_torque.
  const double sphi = trig.sin_phi, cphi = trig.cos_phi;
  const double tth = trig.sin_theta / trig.cos_theta, secth = 1.0 / trig.cos_theta;
  const double a = euler_torque(0), b = euler_torque(1), c = euler_torque(2);
  result.torque_B_Nm = Vec3(a,                                             //
                            sphi * tth * a + cphi * b + sphi * secth * c,  //
                            cphi * tth * a - sphi * b + cphi * secth * c);
  return result;
}

}  // namespace aerowrench::control
