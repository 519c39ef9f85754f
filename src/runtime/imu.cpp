#include "runtime/imu.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "check/parameter_check.hpp"
#include "runtime/sensor_noise.hpp"

namespace aerowrench::runtime {
void ImuParams::validate(std::string_view prefix) const {
  check::require_non_negative(check::field(prefix, "attitude_noise_std_rad"),
                              attitude_noise_std_rad);
  check::require_non_negative(check::field(prefix, "rate_noise_std_radps"), rate_noise_std_radps);
  check::require_finite(check::field(prefix, "gyro_bias_radps"), gyro_bias_radps);
  check::require_non_negative(check::field(prefix, "gyro_turn_on_bias_std_radps"),
                              gyro_turn_on_bias_std_radps);
  check::require_non_negative(check::field(prefix, "gyro_bias_random_walk_radps_per_sqrt_s"),
                              gyro_bias_random_walk_radps_per_sqrt_s);
}

Imu::Imu(const ImuParams& params, sim::Rng rng) : params_(params), rng_(rng) {
  params_.validate();
  turn_on_bias_ = gaussian_noise(rng_, params_.gyro_turn_on_bias_std_radps);
}

BodyStateWorld Imu::measure(double t_s, const BodyStateWorld& truth) {
  if (started_ && !(t_s >= last_t_s_)) {
    throw std::invalid_argument("imu: measure() at t = " + std::to_string(t_s) + " s after t = " +
                                std::to_string(last_t_s_) + " s: expected non-decreasing times");
  }
  const double dt_s = started_ ? t_s - last_t_s_ : 0.0;
  started_ = true;
  last_t_s_ = t_s;

  const Vec3 attitude_error_rad = gaussian_noise(rng_, params_.attitude_noise_std_rad);
  const Vec3 rate_noise_radps = gaussian_noise(rng_, params_.rate_noise_std_radps);
  random_walk_ +=
      std::sqrt(dt_s) * gaussian_noise(rng_, params_.gyro_bias_random_walk_radps_per_sqrt_s);

  const Eigen::Quaterniond q_true = truth.q_W_B.normalized();
  const Vec3 omega_B_true = q_true.conjugate() * truth.omega_W_radps;
  const Vec3 omega_B_meas = omega_B_true + gyro_bias_radps() + rate_noise_radps;

  BodyStateWorld measured = truth;
  measured.q_W_B = q_true * rotation_from_vector(attitude_error_rad);
  measured.omega_W_radps = measured.q_W_B * omega_B_meas;
  return measured;
}

}  // namespace aerowrench::runtime
