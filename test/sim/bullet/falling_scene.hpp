#pragma once
// A scene for comparing Bullet worlds and solvers step by step: a floating two-link multibody
// that falls onto a static slab, and a damped rigid box that falls onto the multibody; contacts
// of the multibody with the slab and with the box. WorldT: a btMultiBodyDynamicsWorld; SolverT:
// a btMultiBodyConstraintSolver.

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <initializer_list>
#include <memory>
#include <vector>

namespace aerowrench::sim::test {

constexpr double kDt = 1e-3;  // [s]

template <class WorldT, class SolverT = btMultiBodyConstraintSolver>
struct FallingScene {
  FallingScene() : dispatcher(&configuration) {
    world = std::make_unique<WorldT>(&dispatcher, &broadphase, &solver, &configuration);
    world->setGravity(btVector3(0, 0, -9.81));

    // A 0.4 × 0.4 × 0.1 m static slab, top at z = 0.
    slab = std::make_unique<btRigidBody>(0.0, nullptr, &slab_shape);
    slab->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.05)));
    world->addRigidBody(slab.get());

    // A 1 kg base with two 0.1 kg links on revolute joints about y, tilted so that it lands on
    // one corner and folds; base at z = 0.3 m.
    multibody = std::make_unique<btMultiBody>(2, 1.0, btVector3(0.01, 0.01, 0.01), false, false);
    multibody->setBasePos(btVector3(0.02, 0.0, 0.3));
    multibody->setWorldToBaseRot(btQuaternion(btVector3(1, 1, 0).normalized(), 0.3));
    for (int i = 0; i < 2; ++i) {
      multibody->setupRevolute(i, 0.1, btVector3(1e-4, 1e-4, 1e-4), i - 1,
                               btQuaternion::getIdentity(), btVector3(0, 1, 0),
                               btVector3(0.05, 0, 0), btVector3(0.05, 0, 0), true);
    }
    multibody->setJointPos(0, 0.4);
    multibody->setJointPos(1, -0.6);
    multibody->finalizeMultiDof();
    world->addMultiBody(multibody.get());
    for (int link = -1; link < 2; ++link) {
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), link);
      collider->setCollisionShape(link < 0 ? &base_shape : &link_shape);
      world->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter,
                                btBroadphaseProxy::AllFilter);
      if (link < 0) {
        multibody->setBaseCollider(collider.get());
      } else {
        multibody->getLink(link).m_collider = collider.get();
      }
      colliders.push_back(std::move(collider));
    }
    btAlignedObjectArray<btQuaternion> world_to_local;
    btAlignedObjectArray<btVector3> local_origin;
    multibody->forwardKinematics(world_to_local, local_origin);
    multibody->updateCollisionObjectWorldTransforms(world_to_local, local_origin);

    // A damped 0.2 kg box 0.2 m above the base.
    btVector3 inertia;
    box_shape.calculateLocalInertia(0.2, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(0.2, nullptr, &box_shape, inertia);
    info.m_startWorldTransform.setOrigin(btVector3(0.0, 0.01, 0.5));
    info.m_linearDamping = 0.3;
    info.m_angularDamping = 0.2;
    box = std::make_unique<btRigidBody>(info);
    box->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(box.get());
  }

  ~FallingScene() {
    world->removeRigidBody(box.get());
    for (auto& collider : colliders) world->removeCollisionObject(collider.get());
    world->removeMultiBody(multibody.get());
    world->removeRigidBody(slab.get());
  }

  // Every position and velocity coordinate of the scene.
  std::vector<double> state() const {
    std::vector<double> x;
    auto add = [&x](std::initializer_list<double> values) {
      for (double value : values) x.push_back(value);
    };
    const btVector3 p = multibody->getBasePos();
    const btQuaternion q = multibody->getWorldToBaseRot();
    add({p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
    for (int i = 0; i < 2; ++i) x.push_back(multibody->getJointPos(i));
    for (int i = 0; i < multibody->getNumDofs() + 6; ++i) {
      x.push_back(multibody->getVelocityVector()[i]);
    }
    const btTransform& X = box->getWorldTransform();
    const btQuaternion q_box = X.getRotation();
    const btVector3 v = box->getLinearVelocity();
    const btVector3 w = box->getAngularVelocity();
    add({X.getOrigin().x(), X.getOrigin().y(), X.getOrigin().z(), q_box.x(), q_box.y(), q_box.z(),
         q_box.w(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
    return x;
  }

  int contact_points() const {
    int n = 0;
    for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
      n += dispatcher.getManifoldByIndexInternal(i)->getNumContacts();
    }
    return n;
  }

  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  SolverT solver;
  std::unique_ptr<WorldT> world;
  btBoxShape slab_shape{btVector3(0.2, 0.2, 0.05)};
  btBoxShape base_shape{btVector3(0.05, 0.05, 0.02)};
  btBoxShape link_shape{btVector3(0.05, 0.01, 0.01)};
  btBoxShape box_shape{btVector3(0.03, 0.03, 0.03)};
  std::unique_ptr<btRigidBody> slab;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<btRigidBody> box;
};

}  // namespace aerowrench::sim::test
