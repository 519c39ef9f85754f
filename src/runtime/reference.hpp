#pragma once
// The planner's output in the world frame (z up), and a function of time that gives it.

#include <Eigen/Core>
#include <functional>

namespace aerowrench::runtime {

struct ReferenceWorld {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_W_mps2 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_radps = 0.0;
  double yaw_accel_radps2 = 0.0;
};

using ReferenceFunction = std::function<ReferenceWorld(double t_s)>;

}  // namespace aerowrench::runtime
