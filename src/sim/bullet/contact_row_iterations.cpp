// ContactRowSolver's projected Gauss-Seidel sweep over the multibody rows: Bullet 3.24's order
// and arithmetic (btMultiBodyConstraintSolver::solveSingleIteration and its row updates), with
// the vector loops inlined here, and the friction cone's projection by a quotient instead of
// trigonometry (resolve_friction_pair).
//
// A multibody's velocity change so far is kept once, in the multibody (btMultiBody's delta
// velocity vector, which the world adds to its velocities after the solve). Bullet's sweep
// keeps a second copy in the solver's data (m_deltaVelocities), updated with the same impulses
// in the same order, so equal bit for bit, and reads that one; nothing after the sweeps reads it
// (solveGroupCacheFriendlyFinish writes back applied impulses and constraint forces only).

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>

#include "sim/bullet/contact_row_solver.hpp"

namespace aerowrench::sim {
namespace {

double dot(const btScalar* a, const btScalar* b, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

void mark_moved(const btMultiBodySolverConstraint& row) {
  if (row.m_multiBodyA != nullptr) row.m_multiBodyA->setPosUpdated(false);
  if (row.m_multiBodyB != nullptr) row.m_multiBodyB->setPosUpdated(false);
}

}  // namespace

double ContactRowSolver::row_velocity(const btMultiBodySolverConstraint& row) {
  double velocity_A = 0.0;
  double velocity_B = 0.0;
  if (row.m_multiBodyA != nullptr) {
    velocity_A =
        dot(&m_data.m_jacobians[row.m_jacAindex], row.m_multiBodyA->getDeltaVelocityVector(),
            row.m_multiBodyA->getNumDofs() + 6);
  } else if (row.m_solverBodyIdA >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    velocity_A += row.m_contactNormal1.dot(body.internalGetDeltaLinearVelocity()) +
                  row.m_relpos1CrossNormal.dot(body.internalGetDeltaAngularVelocity());
  }
  if (row.m_multiBodyB != nullptr) {
    velocity_B =
        dot(&m_data.m_jacobians[row.m_jacBindex], row.m_multiBodyB->getDeltaVelocityVector(),
            row.m_multiBodyB->getNumDofs() + 6);
  } else if (row.m_solverBodyIdB >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    velocity_B += row.m_contactNormal2.dot(body.internalGetDeltaLinearVelocity()) +
                  row.m_relpos2CrossNormal.dot(body.internalGetDeltaAngularVelocity());
  }
  // Returned as the impulse that would cancel it, split as Bullet subtracts it.
  double impulse = row.m_rhs - row.m_appliedImpulse * row.m_cfm;
  impulse -= velocity_A * row.m_jacDiagABInv;
  impulse -= velocity_B * row.m_jacDiagABInv;
  return impulse;
}

void ContactRowSolver::apply_row_impulse(const btMultiBodySolverConstraint& row, double impulse) {
  if (row.m_multiBodyA != nullptr) {
    row.m_multiBodyA->applyDeltaVeeMultiDof2(&m_data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex],
                                             impulse);
  } else if (row.m_solverBodyIdA >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdA];
    body.internalApplyImpulse(row.m_contactNormal1 * body.internalGetInvMass(),
                              row.m_angularComponentA, impulse);
  }
  if (row.m_multiBodyB != nullptr) {
    row.m_multiBodyB->applyDeltaVeeMultiDof2(&m_data.m_deltaVelocitiesUnitImpulse[row.m_jacBindex],
                                             impulse);
  } else if (row.m_solverBodyIdB >= 0) {
    btSolverBody& body = m_tmpSolverBodyPool[row.m_solverBodyIdB];
    body.internalApplyImpulse(row.m_contactNormal2 * body.internalGetInvMass(),
                              row.m_angularComponentB, impulse);
  }
}

double ContactRowSolver::resolve_row(const btMultiBodySolverConstraint& row) {
  double impulse = row_velocity(row);
  const double total = row.m_appliedImpulse + impulse;
  if (total < row.m_lowerLimit) {
    impulse = row.m_lowerLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_lowerLimit;
  } else if (total > row.m_upperLimit) {
    impulse = row.m_upperLimit - row.m_appliedImpulse;
    row.m_appliedImpulse = row.m_upperLimit;
  } else {
    row.m_appliedImpulse = total;
  }
  apply_row_impulse(row, impulse);
  return impulse / row.m_jacDiagABInv;
}

