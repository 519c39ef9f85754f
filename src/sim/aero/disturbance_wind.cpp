#include "sim/aero/disturbance_wind.hpp"

#include <string>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {

void WindParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  check::require_finite(p + ".mean_velocity_W_mps", mean_velocity_W_mps);
  if (turbulence_enabled) {
    turbulence.validate(p + ".turbulence");
  }
}

Wind::Wind(const WindParams& params, Rng rng, double t0_s) : params_(params) {
  params_.validate();
  Eigen::Vector3d u_dir(params_.mean_velocity_W_mps.x(), params_.mean_velocity_W_mps.y(), 0.0);
  if (u_dir.norm() > 0.0) {
    u_dir.normalize();
  } else {
    u_dir = Eigen::Vector3d::UnitX();
  }
  const Eigen::Vector3d w_dir = Eigen::Vector3d::UnitZ();
  R_WT_.col(0) = u_dir;
  R_WT_.col(1) = w_dir.cross(u_dir);
  R_WT_.col(2) = w_dir;
  if (params_.turbulence_enabled) {
    turbulence_.emplace(params_.turbulence, rng, t0_s);
  }
  velocity_W_mps_ = params_.mean_velocity_W_mps;
  if (turbulence_) {
    velocity_W_mps_ += R_WT_ * turbulence_->velocity_mps();
  }
}

void Wind::advance_to(double t_s) {
  if (!turbulence_) {
    return;
  }
  turbulence_->advance_to(t_s);
  velocity_W_mps_ = params_.mean_velocity_W_mps + R_WT_ * turbulence_->velocity_mps();
}

Eigen::Vector3d Wind::air_velocity_W(const Eigen::Vector3d&) const { return velocity_W_mps_; }

}  // namespace aerowrench::sim
