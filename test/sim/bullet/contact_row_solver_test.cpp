// ContactRowSolver sets up the contact rows of multibodies itself (contact_row_solver.hpp).
// Tests, on a multibody falling onto a slab with a box falling onto it (restitution, friction
// anchors, rows with the multibody as either body and rigid-static contacts):
//  - its rows with Bullet's per-row passes, swept by Bullet: every step equals Bullet's own
//    solver bit for bit;
//  - its own sweep: the motion is Bullet's sweep's to rounding, through steps that slide on the
//    friction cone's edge;
//  - with the shared M⁻¹, every row (Jacobian, unit-impulse response, effective mass, right-hand
//    side, limits) agrees with Bullet's to rounding, and so does the motion;
//  - manifolds it does not take over (rolling friction) are Bullet's, bit for bit.

#include "sim/bullet/contact_row_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/bullet/falling_scene.hpp"

namespace aerowrench::sim {
namespace {

using test::kDt;

// Access to the rows a solver set up in its last step.
template <class SolverT>
struct RowsOf : SolverT {
  using btMultiBodyConstraintSolver::m_data;
  using btMultiBodyConstraintSolver::m_multiBodyFrictionContactConstraints;
  using btMultiBodyConstraintSolver::m_multiBodyNormalContactConstraints;
};

struct PerRowSolver : ContactRowSolver {
  PerRowSolver() : ContactRowSolver(/*shared_inverse_mass=*/false) {}
};

// ContactRowSolver's rows, Bullet's sweep over them.
template <class SolverT>
struct BulletSweep : SolverT {
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int body_count,
                                btPersistentManifold** manifolds, int manifold_count,
                                btTypedConstraint** constraints, int constraint_count,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override {
    return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, body_count,
                                                             manifolds, manifold_count, constraints,
                                                             constraint_count, info, debug_drawer);
  }
};

template <class SolverT>
using Scene = test::FallingScene<btMultiBodyDynamicsWorld, RowsOf<SolverT>>;

// Restitution on every body (the box arrives at ~1.8 m/s, above Bullet's 0.2 m/s threshold) and
// friction anchors on the box.
template <class SceneT>
void add_restitution_and_anchors(SceneT& scene) {
  scene.slab->setRestitution(0.5);
  scene.box->setRestitution(0.4);
  for (auto& collider : scene.colliders) collider->setRestitution(0.6);
  scene.box->setCollisionFlags(scene.box->getCollisionFlags() |
                               btCollisionObject::CF_HAS_FRICTION_ANCHOR);
}

// Largest difference between two solvers' rows of one kind, relative to the size of the field
// (absolute where it is below 1); -1 if the rows do not correspond (another count, another
// contact point or normal, another pairing of normal and friction rows).
template <class A, class B>
double row_difference(const btMultiBodyConstraintArray& rows_a, const A& solver_a,
                      const btMultiBodyConstraintArray& rows_b, const B& solver_b) {
  if (rows_a.size() != rows_b.size()) return -1.0;
  double worst = 0.0;
  auto compare = [&worst](double a, double b) {
    worst = std::max(worst, std::abs(a - b) / std::max(1.0, std::abs(a)));
  };
  for (int r = 0; r < rows_a.size(); ++r) {
    const btMultiBodySolverConstraint& a = rows_a[r];
    const btMultiBodySolverConstraint& b = rows_b[r];
    if (a.m_multiBodyA != nullptr && b.m_multiBodyA == nullptr) return -1.0;
    if (a.m_multiBodyB != nullptr && b.m_multiBodyB == nullptr) return -1.0;
    if (a.m_frictionIndex != b.m_frictionIndex) return -1.0;
    const auto* point_a = static_cast<const btManifoldPoint*>(a.m_originalContactPoint);
    const auto* point_b = static_cast<const btManifoldPoint*>(b.m_originalContactPoint);
    if ((point_a->getPositionWorldOnA() - point_b->getPositionWorldOnA()).length() > 1e-9 ||
        (point_a->m_normalWorldOnB - point_b->m_normalWorldOnB).length() > 1e-9) {
      return -1.0;  // another contact point, or box-box's other separating axis
    }
    compare(a.m_jacDiagABInv, b.m_jacDiagABInv);
    compare(a.m_rhs, b.m_rhs);
    compare(a.m_cfm, b.m_cfm);
    compare(a.m_lowerLimit, b.m_lowerLimit);
    compare(a.m_upperLimit, b.m_upperLimit);
    compare(a.m_friction, b.m_friction);
    for (int i = 0; i < 3; ++i) {
      compare(a.m_contactNormal1[i], b.m_contactNormal1[i]);
      compare(a.m_contactNormal2[i], b.m_contactNormal2[i]);
      compare(a.m_relpos1CrossNormal[i], b.m_relpos1CrossNormal[i]);
      compare(a.m_relpos2CrossNormal[i], b.m_relpos2CrossNormal[i]);
    }
    auto compare_block = [&](const btMultiBody* body, int index_a, int index_b) {
      for (int i = 0; i < body->getNumDofs() + 6; ++i) {
        compare(solver_a.m_data.m_jacobians[index_a + i], solver_b.m_data.m_jacobians[index_b + i]);
        compare(solver_a.m_data.m_deltaVelocitiesUnitImpulse[index_a + i],
                solver_b.m_data.m_deltaVelocitiesUnitImpulse[index_b + i]);
      }
    };
    if (a.m_multiBodyA != nullptr) compare_block(a.m_multiBodyA, a.m_jacAindex, b.m_jacAindex);
    if (a.m_multiBodyB != nullptr) compare_block(a.m_multiBodyB, a.m_jacBindex, b.m_jacBindex);
    if (a.m_multiBodyA == nullptr) {
      for (int i = 0; i < 3; ++i) compare(a.m_angularComponentA[i], b.m_angularComponentA[i]);
    }
    if (a.m_multiBodyB == nullptr) {
      for (int i = 0; i < 3; ++i) compare(a.m_angularComponentB[i], b.m_angularComponentB[i]);
    }
  }
  return worst;
}

double state_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

TEST(ContactRowSolver, RowsWithPerRowPassesStepAsBulletsBitForBit) {
  Scene<btMultiBodyConstraintSolver> bullet;
  Scene<BulletSweep<PerRowSolver>> ours;
  add_restitution_and_anchors(bullet);
  add_restitution_and_anchors(ours);
  int steps_with_rows = 0;
  int steps_with_rigid_rows = 0;
  for (int k = 0; k < 1500; ++k) {
    bullet.world->stepSimulation(kDt, 0, kDt);
    ours.world->stepSimulation(kDt, 0, kDt);
    ASSERT_EQ(bullet.state(), ours.state()) << "after step " << k + 1;
    const auto& rows = ours.solver.m_multiBodyNormalContactConstraints;
    ASSERT_EQ(row_difference(bullet.solver.m_multiBodyNormalContactConstraints, bullet.solver, rows,
                             ours.solver),
              0.0)
        << "after step " << k + 1;
    ASSERT_EQ(row_difference(bullet.solver.m_multiBodyFrictionContactConstraints, bullet.solver,
                             ours.solver.m_multiBodyFrictionContactConstraints, ours.solver),
              0.0)
        << "after step " << k + 1;
    if (rows.size() > 0) ++steps_with_rows;
    for (int r = 0; r < rows.size(); ++r) {
      if (rows[r].m_multiBodyA == nullptr || rows[r].m_multiBodyB == nullptr) {
        ++steps_with_rigid_rows;
        break;
      }
    }
  }
  EXPECT_GT(steps_with_rows, 1000);
  EXPECT_GT(steps_with_rigid_rows, 500);  // the box on the multibody
}

TEST(ContactRowSolver, SweepIsBulletsToRounding) {
  Scene<BulletSweep<PerRowSolver>> bullet;
  Scene<PerRowSolver> ours;
  add_restitution_and_anchors(bullet);
  add_restitution_and_anchors(ours);
  double worst_state = 0.0;
  int pairs_on_the_cone = 0;
  for (int k = 0; k < 1500; ++k) {
    bullet.world->stepSimulation(kDt, 0, kDt);
    ours.world->stepSimulation(kDt, 0, kDt);
    worst_state = std::max(worst_state, state_difference(bullet.state(), ours.state()));
    const auto& friction = ours.solver.m_multiBodyFrictionContactConstraints;
    for (int r = 0; r + 1 < friction.size(); r += 2) {
      const double limit = -friction[r].m_lowerLimit;
      const double total =
          std::hypot(friction[r].m_appliedImpulse, friction[r + 1].m_appliedImpulse);
      if (limit > 0.0 && total > (1.0 - 1e-9) * limit) ++pairs_on_the_cone;
    }
  }
  EXPECT_LT(worst_state, 1e-9);
  EXPECT_GT(worst_state, 0.0);       // not Bullet's trigonometry
  EXPECT_GT(pairs_on_the_cone, 20);  // the projection onto the cone's edge ran
}

TEST(ContactRowSolver, SharedInverseMassRowsAreBulletsToRounding) {
  Scene<btMultiBodyConstraintSolver> bullet;
  Scene<ContactRowSolver> ours;
  add_restitution_and_anchors(bullet);
  add_restitution_and_anchors(ours);
  int steps_compared = 0;
  int steps_not_corresponding = 0;
  int most_rows = 0;
  double worst_row = 0.0;
  double worst_state = 0.0;
  for (int k = 0; k < 1500; ++k) {
    bullet.world->stepSimulation(kDt, 0, kDt);
    ours.world->stepSimulation(kDt, 0, kDt);
    const double normal =
        row_difference(bullet.solver.m_multiBodyNormalContactConstraints, bullet.solver,
                       ours.solver.m_multiBodyNormalContactConstraints, ours.solver);
    const double friction =
        row_difference(bullet.solver.m_multiBodyFrictionContactConstraints, bullet.solver,
                       ours.solver.m_multiBodyFrictionContactConstraints, ours.solver);
    worst_state = std::max(worst_state, state_difference(bullet.state(), ours.state()));
    if (normal < 0.0 || friction < 0.0) {
      ++steps_not_corresponding;
      continue;
    }
    worst_row = std::max({worst_row, normal, friction});
    most_rows = std::max(most_rows, ours.solver.m_multiBodyNormalContactConstraints.size());
    if (ours.solver.m_multiBodyNormalContactConstraints.size() > 0) ++steps_compared;
  }
  EXPECT_LT(worst_row, 1e-9);  // rows of states that differ by up to 1e-9 (below)
  EXPECT_GT(worst_row, 0.0);   // the shared M⁻¹ was used: not Bullet's arithmetic
  EXPECT_GE(most_rows, 4);
  EXPECT_GT(steps_compared, 1000);
  // With states that differ by rounding, a point at the edge of the processing threshold may be
  // kept in one world and not the other, and box-box may pick another of two near-equal
  // separating axes (another normal at the same point); such steps are not compared row by row.
  EXPECT_LT(steps_not_corresponding, 15);
  EXPECT_LT(worst_state, 1e-9);
}

TEST(ContactRowSolver, LeavesManifoldsWithRollingFrictionToBullet) {
  Scene<btMultiBodyConstraintSolver> bullet;
  Scene<ContactRowSolver> ours;
  for (auto& collider : bullet.colliders) collider->setRollingFriction(0.01);
  for (auto& collider : ours.colliders) collider->setRollingFriction(0.01);
  bullet.slab->setRollingFriction(1.0);
  ours.slab->setRollingFriction(1.0);
  bullet.box->setRollingFriction(1.0);
  ours.box->setRollingFriction(1.0);
  for (int k = 0; k < 600; ++k) {
    bullet.world->stepSimulation(kDt, 0, kDt);
    ours.world->stepSimulation(kDt, 0, kDt);
    ASSERT_EQ(bullet.state(), ours.state()) << "after step " << k + 1;
  }
  EXPECT_GT(ours.contact_points(), 0);
}

}  // namespace
}  // namespace aerowrench::sim
