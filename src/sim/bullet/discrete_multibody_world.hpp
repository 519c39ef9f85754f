#pragma once
// A btMultiBodyDynamicsWorld for discrete stepping: it does not predict where each multibody
// link will be at the end of the step.
//
// Before its collision pass, btMultiBodyDynamicsWorld integrates every multibody's positions
// once more into scratch buffers (btMultiBody::predictPositionsMultiDof) and sets the link
// colliders' interpolation transforms from them. Only continuous collision detection reads those
// (time-of-impact queries under DISPATCH_CONTINUOUS; the swept boxes of
// btCollisionWorld::updateSingleAabb are for rigid bodies only), and the steps here are
// discrete: stepSimulation with maxSubSteps = 0 and Bullet's default DISPATCH_DISCRETE. The
// rigid bodies' own prediction (their damping, their CCD transforms) still runs. Every step is
// that of btMultiBodyDynamicsWorld bit for bit (test/sim/bullet/discrete_multibody_world_test.cpp);
// the prediction was 3 % of the instructions of a pick_and_place run.

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include "sim/bullet/bullet_version.hpp"

namespace aerowrench::sim {

class DiscreteMultiBodyWorld : public btMultiBodyDynamicsWorld {
 public:
  DiscreteMultiBodyWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                         btMultiBodyConstraintSolver* solver,
                         btCollisionConfiguration* collision_configuration);

 protected:
  void predictUnconstraintMotion(btScalar dt_s) override;
};

}  // namespace aerowrench::sim
