#pragma once
// Small pieces the sensor models (motion_capture, imu) and the fault injector share.

#include <Eigen/Geometry>

#include "runtime/state_sensor.hpp"
#include "sim/random.hpp"

namespace aerowrench::runtime {

// Independent zero-mean Gaussian noise with the standard deviation of each component.
inline Vec3 gaussian_noise(sim::Rng& rng, const Vec3& std_dev) {
  Vec3 n;
  for (int i = 0; i < 3; ++i) n[i] = std_dev[i] * rng.normal();
  return n;
}

// exp(δ) for a rotation vector δ [rad].
inline Eigen::Quaterniond rotation_from_vector(const Vec3& delta_rad) {
  const double angle = delta_rad.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, delta_rad / angle));
}

}  // namespace aerowrench::runtime
