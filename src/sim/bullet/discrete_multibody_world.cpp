#include "sim/bullet/discrete_multibody_world.hpp"

namespace aerowrench::sim {

DiscreteMultiBodyWorld::DiscreteMultiBodyWorld(btDispatcher* dispatcher,
                                               btBroadphaseInterface* broadphase,
                                               btMultiBodyConstraintSolver* solver,
                                               btCollisionConfiguration* collision_configuration)
    : btMultiBodyDynamicsWorld(dispatcher, broadphase, solver, collision_configuration) {}

void DiscreteMultiBodyWorld::predictUnconstraintMotion(btScalar dt_s) {
  // btMultiBodyDynamicsWorld's version adds predictMultiBodyTransforms(dt_s).
  btDiscreteDynamicsWorld::predictUnconstraintMotion(dt_s);
}

}  // namespace aerowrench::sim
