#pragma once
// A multibody world (discrete_multibody_world.hpp) whose simulation islands join bodies that
// touch, not bodies whose broadphase boxes overlap.
//
// Bullet puts two bodies in one island when their fattened broadphase boxes overlap (each box
// grown by 5 cm plus the predicted motion; btSimulationIslandManager::findUnions walks the pair
// cache), and an island falls asleep only when every body in it wants to. A robot is never
// allowed to sleep (sim/world/world_settings.hpp), so an object at rest within a few centimetres of
// it — a box on the table under a hovering manipulator — shared its island and never slept: its
// contact with the table was solved every step, 20–50 iterations of rows that applied nothing
// new. Here an island joins two bodies through a contact manifold that holds at least one point
// (the narrow phase runs first in each Bullet step, so a finger reaching a sleeping box joins
// it in the step of first contact, and the box is solved in that step), through a constraint,
// or through a multibody's joints (btMultiBodyDynamicsWorld adds those unions itself).
//
// A contact manifold without points has no rows to solve, so solving is unchanged: every row
// Bullet solves lies within one island either way. Only sleeping changes:
// test/sim/bullet/contact_island_world_test.cpp.

#include "sim/bullet/bullet_version.hpp"
#include "sim/bullet/discrete_multibody_world.hpp"

namespace aerowrench::sim {

class ContactIslandWorld final : public DiscreteMultiBodyWorld {
 public:
  ContactIslandWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                     btMultiBodyConstraintSolver* solver,
                     btCollisionConfiguration* collision_configuration);
};

}  // namespace aerowrench::sim
