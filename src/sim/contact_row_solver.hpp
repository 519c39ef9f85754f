#pragma once
// A btMultiBodyConstraintSolver whose contact rows on a multibody share one inverse mass matrix.
//
// A contact row needs the velocity response of each body to a unit impulse along it; for a
// multibody that is M⁻¹ Jᵀ (M: the joint-space mass matrix, J: the row's Jacobian), which
// Bullet's solver computes for every row with a pass of the articulated-body algorithm over the
// whole tree (btMultiBody::calcAccelerationDeltasMultiDof). M does not change while a step's rows
// are set up, so when a multibody has more contact rows than velocity coordinates (6 + its
// joints), this solver forms M⁻¹ once, column by column with that same pass, and gives each row
// its response as a matrix-vector product. A friction grasp by pelican_arm has 24 rows on its 11
// coordinates (8 finger points, each a normal and two friction directions): 11 passes a step
// instead of 24. With fewer rows the per-row pass is cheaper, and is kept.
//
// Everything else about a row is what Bullet 3.24's btMultiBodyConstraintSolver sets up for a
// contact point: Jacobians by btMultiBody::fillContactJacobianMultiDof, the rigid-body side, the
// ERP/CFM (per point where the point says so), restitution, friction anchors, the friction pair
// of Bullet's plane space of the normal, the row order. Taken over for the solver modes World
// uses (two friction directions; no friction-direction caching, no articulated warm starting) and
// contact points without spinning or rolling friction; any other manifold, and every manifold
// without a multibody, goes to Bullet's own conversion. Tests (test/sim/contact_row_solver_test
// .cpp): with the per-row pass every row field and every step equals Bullet's bit for bit; with
// the shared M⁻¹ the rows agree to rounding.

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "sim/joint_space_inertia.hpp"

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

  bool shared_inverse_mass_;
  std::vector<BodyInertia> bodies_;
  std::vector<JointSpaceInertia> inertias_;  // reused from call to call: no allocation per step
  int inertias_used_ = 0;
  std::vector<btPersistentManifold*> taken_manifolds_;
  std::vector<btPersistentManifold*> bullet_manifolds_;
};

}  // namespace aerowrench::sim
