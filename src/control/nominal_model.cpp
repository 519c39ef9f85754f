#include "control/nominal_model.hpp"

#include <Eigen/Geometry>

#include "control/euler_kinematics.hpp"

namespace aerowrench::control {

Mat3 euler_inertia_matrix(const Vec3& eta_rad, const Mat3& inertia_body_kgm2) {
  return euler_inertia_matrix(EulerTrig(eta_rad), inertia_body_kgm2);
}

Mat3 euler_inertia_matrix(const EulerTrig& trig, const Mat3& inertia_body_kgm2) {
  const Mat3 Q = euler_rate_to_body_rate(trig);
  return Q.transpose() * inertia_body_kgm2 * Q;  // (4b)
}

Mat3 euler_inertia_matrix_derivative(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                     const Mat3& inertia_body_kgm2) {
  const EulerTrig trig(eta_rad);
  const Mat3 Q = euler_rate_to_body_rate(trig);
  const Mat3 Q_dot = euler_rate_to_body_rate_derivative(trig, eta_dot_radps);
  const Mat3 QT_I_Qdot = Q.transpose() * inertia_body_kgm2 * Q_dot;
  return QT_I_Qdot.transpose() + QT_I_Qdot;
}

Mat3 euler_coriolis_matrix(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                           const Mat3& inertia_body_kgm2) {
  return euler_coriolis_matrix(EulerTrig(eta_rad), eta_dot_radps, inertia_body_kgm2);
}

Mat3 euler_coriolis_matrix(const EulerTrig& trig, const Vec3& eta_dot_radps,
                           const Mat3& inertia_body_kgm2) {
  const Mat3 Q = euler_rate_to_body_rate(trig);
  const Mat3 Q_dot = euler_rate_to_body_rate_derivative(trig, eta_dot_radps);
  const Vec3 omega_B = Q * eta_dot_radps;  // (1c)
  return -Q.transpose() * skew(inertia_body_kgm2 * omega_B) * Q +
         Q.transpose() * inertia_body_kgm2 * Q_dot;
}

Vec3 euler_coriolis_transpose_times_rate(const EulerTrig& trig, const Vec3& eta_dot_radps,
                                         const Mat3& inertia_body_kgm2) {
  const Mat3 Q = euler_rate_to_body_rate(trig);
  return euler_coriolis_transpose_times_rate(trig, Q, Q * eta_dot_radps, eta_dot_radps,
                                             inertia_body_kgm2);  // ω = Qη̇, (1c)
}

Vec3 euler_coriolis_transpose_times_rate(const EulerTrig& trig, const Mat3& Q,
                                         const Vec3& omega_B_radps, const Vec3& eta_dot_radps,
                                         const Mat3& inertia_body_kgm2) {
  const Vec3 h_B = inertia_body_kgm2 * omega_B_radps;
  return Q.transpose() * h_B.cross(omega_B_radps) +
         euler_rate_to_body_rate_derivative(trig, eta_dot_radps).transpose() * h_B;
}

Mat3 euler_coriolis_matrix_as_printed(const Vec3& eta_rad, const Vec3& eta_dot_radps,
                                      const Mat3& inertia_body_kgm2) {
  return euler_coriolis_matrix_as_printed(EulerTrig(eta_rad), eta_dot_radps, inertia_body_kgm2);
}

Mat3 euler_coriolis_matrix_as_printed(const EulerTrig& trig, const Vec3& eta_dot_radps,
                                      const Mat3& inertia_body_kgm2) {
  const Mat3 Q = euler_rate_to_body_rate(trig);
  const Mat3 Q_dot = euler_rate_to_body_rate_derivative(trig, eta_dot_radps);
  const Vec3 omega_B = Q * eta_dot_radps;
  return Q.transpose() * skew(omega_B) * inertia_body_kgm2 * Q +
         Q.transpose() * inertia_body_kgm2 * Q_dot;  // printed under (4b)
}

}  // namespace aerowrench::control
