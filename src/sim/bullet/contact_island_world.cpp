#include "sim/bullet/contact_island_world.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btSimulationIslandManager.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <LinearMath/btAlignedAllocator.h>

#include <new>

namespace aerowrench::sim {
namespace {

class ContactIslandManager final : public btSimulationIslandManager {
 public:
  void updateActivationState(btCollisionWorld* world, btDispatcher* dispatcher) override {
    // Bullet's own pass numbers the bodies (island tags) and joins broadphase pairs; keep the
    // numbering, forget the joins.
    btSimulationIslandManager::updateActivationState(world, dispatcher);
    initUnionFind(getUnionFind().getNumElements());
    for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(i);
      if (manifold->getNumContacts() == 0) continue;
      const btCollisionObject* a = manifold->getBody0();
      const btCollisionObject* b = manifold->getBody1();
      if (a->mergesSimulationIslands() && b->mergesSimulationIslands()) {
        getUnionFind().unite(a->getIslandTag(), b->getIslandTag());
      }
    }
  }
};

}  // namespace

ContactIslandWorld::ContactIslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                                       btMultiBodyConstraintSolver* solver,
                                       btCollisionConfiguration* collision_configuration)
    : DiscreteMultiBodyWorld(dispatcher, broadphase, solver, collision_configuration) {
  // btDiscreteDynamicsWorld's constructor made its own manager this way and its destructor
  // frees m_islandManager the same way (through the virtual destructor).
  m_islandManager->~btSimulationIslandManager();
  btAlignedFree(m_islandManager);
  void* memory = btAlignedAlloc(sizeof(ContactIslandManager), 16);
  m_islandManager = new (memory) ContactIslandManager();
}

}  // namespace aerowrench::sim
