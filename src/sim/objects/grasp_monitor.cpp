#include "sim/objects/grasp_monitor.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <cmath>
#include <stdexcept>

#include "check/parameter_check.hpp"
#include "sim/world/bullet_conversions.hpp"

namespace aerowrench::sim {

void GraspMonitorParams::validate(std::string_view prefix) const {
  if (finger_links.empty()) {
    throw std::invalid_argument(std::string(prefix) + ".finger_links: empty: expected >= 1 link");
  }
  check::require_non_negative(check::field(prefix, "contact_distance_m"), contact_distance_m, "m");
  check::require_positive(check::field(prefix, "grasp_force_N"), grasp_force_N, "N");
  check::require_positive(check::field(prefix, "slip_speed_mps"), slip_speed_mps, "m/s");
  check::require_positive(check::field(prefix, "fall_speed_mps"), fall_speed_mps, "m/s");
  check::require_positive(check::field(prefix, "attachment_max_force_N"), attachment_max_force_N,
                          "N");
}

GraspMonitor::GraspMonitor(World& world, Robot& robot, SceneObjects& objects, int object,
                           const GraspMonitorParams& params)
    : world_(world), robot_(robot), objects_(objects), object_(object), params_(params) {
  params_.validate();
  if (objects_.is_static(object_)) {
    throw std::invalid_argument("grasp: object '" + objects_.spec(object_).name +
                                "' is a static fixture: expected a free object");
  }
  for (const std::string& name : params_.finger_links) fingers_.push_back(robot_.link_index(name));
  tool_ = robot_.link_index(params_.tool_link);
  status_.finger_force_N.assign(fingers_.size(), 0.0);
  status_.finger_points.assign(fingers_.size(), 0);
}

GraspMonitor::~GraspMonitor() { release(); }

const GraspStatus& GraspMonitor::update(double dt_s) {
  check::require_positive("GraspMonitor::update: dt_s", dt_s, "s");
  std::fill(status_.finger_force_N.begin(), status_.finger_force_N.end(), 0.0);
  std::fill(status_.finger_points.begin(), status_.finger_points.end(), 0);
  const btCollisionObject* body = &objects_.body(object_);
  btDispatcher* dispatcher = world_.bullet_world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* other = nullptr;
    if (manifold->getBody0() == body) other = manifold->getBody1();
    if (manifold->getBody1() == body) other = manifold->getBody0();
    if (other == nullptr) continue;
    const auto* collider = btMultiBodyLinkCollider::upcast(other);
    if (collider == nullptr || collider->m_multiBody != &robot_.multibody()) continue;
    const bool collider_is_body0 = manifold->getBody0() == other;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      if (point.getDistance() > params_.contact_distance_m) continue;
      // The URDF link of the touching shape (links merged into one body share its collider).
      const int link = robot_.link_of_collider_child(
          collider->m_link, collider_is_body0 ? point.m_index0 : point.m_index1);
      for (std::size_t f = 0; f < fingers_.size(); ++f) {
        if (fingers_[f] != link) continue;
        status_.finger_force_N[f] += point.getAppliedImpulse() / dt_s;
        ++status_.finger_points[f];
      }
    }
  }
  status_.any_contact = false;
  status_.grasped = true;
  for (std::size_t f = 0; f < fingers_.size(); ++f) {
    status_.any_contact = status_.any_contact || status_.finger_points[f] > 0;
    status_.grasped = status_.grasped && status_.finger_points[f] > 0 &&
                      status_.finger_force_N[f] >= params_.grasp_force_N;
  }
  const Eigen::Isometry3d X_WT = robot_.link_pose_W(tool_);
  const Eigen::Vector3d p_WO = objects_.pose_W(object_).translation();
  const LinkVelocity tool_velocity = robot_.link_velocity_W(tool_);
  const Eigen::Vector3d v_gripper =
      tool_velocity.v_W_mps + tool_velocity.w_W_radps.cross(p_WO - X_WT.translation());
  const Eigen::Vector3d v_object = objects_.linear_velocity_W(object_);
  status_.relative_speed_mps = (v_object - v_gripper).norm();
  status_.p_object_T_m = X_WT.inverse() * p_WO;
  status_.attached = attached();
  status_.slipping = status_.any_contact && status_.relative_speed_mps > params_.slip_speed_mps;
  status_.dropped =
      !status_.any_contact && !status_.attached &&
      v_object.dot(-world_.settings().gravity_W.normalized()) < -params_.fall_speed_mps;
  return status_;
}

bool GraspMonitor::attach(double dt_s) {
  if (constraint_) return true;
  if (!status_.grasped) return false;
  btMultiBody& mb = robot_.multibody();
  const int link = robot_.bullet_link_index(tool_);
  btRigidBody& body = objects_.body(object_);
  // Pivot at the object's centre; frames as they are now (pivots in the COM frames).
  const btTransform X_WA = robot_.collider(tool_).getWorldTransform();
  const btTransform& X_WB = body.getWorldTransform();
  const btVector3 pivot_in_A = X_WA.inverse() * X_WB.getOrigin();
  const btMatrix3x3 frame_in_A = X_WA.getBasis().transpose() * X_WB.getBasis();
  constraint_ = std::make_unique<btMultiBodyFixedConstraint>(
      &mb, link, &body, pivot_in_A, btVector3(0, 0, 0), frame_in_A, btMatrix3x3::getIdentity());
  constraint_->setMaxAppliedImpulse(params_.attachment_max_force_N * dt_s);
  world_.bullet_world().addMultiBodyConstraint(constraint_.get());
  status_.attached = true;
  return true;
}

void GraspMonitor::release() {
  if (!constraint_) return;
  world_.bullet_world().removeMultiBodyConstraint(constraint_.get());
  constraint_.reset();
  status_.attached = false;
}

}  // namespace aerowrench::sim
