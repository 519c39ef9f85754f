#include "control/attitude_reference_filter.hpp"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "check/parameter_check.hpp"
#include "control/angle_wrap.hpp"

namespace aerowrench::control {

AttitudeReferenceFilter::AttitudeReferenceFilter(const AttitudeReferenceFilterParams& params,
                                                 double period_s)
    : params_(params), period_s_(period_s) {
  check::require_positive("reference_filter.natural_frequency_radps",
                          params.natural_frequency_radps);
  check::require_positive("reference_filter.damping_ratio", params.damping_ratio);
  check::require_positive("reference_filter.period_s", period_s);
  const double wn = params.natural_frequency_radps, zeta = params.damping_ratio;
  // Augmented system [ż; ṙ] = [A B; 0 0][z; r]: its exponential over T holds A_d and B_d.
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented(0, 1) = 1.0;
  augmented(1, 0) = -wn * wn;
  augmented(1, 1) = -2.0 * zeta * wn;
  augmented(1, 2) = wn * wn;
  const Eigen::Matrix3d discrete = (augmented * period_s).exp();
  A_d_ = discrete.topLeftCorner<2, 2>();
  B_d_ = discrete.topRightCorner<2, 1>();
}

void AttitudeReferenceFilter::reset(const Vec3& eta_rad) {
  x_ = eta_rad;
  x_(2) = wrap_to_pi(eta_rad(2));
  x_dot_.setZero();
}

AttitudeReference AttitudeReferenceFilter::update(const Vec3& eta_raw_rad, double psi_dot_d_radps,
                                                  double psi_ddot_d_radps2) {
  const double wn2 = params_.natural_frequency_radps * params_.natural_frequency_radps;
  const double two_zeta_wn = 2.0 * params_.damping_ratio * params_.natural_frequency_radps;

  Vec3 input = eta_raw_rad;
  if (params_.yaw_from_planner) {
    x_(2) = wrap_to_pi(eta_raw_rad(2));
    x_dot_(2) = psi_dot_d_radps;
  } else {
    input(2) = x_(2) + wrap_to_pi(eta_raw_rad(2) - x_(2));  // unwrap relative to the state
  }

  AttitudeReference out;
  out.eta_d_rad = x_;
  out.eta_dot_d_radps = x_dot_;
  out.eta_ddot_d_radps2 = wn2 * (input - x_) - two_zeta_wn * x_dot_;
  if (params_.yaw_from_planner) {
    out.eta_ddot_d_radps2(2) = psi_ddot_d_radps2;
  }

  const Vec3 x_next = A_d_(0, 0) * x_ + A_d_(0, 1) * x_dot_ + B_d_(0) * input;
  x_dot_ = A_d_(1, 0) * x_ + A_d_(1, 1) * x_dot_ + B_d_(1) * input;
  x_ = x_next;
  if (!params_.yaw_from_planner) {
    x_(2) = wrap_to_pi(x_(2));  // shift by 2π: invisible to the linear filter
  }
  return out;
}

}  // namespace aerowrench::control
