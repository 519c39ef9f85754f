#include "sim/world/world.hpp"

#include <BulletCollision/BroadphaseCollision/btCollisionAlgorithm.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btAabbUtil2.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/world/bullet_conversions.hpp"
#if AEROWRENCH_BULLET_EXTENSIONS
#include "check/parameter_check.hpp"
#include "sim/bullet/contact_island_world.hpp"
#include "sim/bullet/contact_row_solver.hpp"
#endif

namespace aerowrench::sim {
namespace {

// The first link (Bullet index, −1 = base) of the rigid group of `link`: walking towards the
// base across fixed joints.
int rigid_group(const btMultiBody& mb, int link) {
  while (link >= 0 && mb.getLink(link).m_jointType == btMultibodyLink::eFixed) {
    link = mb.getParent(link);
  }
  return link;
}

// Rejects, before any narrow-phase work, pairs of colliders of one multibody that cannot touch
// in a meaningful way: all of them when self-collision is off; links rigidly joined (through
// fixed joints); and a link with its parent's rigid group (adjacent links, whose geometry
// usually overlaps at the joint). Everything else follows Bullet's group/mask rule.
struct PairFilter : public btOverlapFilterCallback {
  bool needBroadphaseCollision(btBroadphaseProxy* proxy0,
                               btBroadphaseProxy* proxy1) const override {
    const bool masks_agree =
        (proxy0->m_collisionFilterGroup & proxy1->m_collisionFilterMask) != 0 &&
        (proxy1->m_collisionFilterGroup & proxy0->m_collisionFilterMask) != 0;
    if (!masks_agree) return false;
    const auto* a = btMultiBodyLinkCollider::upcast(
        static_cast<const btCollisionObject*>(proxy0->m_clientObject));
    const auto* b = btMultiBodyLinkCollider::upcast(
        static_cast<const btCollisionObject*>(proxy1->m_clientObject));
    if (a == nullptr || b == nullptr || a->m_multiBody != b->m_multiBody) return true;
    const btMultiBody& mb = *a->m_multiBody;
    if (!mb.hasSelfCollision()) return false;
    const int group_a = rigid_group(mb, a->m_link);
    const int group_b = rigid_group(mb, b->m_link);
    if (group_a == group_b) return false;
    if (group_a >= 0 && rigid_group(mb, mb.getParent(group_a)) == group_b) return false;
    if (group_b >= 0 && rigid_group(mb, mb.getParent(group_b)) == group_a) return false;
    return true;
  }
};

// True when the broadphase box of `proxy` lies wholly on the positive side of `plane`. Bullet
// grows every box by the contact breaking threshold, so an object whose box clears the plane is
// farther from it than any contact the narrow phase would keep.
bool clears_plane(const btBroadphaseProxy& proxy, const btStaticPlaneShape& plane) {
  const btVector3& n = plane.getPlaneNormal();
  btVector3 lowest;
  for (int i = 0; i < 3; ++i) lowest[i] = n[i] >= 0.0 ? proxy.m_aabbMin[i] : proxy.m_aabbMax[i];
  return n.dot(lowest) > plane.getPlaneConstant();
}

// Empties the contact manifolds of a pair whose narrow phase is skipped: it would have dropped
// those points as beyond the breaking threshold.
void clear_contacts(btBroadphasePair& pair) {
  if (pair.m_algorithm == nullptr) return;
  btManifoldArray manifolds;
  pair.m_algorithm->getAllContactManifolds(manifolds);
  for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
}

// Skips the narrow phase of pairs that cannot be in contact, and empties their manifolds:
//  - a static plane and a box that clears it. An infinite plane overlaps every box in the
//    broadphase, so Bullet would run the narrow phase of every collider (each child of every
//    compound) against the ground at every step, even in flight: that was the largest single
//    cost of a step.
//  - two boxes that do not overlap. The broadphase keeps a pair while its fattened tree boxes
//    (grown by 5 cm and the predicted motion) overlap and removes stale pairs a tenth per step,
//    so most pairs it hands over are apart: 10 of the 13 self-collision pairs of
//    pelican_arm_pendulum in hover. The boxes compared here are the exact ones of this step,
//    each grown by the breaking threshold.
void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                   const btDispatcherInfo& info) {
  const btBroadphaseProxy& proxy0 = *pair.m_pProxy0;
  const btBroadphaseProxy& proxy1 = *pair.m_pProxy1;
  const auto* a = static_cast<const btCollisionObject*>(proxy0.m_clientObject);
  const auto* b = static_cast<const btCollisionObject*>(proxy1.m_clientObject);
  bool apart = false;
  if (a->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) {
    apart = clears_plane(proxy1, *static_cast<const btStaticPlaneShape*>(a->getCollisionShape()));
  } else if (b->getCollisionShape()->getShapeType() == STATIC_PLANE_PROXYTYPE) {
    apart = clears_plane(proxy0, *static_cast<const btStaticPlaneShape*>(b->getCollisionShape()));
  } else {
    apart = !TestAabbAgainstAabb2(proxy0.m_aabbMin, proxy0.m_aabbMax, proxy1.m_aabbMin,
                                  proxy1.m_aabbMax);
  }
  if (apart) {
    clear_contacts(pair);
    return;
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

// Bullet's default collision configuration preallocates 4096 contact manifolds and 4096
// collision algorithms per world and writes every entry of both pools at construction: about
// half of the start-up cost of a short run (batch.cpp forks one world per run). Our scenes hold
// a few dozen colliders; when a pool is full Bullet allocates from the heap instead
// (btCollisionDispatcher without CD_DISABLE_CONTACTPOOL_DYNAMIC_ALLOCATION), so a small pool
// changes the cost of a large scene slightly, never its contacts.
btDefaultCollisionConstructionInfo small_pools_construction_info() {
  constexpr int kPoolSize = 128;
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = kPoolSize;
  info.m_defaultMaxCollisionAlgorithmPoolSize = kPoolSize;
  return info;
}

}  // namespace

World::World(const WorldSettings& settings) : settings_(settings) {
  settings_.validate();
  collision_configuration_ =
      std::make_unique<btDefaultCollisionConfiguration>(small_pools_construction_info());
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_configuration_.get());
  dispatcher_->setNearCallback(&near_callback);
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  pair_filter_ = std::make_unique<PairFilter>();
  broadphase_->getOverlappingPairCache()->setOverlapFilterCallback(pair_filter_.get());
#if AEROWRENCH_BULLET_EXTENSIONS
  if (settings_.contact_solver == "project") {
    // Bullet's solver, with a multibody's contact rows set up against one M⁻¹ per step, in a
    // world whose islands join bodies in contact (src/sim/bullet/).
    solver_ = std::make_unique<ContactRowSolver>();
    dynamics_world_ = std::make_unique<ContactIslandWorld>(
        dispatcher_.get(), broadphase_.get(), solver_.get(), collision_configuration_.get());
  }
#endif
  if (!dynamics_world_) {
    // "bullet" (the only solver validate() accepts without src/sim/bullet/): stock Bullet, its
    // solver, its islands, its prediction of link transforms.
    solver_ = std::make_unique<btMultiBodyConstraintSolver>();
    dynamics_world_ = std::make_unique<btMultiBodyDynamicsWorld>(
        dispatcher_.get(), broadphase_.get(), solver_.get(), collision_configuration_.get());
  }
  dynamics_world_->setGravity(to_bullet(settings_.gravity_W));
  // Broadphase boxes of active objects only: static fixtures and the ground cannot move
  // (SceneObjects refuses to), and a sleeping object is not integrated; a robot never sleeps.
  dynamics_world_->setForceUpdateAllAabbs(false);
  btContactSolverInfo& info = dynamics_world_->getSolverInfo();
  info.m_numIterations = settings_.solver_iterations;
  // Bullet compares the largest squared velocity change of a sweep with this.
  info.m_leastSquaresResidualThreshold =
      settings_.solver_tolerance_mps * settings_.solver_tolerance_mps;
  info.m_warmstartingFactor = settings_.solver_warm_start;
  // Only ever OR into m_solverMode: the world's constructor already set flags there.
  info.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;

  if (settings_.ground_plane) {
    ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
    ground_ = std::make_unique<btCollisionObject>();
    ground_->setCollisionShape(ground_shape_.get());
    ground_->setWorldTransform(btTransform::getIdentity());
    ground_->setCollisionFlags(ground_->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    ground_->setFriction(settings_.contact_friction);
    ground_->setRestitution(settings_.contact_restitution);
    // Static, as Bullet marks a static rigid body: a sleeping object on the ground is then not
    // tested against it (the dispatcher skips pairs of two inactive objects).
    ground_->setActivationState(ISLAND_SLEEPING);
    dynamics_world_->addCollisionObject(
        ground_.get(), btBroadphaseProxy::StaticFilter,
        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  }
}

World::~World() {
  robots_.clear();  // robots remove themselves from the Bullet world first
  if (ground_) dynamics_world_->removeCollisionObject(ground_.get());
}

Robot& World::add_robot(UrdfModel model, const RobotOptions& options) {
  robots_.push_back(
      std::make_unique<Robot>(*dynamics_world_, settings_, std::move(model), options));
  return *robots_.back();
}

Robot& World::load_robot(const std::filesystem::path& urdf_path, const RobotOptions& options) {
  return add_robot(parse_urdf_file(urdf_path), options);
}

void World::step(double dt_s) {
  check::require_positive("World::step: dt_s", dt_s, "s");
  for (auto& robot : robots_) robot->apply_joint_dynamics();
  // maxSubSteps = 0: exactly one step of dt_s, no interpolation.
  dynamics_world_->stepSimulation(dt_s, 0, dt_s);
  time_s_ += dt_s;
}

}  // namespace aerowrench::sim