double ContactRowSolver::resolve_friction_pair(const btMultiBodySolverConstraint& first,
                                               const btMultiBodySolverConstraint& second) {
  // Both rows' unconstrained updates against the same velocities (second first, as Bullet),
  // then, outside the friction cone, the pair's total clipped componentwise to the cone's edge
  // along the direction of the unclipped total t: |limit| t_k / ‖t‖. Bullet takes the direction's
  // cosine and sine as cos and sin of atan2 (three libm calls); the quotient is the same to
  // rounding.
  double impulse_second = row_velocity(second);
  const double total_second = second.m_appliedImpulse + impulse_second;
  double impulse_first = row_velocity(first);
  const double total_first = first.m_appliedImpulse + impulse_first;
  auto clip = [](const btMultiBodySolverConstraint& row, double total, double limit,
                 double& impulse) {
    if (total < -limit) {
      impulse = -limit - row.m_appliedImpulse;
      row.m_appliedImpulse = -limit;
    } else if (total > limit) {
      impulse = limit - row.m_appliedImpulse;
      row.m_appliedImpulse = limit;
    } else {
      row.m_appliedImpulse = total;
    }
  };
  if (total_first * total_first + total_second * total_second >=
      first.m_lowerLimit * second.m_lowerLimit) {
    const double length = std::sqrt(total_first * total_first + total_second * total_second);
    // A zero total sits at the apex of a zero cone (no normal impulse): both clip to 0.
    const double cosine_first = length > 0.0 ? total_first / length : 0.0;
    const double cosine_second = length > 0.0 ? total_second / length : 0.0;
    clip(first, total_first, std::abs(first.m_lowerLimit * cosine_first), impulse_first);
    clip(second, total_second, std::abs(second.m_lowerLimit * cosine_second), impulse_second);
  } else {
    first.m_appliedImpulse = total_first;
    second.m_appliedImpulse = total_second;
  }
  apply_row_impulse(first, impulse_first);
  apply_row_impulse(second, impulse_second);
  return impulse_first / first.m_jacDiagABInv + impulse_second / second.m_jacDiagABInv;
}

btScalar ContactRowSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                                int body_count, btPersistentManifold** manifolds,
                                                int manifold_count, btTypedConstraint** constraints,
                                                int constraint_count,
                                                const btContactSolverInfo& info,
                                                btIDebugDraw* debug_drawer) {
  const bool cone_friction = (info.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0 &&
                             (info.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  if (!cone_friction || m_multiBodySpinningFrictionContactConstraints.size() > 0 ||
      m_multiBodyTorsionalFrictionContactConstraints.size() > 0) {
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, body_count,
                                                             manifolds, manifold_count, constraints,
                                                             constraint_count, info, debug_drawer);
  }
  // Rigid-body rows.
  double residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info,
      debug_drawer);

  // Joint limits and motors, in alternating order, as many inner sweeps as the info asks.
  double non_contact_residual = 0.0;
  const int non_contact_rows = m_multiBodyNonContactConstraints.size();
  for (int inner = 0; inner < info.m_numNonContactInnerIterations; ++inner) {
    non_contact_residual = 0.0;
    for (int j = 0; j < non_contact_rows; ++j) {
      const int index = (iteration & 1) != 0 ? j : non_contact_rows - 1 - j;
      const btMultiBodySolverConstraint& row = m_multiBodyNonContactConstraints[index];
      const double r = resolve_row(row);
      non_contact_residual = btMax(non_contact_residual, r * r);
      mark_moved(row);
    }
  }
  residual = btMax(residual, non_contact_residual);

  const bool contact_sweep = iteration < info.m_numIterations;
  for (int j = 0; j < m_multiBodyNormalContactConstraints.size(); ++j) {
    const btMultiBodySolverConstraint& row = m_multiBodyNormalContactConstraints[j];
    const double r = contact_sweep ? resolve_row(row) : 0.0;
    residual = btMax(residual, r * r);
    mark_moved(row);
  }

  // Friction pairs, their limits ±μ × this sweep's normal impulse.
  if (!contact_sweep) return residual;
  for (int j = 0; j + 1 < m_multiBodyFrictionContactConstraints.size(); j += 2) {
    btMultiBodySolverConstraint& first = m_multiBodyFrictionContactConstraints[j];
    btMultiBodySolverConstraint& second = m_multiBodyFrictionContactConstraints[j + 1];
    if (first.m_frictionIndex != second.m_frictionIndex) continue;
    const double normal_impulse =
        m_multiBodyNormalContactConstraints[first.m_frictionIndex].m_appliedImpulse;
    for (btMultiBodySolverConstraint* row : {&first, &second}) {
      row->m_lowerLimit = -(row->m_friction * normal_impulse);
      row->m_upperLimit = row->m_friction * normal_impulse;
    }
    const double r = resolve_friction_pair(first, second);
    residual = btMax(residual, r * r);
    mark_moved(second);
    mark_moved(first);
  }
  return residual;
}

}  // namespace aerowrench::sim
