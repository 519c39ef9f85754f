#include "sim/bullet/contact_row_solver.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

namespace aerowrench::sim {
namespace {

btMultiBody* multibody_of(const btCollisionObject* object) {
  const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
  return collider != nullptr ? collider->m_multiBody : nullptr;
}

int link_of(const btCollisionObject* object) {
  const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
  return collider != nullptr ? collider->m_link : -1;
}

bool within_processing_threshold(const btPersistentManifold& manifold,
                                 const btManifoldPoint& point) {
  return point.getDistance() <= manifold.getContactProcessingThreshold();
}

// Where a multibody contact row's lever arm starts: the link's (or base's) frame origin.
const btVector3& frame_origin_W(const btMultiBody& body, int link) {
  return link < 0 ? body.getBasePos() : body.getLink(link).m_cachedWorldTransform.getOrigin();
}

// A rigid body's velocity at lever arm r_W along direction_W as the solver sees it: with this
// step's applied force and torque already integrated (the solver bodies carry them as a
// pending velocity change).
double rigid_velocity_along(const btRigidBody& body, const btVector3& r_W,
                            const btVector3& direction_W, double dt_s) {
  return (body.getVelocityInLocalPoint(r_W) +
          (body.getTotalTorque() * body.getInvInertiaTensorWorld() * dt_s).cross(r_W) +
          body.getTotalForce() * body.getInvMass() * dt_s)
      .dot(direction_W);
}

}  // namespace

ContactRowSolver::ContactRowSolver(bool shared_inverse_mass)
    : shared_inverse_mass_(shared_inverse_mass) {}

void ContactRowSolver::convertContacts(btPersistentManifold** manifolds, int manifold_count,
                                       const btContactSolverInfo& info) {
  const int mode = info.m_solverMode;
  const bool mode_taken_over = (mode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 &&
                               (mode & SOLVER_ENABLE_FRICTION_DIRECTION_CACHING) == 0 &&
                               (mode & SOLVER_USE_ARTICULATED_WARMSTARTING) == 0;
  if (!mode_taken_over) {
    btMultiBodyConstraintSolver::convertContacts(manifolds, manifold_count, info);
    return;
  }
  bodies_.clear();
  inertias_used_ = 0;
  bullet_manifolds_.clear();
  for (int i = 0; i < manifold_count; ++i) {
    if (takes_over(*manifolds[i])) {
      add_contact_rows(*manifolds[i], info);
    } else {
      bullet_manifolds_.push_back(manifolds[i]);
    }
  }
  // The rest of the contacts, and the rows of the multibody constraints (joint limits, motors).
  btMultiBodyConstraintSolver::convertContacts(bullet_manifolds_.data(),
                                               static_cast<int>(bullet_manifolds_.size()), info);
}

bool ContactRowSolver::takes_over(const btPersistentManifold& manifold) const {
  if (multibody_of(manifold.getBody0()) == nullptr &&
      multibody_of(manifold.getBody1()) == nullptr) {
    return false;
  }
  for (int j = 0; j < manifold.getNumContacts(); ++j) {
    const btManifoldPoint& point = manifold.getContactPoint(j);
    if (within_processing_threshold(manifold, point) &&
        (point.m_combinedSpinningFriction > 0.0 || point.m_combinedRollingFriction > 0.0)) {
      return false;
    }
  }
  return true;
}

void ContactRowSolver::add_contact_rows(btPersistentManifold& manifold,
                                        const btContactSolverInfo& info) {
  auto* object_A = const_cast<btCollisionObject*>(manifold.getBody0());
  auto* object_B = const_cast<btCollisionObject*>(manifold.getBody1());
  btMultiBody* body_A = multibody_of(object_A);
  btMultiBody* body_B = multibody_of(object_B);
  const int solver_body_A =
      body_A != nullptr ? -1 : getOrInitSolverBody(*object_A, info.m_timeStep);
  const int solver_body_B =
      body_B != nullptr ? -1 : getOrInitSolverBody(*object_B, info.m_timeStep);
  auto start_row = [&](btMultiBodySolverConstraint& row, btManifoldPoint& point) {
    row.m_orgConstraint = nullptr;
    row.m_orgDofIndex = -1;
    row.m_solverBodyIdA = solver_body_A;
    row.m_solverBodyIdB = solver_body_B;
    row.m_multiBodyA = body_A;
    row.m_linkA = link_of(object_A);
    row.m_multiBodyB = body_B;
    row.m_linkB = link_of(object_B);
    row.m_originalContactPoint = &point;
  };

  for (int j = 0; j < manifold.getNumContacts(); ++j) {
    btManifoldPoint& point = manifold.getContactPoint(j);
    if (!within_processing_threshold(manifold, point)) {
      point.m_appliedImpulse = 0.0;  // nothing to warm start from
      point.m_prevRHS = 0.0;
      continue;
    }
    const int normal_index = m_multiBodyNormalContactConstraints.size();
    btMultiBodySolverConstraint& normal_row =
        m_multiBodyNormalContactConstraints.expandNonInitializing();
    start_row(normal_row, point);
    setup_row(normal_row, point.m_normalWorldOnB, point, info, /*friction=*/false);

    // Two friction rows, adjacent (the solver's implicit friction cone takes them as a pair),
    // along Bullet's plane space of the normal.
    normal_row.m_frictionIndex = m_multiBodyFrictionContactConstraints.size();
    btPlaneSpace1(point.m_normalWorldOnB, point.m_lateralFrictionDir1, point.m_lateralFrictionDir2);
    point.m_lateralFrictionDir1.normalize();
    point.m_lateralFrictionDir2.normalize();
    for (btVector3* direction_W : {&point.m_lateralFrictionDir1, &point.m_lateralFrictionDir2}) {
      applyAnisotropicFriction(object_A, *direction_W, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      applyAnisotropicFriction(object_B, *direction_W, btCollisionObject::CF_ANISOTROPIC_FRICTION);
      btMultiBodySolverConstraint& friction_row =
          m_multiBodyFrictionContactConstraints.expandNonInitializing();
      start_row(friction_row, point);
      friction_row.m_frictionIndex = normal_index;
      setup_row(friction_row, *direction_W, point, info, /*friction=*/true);
    }
    if ((info.m_solverMode & SOLVER_DISABLE_VELOCITY_DEPENDENT_FRICTION_DIRECTION) != 0) {
      point.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    }
  }
}

void ContactRowSolver::setup_row(btMultiBodySolverConstraint& row, const btVector3& direction_W,
                                 btManifoldPoint& point, const btContactSolverInfo& info,
                                 bool friction) {
  const btVector3& point_A_W = point.getPositionWorldOnA();
  const btVector3& point_B_W = point.getPositionWorldOnB();
  btMultiBody* body_A = row.m_multiBodyA;
  btMultiBody* body_B = row.m_multiBodyB;
  btSolverBody* solver_A = body_A != nullptr ? nullptr : &m_tmpSolverBodyPool[row.m_solverBodyIdA];
  btSolverBody* solver_B = body_B != nullptr ? nullptr : &m_tmpSolverBodyPool[row.m_solverBodyIdB];
  const btRigidBody* rigid_A = solver_A != nullptr ? solver_A->m_originalBody : nullptr;
  const btRigidBody* rigid_B = solver_B != nullptr ? solver_B->m_originalBody : nullptr;
  const double dt_s = info.m_timeStep;

  // Constraint force mixing and error reduction: cfm = 1 / (dt kp + kd), erp = dt kp / (dt kp +
  // kd) for a contact given a stiffness kp and damping kd.
  double cfm = friction ? info.m_frictionCFM : info.m_globalCfm;
  double erp = friction ? info.m_frictionERP : info.m_erp2;
  if (!friction) {
    const int flags = point.m_contactPointFlags;
    if ((flags & (BT_CONTACT_FLAG_HAS_CONTACT_CFM | BT_CONTACT_FLAG_HAS_CONTACT_ERP)) != 0) {
      if ((flags & BT_CONTACT_FLAG_HAS_CONTACT_CFM) != 0) cfm = point.m_contactCFM;
      if ((flags & BT_CONTACT_FLAG_HAS_CONTACT_ERP) != 0) erp = point.m_contactERP;
    } else if ((flags & BT_CONTACT_FLAG_CONTACT_STIFFNESS_DAMPING) != 0) {
      double denominator =
          dt_s * point.m_combinedContactStiffness1 + point.m_combinedContactDamping1;
      if (denominator < SIMD_EPSILON) denominator = SIMD_EPSILON;
      cfm = 1.0 / denominator;
      erp = (dt_s * point.m_combinedContactStiffness1) / denominator;
    }
  }
  cfm *= 1.0 / dt_s;

  // Each side: lever arm, unit-impulse response and its part of the effective inverse mass.
  btVector3 r_A_W;
  double inverse_mass_A = 0.0;
  row.m_contactNormal1 = direction_W;
  if (body_A != nullptr) {
    r_A_W = point_A_W - frame_origin_W(*body_A, row.m_linkA);
    inverse_mass_A = add_multibody_response(*body_A, row.m_linkA, point_A_W, direction_W,
                                            row.m_deltaVelAindex, row.m_jacAindex);
    row.m_relpos1CrossNormal = r_A_W.cross(direction_W);
  } else {
    r_A_W = point_A_W - solver_A->getWorldTransform().getOrigin();
    const btVector3 torque_axis = r_A_W.cross(direction_W);
    row.m_relpos1CrossNormal = torque_axis;
    row.m_angularComponentA = rigid_A != nullptr ? rigid_A->getInvInertiaTensorWorld() *
                                                       torque_axis * rigid_A->getAngularFactor()
                                                 : btVector3(0, 0, 0);
    if (rigid_A != nullptr) {
      inverse_mass_A =
          rigid_A->getInvMass() + direction_W.dot(row.m_angularComponentA.cross(r_A_W));
    }
  }
  btVector3 r_B_W;
  double inverse_mass_B = 0.0;
  row.m_contactNormal2 = -direction_W;
  if (body_B != nullptr) {
    r_B_W = point_B_W - frame_origin_W(*body_B, row.m_linkB);
    inverse_mass_B = add_multibody_response(*body_B, row.m_linkB, point_B_W, -direction_W,
                                            row.m_deltaVelBindex, row.m_jacBindex);
    row.m_relpos2CrossNormal = -r_B_W.cross(direction_W);
  } else {
    r_B_W = point_B_W - solver_B->getWorldTransform().getOrigin();
    const btVector3 torque_axis = r_B_W.cross(direction_W);
    row.m_relpos2CrossNormal = -torque_axis;
    row.m_angularComponentB = rigid_B != nullptr ? rigid_B->getInvInertiaTensorWorld() *
                                                       -torque_axis * rigid_B->getAngularFactor()
                                                 : btVector3(0, 0, 0);
    if (rigid_B != nullptr) {
      inverse_mass_B =
          rigid_B->getInvMass() + direction_W.dot((-row.m_angularComponentB).cross(r_B_W));
    }
  }
  const double effective_inverse_mass = inverse_mass_A + inverse_mass_B + cfm;
  // A row with no effective mass (redundant or singular) is disabled.
  row.m_jacDiagABInv =
      effective_inverse_mass > SIMD_EPSILON ? info.m_sor / effective_inverse_mass : 0.0;

  // The separation to correct: along the normal, the penetration (negative) less Bullet's slop;
  // along a friction direction, an anchored point's drift from where it first touched.
  double distance_m = 0.0;
  if (!friction) {
    distance_m = point.getDistance() + info.m_linearSlop;
  } else if ((point.m_contactPointFlags & BT_CONTACT_FLAG_FRICTION_ANCHOR) != 0) {
    distance_m = (point_A_W - point_B_W).dot(direction_W);
  }

  // Relative velocity of A with respect to B along the row.
  double velocity_mps = 0.0;
  if (body_A != nullptr) {
    const btScalar* jacobian = &m_data.m_jacobians[row.m_jacAindex];
    for (int i = 0; i < body_A->getNumDofs() + 6; ++i) {
      velocity_mps += body_A->getVelocityVector()[i] * jacobian[i];
    }
  } else if (rigid_A != nullptr) {
    velocity_mps += rigid_velocity_along(*rigid_A, r_A_W, row.m_contactNormal1, dt_s);
  }
  if (body_B != nullptr) {
    const btScalar* jacobian = &m_data.m_jacobians[row.m_jacBindex];
    for (int i = 0; i < body_B->getNumDofs() + 6; ++i) {
      velocity_mps += body_B->getVelocityVector()[i] * jacobian[i];
    }
  } else if (rigid_B != nullptr) {
    velocity_mps += rigid_velocity_along(*rigid_B, r_B_W, row.m_contactNormal2, dt_s);
  }
  row.m_friction = point.m_combinedFriction;

  double restitution_mps = 0.0;
  if (!friction) {
    restitution_mps = restitutionCurve(velocity_mps, point.m_combinedRestitution,
                                       info.m_restitutionVelocityThreshold);
    if (restitution_mps <= 0.0) restitution_mps = 0.0;
  }

  // Right-hand side: the velocity to reach, plus the error reduction of the separation. A
  // separated point (distance > 0) may close its gap in this step but not more.
  double position_error_mps = 0.0;
  double velocity_error_mps = restitution_mps - velocity_mps;
  if (friction || distance_m <= 0.0) {
    position_error_mps = -distance_m * erp / dt_s;
  } else {
    velocity_error_mps -= distance_m / dt_s;
  }
  row.m_rhs = position_error_mps * row.m_jacDiagABInv + velocity_error_mps * row.m_jacDiagABInv;
  row.m_rhsPenetration = 0.0;
  row.m_lowerLimit = friction ? -row.m_friction : 0.0;
  row.m_upperLimit = friction ? row.m_friction : 1e10;
  row.m_cfm = cfm * row.m_jacDiagABInv;
  row.m_appliedImpulse = 0.0;
  row.m_appliedPushImpulse = 0.0;
}

double ContactRowSolver::add_multibody_response(btMultiBody& body, int link,
                                                const btVector3& point_W,
                                                const btVector3& direction_W,
                                                int& delta_velocity_index, int& jacobian_index) {
  const int coordinates = body.getNumDofs() + 6;
  // One velocity-change block per multibody, shared by all its rows (the solver's companion id).
  if (body.getCompanionId() < 0) {
    body.setCompanionId(m_data.m_deltaVelocities.size());
    m_data.m_deltaVelocities.resize(m_data.m_deltaVelocities.size() + coordinates);
  }
  delta_velocity_index = body.getCompanionId();
  const JointSpaceInertia* inertia = shared_inertia(body);

  jacobian_index = m_data.m_jacobians.size();
  m_data.m_jacobians.resize(jacobian_index + coordinates);
  m_data.m_deltaVelocitiesUnitImpulse.resize(jacobian_index + coordinates);
  btScalar* jacobian = &m_data.m_jacobians[jacobian_index];
  btScalar* response = &m_data.m_deltaVelocitiesUnitImpulse[jacobian_index];
  if (inertia != nullptr) {
    inertia->contact_jacobian(link, point_W, direction_W, jacobian);
    inertia->apply_inverse(jacobian, response);
  } else {
    body.fillContactJacobianMultiDof(link, point_W, direction_W, jacobian, m_data.scratch_r,
                                     m_data.scratch_v, m_data.scratch_m);
    body.calcAccelerationDeltasMultiDof(jacobian, response, m_data.scratch_r, m_data.scratch_v);
  }
  double product = 0.0;
  for (int i = 0; i < coordinates; ++i) product += jacobian[i] * response[i];
  return product;
}

const JointSpaceInertia* ContactRowSolver::shared_inertia(btMultiBody& body) {
  if (!shared_inverse_mass_) return nullptr;
  for (const BodyInertia& entry : bodies_) {
    if (entry.body == &body) return entry.valid ? &inertias_[entry.index] : nullptr;
  }
  BodyInertia entry{&body, inertias_used_, false};
  if (JointSpaceInertia::supports(body)) {
    if (inertias_used_ == static_cast<int>(inertias_.size())) inertias_.emplace_back();
    ++inertias_used_;
    entry.valid = inertias_[entry.index].update(body);
  }
  bodies_.push_back(entry);
  return entry.valid ? &inertias_[entry.index] : nullptr;
}

}  // namespace aerowrench::sim
