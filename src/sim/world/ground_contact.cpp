#include "sim/world/ground_contact.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>

namespace aerowrench::sim {

std::vector<int> links_touching_ground(World& world, const Robot& robot, double tolerance_m) {
  std::vector<int> links;
  const btCollisionObject* ground = world.ground();
  if (!ground) return links;
  btDispatcher* dispatcher = world.bullet_world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (manifold->getBody0() == ground) other = manifold->getBody1();
    if (manifold->getBody1() == ground) other = manifold->getBody0();
    if (!other) continue;  // a pair without the ground
    const auto* collider = btMultiBodyLinkCollider::upcast(other);
    if (!collider || collider->m_multiBody != &robot.multibody()) continue;
    const bool collider_is_body0 = manifold->getBody0() == other;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > tolerance_m) continue;
      // The URDF link of the touching shape (links merged into one body share its collider).
      const int link = robot.link_of_collider_child(
          collider->m_link, collider_is_body0 ? point.m_index0 : point.m_index1);
      if (std::find(links.begin(), links.end(), link) == links.end()) links.push_back(link);
    }
  }
  std::sort(links.begin(), links.end());
  return links;
}

std::optional<LinkBelowGround> first_link_below_ground(World& world, const Robot& robot,
                                                       double depth_m) {
  if (!world.ground()) return std::nullopt;
  for (int link = 0; link < robot.link_count(); ++link) {
    btVector3 lo, hi;
    const btMultiBodyLinkCollider& collider = robot.collider(link);
    const auto* shape = static_cast<const btCompoundShape*>(collider.getCollisionShape());
    shape->getAabb(collider.getWorldTransform(), lo, hi);
    if (shape->getNumChildShapes() > 0 && lo.z() < -depth_m) return LinkBelowGround{link, -lo.z()};
  }
  return std::nullopt;
}

}  // namespace aerowrench::sim
