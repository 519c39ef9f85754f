#include "control/euler_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace aerowrench::control {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0.0, -a.z(), a.y(),  //
      a.z(), 0.0, -a.x(),   //
      -a.y(), a.x(), 0.0;
  return s;
}

EulerTrig::EulerTrig(const Vec3& eta_rad)
    : sin_phi(std::sin(eta_rad[0])),
      cos_phi(std::cos(eta_rad[0])),
      sin_theta(std::sin(eta_rad[1])),
      cos_theta(std::cos(eta_rad[1])),
      sin_psi(std::sin(eta_rad[2])),
      cos_psi(std::cos(eta_rad[2])) {}

EulerTrig::EulerTrig(const Mat3& R_I_B) {
  const double roll_length = std::sqrt(R_I_B(2, 1) * R_I_B(2, 1) + R_I_B(2, 2) * R_I_B(2, 2));
  const double yaw_length = std::sqrt(R_I_B(0, 0) * R_I_B(0, 0) + R_I_B(1, 0) * R_I_B(1, 0));
  if (!(roll_length > 0.0) || !(yaw_length > 0.0)) {
    *this = EulerTrig(euler_from_rotation(R_I_B));
    return;
  }
  sin_phi = R_I_B(2, 1) / roll_length;
  cos_phi = R_I_B(2, 2) / roll_length;
  sin_theta = std::clamp(-R_I_B(2, 0), -1.0, 1.0);
  cos_theta = std::sqrt((1.0 - sin_theta) * (1.0 + sin_theta));
  sin_psi = R_I_B(1, 0) / yaw_length;
  cos_psi = R_I_B(0, 0) / yaw_length;
}

Mat3 rotation_from_euler(const Vec3& eta_rad) { return rotation_from_euler(EulerTrig(eta_rad)); }

Mat3 rotation_from_euler(const EulerTrig& t) {
  const double sphi = t.sin_phi, cphi = t.cos_phi;
  const double sth = t.sin_theta, cth = t.cos_theta;
  const double spsi = t.sin_psi, cpsi = t.cos_psi;
  Mat3 R;
  R << cth * cpsi, sphi * sth * cpsi - cphi * spsi, cphi * sth * cpsi + sphi * spsi,  //
      cth * spsi, sphi * sth * spsi + cphi * cpsi, cphi * sth * spsi - sphi * cpsi,   //
      -sth, sphi * cth, cphi * cth;
  return R;
}

Mat3 euler_rate_to_body_rate(const Vec3& eta_rad) {
  return euler_rate_to_body_rate(EulerTrig(eta_rad));
}

Mat3 euler_rate_to_body_rate(const EulerTrig& t) {
  const double sphi = t.sin_phi, cphi = t.cos_phi;
  const double sth = t.sin_theta, cth = t.cos_theta;
  Mat3 Q;
  Q << 1.0, 0.0, -sth,         //
      0.0, cphi, cth * sphi,   //
      0.0, -sphi, cth * cphi;  // (1c)
  return Q;
}

Mat3 body_rate_to_euler_rate(const EulerTrig& t) {
  const double sphi = t.sin_phi, cphi = t.cos_phi;
  const double tan_theta = t.sin_theta / t.cos_theta;
  Mat3 Q_inverse;
  Q_inverse << 1.0, sphi * tan_theta, cphi * tan_theta,  //
      0.0, cphi, -sphi,                                  //
      0.0, sphi / t.cos_theta, cphi / t.cos_theta;       // (1c) inverted
  return Q_inverse;
}

Mat3 euler_rate_to_body_rate_derivative(const Vec3& eta_rad, const Vec3& eta_dot_radps) {
  return euler_rate_to_body_rate_derivative(EulerTrig(eta_rad), eta_dot_radps);
}

Mat3 euler_rate_to_body_rate_derivative(const EulerTrig& t, const Vec3& eta_dot_radps) {
  const double sphi = t.sin_phi, cphi = t.cos_phi;
  const double sth = t.sin_theta, cth = t.cos_theta;
  const double phi_dot = eta_dot_radps[0], theta_dot = eta_dot_radps[1];
  Mat3 Q_dot;
  Q_dot << 0.0, 0.0, -cth * theta_dot,                                       //
      0.0, -sphi * phi_dot, -sth * sphi * theta_dot + cth * cphi * phi_dot,  //
      0.0, -cphi * phi_dot, -sth * cphi * theta_dot - cth * sphi * phi_dot;
  return Q_dot;
}

Vec3 euler_from_rotation(const Mat3& R) {
  const double theta = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double phi = std::atan2(R(2, 1), R(2, 2));
  const double psi = std::atan2(R(1, 0), R(0, 0));
  return {phi, theta, psi};
}

}  // namespace aerowrench::control
