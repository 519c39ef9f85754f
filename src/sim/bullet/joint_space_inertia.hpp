#pragma once
// The joint-space mass matrix M of a btMultiBody at its current configuration, its inverse, and
// contact Jacobians from the same kinematics: what the contact rows of contact_row_solver.hpp
// need, formed once per step instead of once per row.
//
// Coordinates are those of Bullet's velocity vector: the base's angular velocity (world axes),
// its linear velocity (of its centre of mass, world axes), then the joint rates. Frames are
// Bullet's link frames, centred on each link's centre of mass, walked from the base through the
// cached parent-to-link rotations and offsets (btMultibodyLink::m_cachedRotParentToThis,
// m_cachedRVector) as btMultiBody::fillConstraintJacobianMultiDof walks them. A joint's rate
// moves a point p_W of its link or a descendant at a_W × (p_W − c_W) + b_W (revolute; prismatic:
// b_W), a_W and b_W its spatial axis in world axes, c_W its link's centre of mass; and
//   M = Σ_bodies ( m Jᵥᵀ Jᵥ + J_ωᵀ I_W J_ω ),
// Jᵥ, J_ω the body's velocity Jacobians at its centre of mass, I_W its inertia in world axes.
// Bullet's articulated-body pass (btMultiBody::calcAccelerationDeltasMultiDof) applies the same
// M⁻¹ without forming M; test/sim/bullet/joint_space_inertia_test.cpp compares the two, and the
// Jacobians with btMultiBody::fillContactJacobianMultiDof.
//
// A fixed base has no velocity: its six coordinates get no response and M is the joints' block.

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <Eigen/Core>
#include <vector>

#include "sim/bullet/bullet_version.hpp"

namespace aerowrench::sim {

class JointSpaceInertia {
 public:
  // Revolute, prismatic and fixed joints, no kinematic base or link.
  static bool supports(const btMultiBody& body);

  // At the body's current configuration. False when M is not positive definite (a massless
  // leaf link, say): then nothing here is valid.
  bool update(const btMultiBody& body);

  // The Jacobian of the velocity of the point point_W of link `link` (−1: the base) along
  // direction_W: 6 + joint coordinates, zero for joints that do not move the link.
  void contact_jacobian(int link, const btVector3& point_W, const btVector3& direction_W,
                        btScalar* jacobian) const;

  // velocity_change = M⁻¹ generalized_impulse (both 6 + joint coordinates).
  void apply_inverse(const btScalar* generalized_impulse, btScalar* velocity_change) const;

 private:
  bool factorize();
  void add_body(int first_link, double mass_kg, const btVector3& principal_inertia_kgm2,
                const btMatrix3x3& world_to_body, const btVector3& com_W);

  const btMultiBody* body_ = nullptr;
  int coordinates_ = 0;
  bool fixed_base_ = false;
  btVector3 base_position_W_;
  // Per link: world-to-link rotation, centre of mass, joint spatial axis in world axes.
  std::vector<btMatrix3x3> world_to_link_;
  std::vector<btVector3> com_W_;
  std::vector<btVector3> axis_top_W_;
  std::vector<btVector3> axis_bottom_W_;
  // One body's velocity Jacobian (add_body): coordinate, angular and linear velocity per column.
  std::vector<int> column_index_;
  std::vector<btVector3> column_angular_;
  std::vector<btVector3> column_linear_;
  Eigen::MatrixXd mass_matrix_;   // M's lower triangle, then its Cholesky factor L: M = L Lᵀ
  Eigen::MatrixXd inverse_mass_;  // M⁻¹ (column k: the response to a unit impulse on k)
};

}  // namespace aerowrench::sim
