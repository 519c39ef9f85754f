#include "sim/world/contact_loads.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "check/parameter_check.hpp"
#include "sim/world/bullet_conversions.hpp"

namespace aerowrench::sim {
namespace {

// The body index (Bullet link + 1) of a collision object of `robot`, or −1.
int body_of(const btCollisionObject* object, const Robot& robot) {
  const auto* collider = btMultiBodyLinkCollider::upcast(object);
  if (collider == nullptr || collider->m_multiBody != &robot.multibody()) return -1;
  return collider->m_link + 1;
}

void add_load(BodyLoad& load, const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& p_W_m) {
  load.force_W_N += f_W_N;
  load.moment_about_W_origin_Nm += p_W_m.cross(f_W_N);
}

// Adds every manifold point's load to loads[index_of(body)] for the bodies with an index >= 0.
template <typename IndexOf>
void add_contact_loads(World& world, double dt_s, const IndexOf& index_of,
                       std::vector<BodyLoad>& loads) {
  btDispatcher* dispatcher = world.bullet_world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const int body0 = index_of(manifold->getBody0());
    const int body1 = index_of(manifold->getBody1());
    if (body0 < 0 && body1 < 0) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const Eigen::Vector3d impulse_on_0_Ns =
          to_eigen(point.m_normalWorldOnB) * point.m_appliedImpulse +
          to_eigen(point.m_lateralFrictionDir1) * point.m_appliedImpulseLateral1 +
          to_eigen(point.m_lateralFrictionDir2) * point.m_appliedImpulseLateral2;
      const Eigen::Vector3d f_on_0_W_N = impulse_on_0_Ns / dt_s;
      if (body0 >= 0) {
        add_load(loads[static_cast<std::size_t>(body0)], f_on_0_W_N,
                 to_eigen(point.getPositionWorldOnA()));
      }
      if (body1 >= 0) {
        add_load(loads[static_cast<std::size_t>(body1)], -f_on_0_W_N,
                 to_eigen(point.getPositionWorldOnB()));
      }
    }
  }
}

}  // namespace

std::vector<BodyLoad> contact_loads_on_bodies(World& world, const Robot& robot, double dt_s) {
  std::vector<BodyLoad> loads;
  contact_loads_on_bodies(world, robot, dt_s, loads);
  return loads;
}

void contact_loads_on_bodies(World& world, const Robot& robot, double dt_s,
                             std::vector<BodyLoad>& loads) {
  check::require_positive("contact_loads_on_bodies: dt_s", dt_s, "s");
  loads.assign(static_cast<std::size_t>(robot.multibody().getNumLinks() + 1), BodyLoad{});
  add_contact_loads(
      world, dt_s, [&](const btCollisionObject* object) { return body_of(object, robot); }, loads);
}

BodyLoad contact_load_on_object(World& world, const btCollisionObject& object, double dt_s) {
  check::require_positive("contact_load_on_object: dt_s", dt_s, "s");
  std::vector<BodyLoad> loads(1);
  add_contact_loads(
      world, dt_s, [&](const btCollisionObject* other) { return other == &object ? 0 : -1; },
      loads);
  return loads[0];
}

}  // namespace aerowrench::sim
