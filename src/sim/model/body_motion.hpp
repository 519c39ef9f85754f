#pragma once
// Motion of one rigid body (a robot's Bullet body, a scene object) in the world frame W, for
// momentum bookkeeping (runtime/physical_wrench.hpp).

#include <Eigen/Core>

namespace aerowrench::sim {

struct BodyMotion {
  double mass_kg = 0.0;
  Eigen::Vector3d c_W_m = Eigen::Vector3d::Zero();      // centre of mass
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();    // velocity of the centre of mass
  Eigen::Vector3d w_W_radps = Eigen::Vector3d::Zero();  // angular velocity
  Eigen::Matrix3d I_W_kgm2 = Eigen::Matrix3d::Zero();   // inertia about c_W_m, world axes
};

}  // namespace aerowrench::sim
