#pragma once
// A btMultiBodyConstraintSolver whose contact rows on a multibody share one mass matrix a step.
//
// A contact row needs each body's velocity response to a unit impulse along it; for a multibody
// that is M⁻¹ Jᵀ (M: the joint-space mass matrix, J: the row's Jacobian). Bullet's solver walks
// the tree once for J (btMultiBody::fillContactJacobianMultiDof) and runs the articulated-body
// algorithm once for M⁻¹ Jᵀ (calcAccelerationDeltasMultiDof) for every row: ~6 k instructions a
// row on pelican_arm, whose friction grasp has 24 rows (8 finger points, each a normal and two
// friction directions). M does not change while a step's rows are set up, so this solver forms M
// and its Cholesky factor once per multibody and step (joint_space_inertia.hpp) and gives each row
// its Jacobian and response from them.
//
// Everything else about a row is what Bullet 3.24's btMultiBodyConstraintSolver sets up for a
// contact point: the rigid-body side, the ERP/CFM (per point where the point says so),
// restitution, friction anchors, the friction pair of Bullet's plane space of the normal, the row
// order. Taken over for the solver modes World uses (two friction directions; no
// friction-direction caching, no articulated warm starting) and contact points without spinning
// or rolling friction; any other manifold, and every manifold without a multibody, goes to
// Bullet's own conversion. A multibody JointSpaceInertia does not support (spherical or planar
// joints, kinematic links) gets its rows' Jacobians and responses by Bullet's per-row passes.
//
// The sweeps over the rows (solveSingleIteration) are Bullet's, in its order and arithmetic,
// with the vector loops inlined and the friction cone's projection by a quotient instead of
// atan2, sin and cos (contact_row_iterations.cpp). Where spinning or rolling friction rows
// exist, or the implicit friction cone is off, Bullet's own sweep runs.
//
// Tests (test/sim/bullet/contact_row_solver_test.cpp): with Bullet's per-row Jacobian and response
// (shared_inverse_mass = false) and Bullet's sweep, every row field and every step equals
// Bullet's solver bit for bit; this sweep, and the shared M, agree with Bullet's to rounding.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "sim/bullet/bullet_version.hpp"
#include "sim/bullet/joint_space_inertia.hpp"

class btManifoldPoint;
class btMultiBody;
class btPersistentManifold;

namespace aerowrench::sim {

class ContactRowSolver : public btMultiBodyConstraintSolver {
 public:
  // shared_inverse_mass = false: every row by Bullet's per-row passes, as Bullet sets it up.
  explicit ContactRowSolver(bool shared_inverse_mass = true);

 protected:
  void convertContacts(btPersistentManifold** manifolds, int manifold_count,
                       const btContactSolverInfo& info) override;
  // One sweep over the rows (contact_row_iterations.cpp); Bullet's own where spinning or rolling
  // friction rows exist or the friction cone is off.
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int body_count,
                                btPersistentManifold** manifolds, int manifold_count,
                                btTypedConstraint** constraints, int constraint_count,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override;

 private:
  // A multibody of the manifolds being converted and its mass matrix, inertias_[index], formed
  // at its first row (valid: JointSpaceInertia supports it and M was positive definite).
  struct BodyInertia {
    btMultiBody* body;
    int index;
    bool valid;
  };

  bool takes_over(const btPersistentManifold& manifold) const;
  void add_contact_rows(btPersistentManifold& manifold, const btContactSolverInfo& info);
  void setup_row(btMultiBodySolverConstraint& row, const btVector3& direction_W,
                 btManifoldPoint& point, const btContactSolverInfo& info, bool friction);
  // Appends the row's Jacobian and unit-impulse response for `body` at point_W along
  // direction_W; returns their product, the body's part of the row's effective inverse mass.
  double add_multibody_response(btMultiBody& body, int link, const btVector3& point_W,
                                const btVector3& direction_W, int& delta_velocity_index,
                                int& jacobian_index);
  const JointSpaceInertia* shared_inertia(btMultiBody& body);

  // The impulse that would bring the row's relative velocity to its target, given the bodies'
  // velocity changes so far.
  double row_velocity(const btMultiBodySolverConstraint& row);
  void apply_row_impulse(const btMultiBodySolverConstraint& row, double impulse);
  // Projected Gauss-Seidel updates of one row within its limits, and of a friction pair within
  // its cone; each returns its velocity change along the row(s), the sweep's residual.
  double resolve_row(const btMultiBodySolverConstraint& row);
  double resolve_friction_pair(const btMultiBodySolverConstraint& first,
                               const btMultiBodySolverConstraint& second);

  bool shared_inverse_mass_;
  std::vector<BodyInertia> bodies_;
  std::vector<JointSpaceInertia> inertias_;  // reused from call to call: no allocation per step
  int inertias_used_ = 0;
  std::vector<btPersistentManifold*> bullet_manifolds_;
};

}  // namespace aerowrench::sim
