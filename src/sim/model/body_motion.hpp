#pragma once
// Motion of one rigid body (a robot's Bullet body, a scene object) in the world frame W, for
// momentum bookkeeping (runtime/physical_wrench.hpp).

#include <Eigen/Core>

namespace aerowrench::sim {

struct BodyMotion {
  double mass_kg = 0.0;
  Eigen::Vector3d c_W_m = Eigen::Vector3d::Zero();    // centre of mass
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();  // velocity of the centre of mass
  // Angular momentum about c_W_m, world axes [N m s]: I_W ω with I_W the inertia about c_W_m.
  // Computed in the body's principal axes (R diag(I) Rᵀω = R (I ∘ Rᵀω)), without forming I_W.
  Eigen::Vector3d h_W_Nms = Eigen::Vector3d::Zero();
};

}  // namespace aerowrench::sim
