#include "sim/objects/scene_objects.hpp"

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/model/collision_shapes.hpp"
#include "sim/model/model_error.hpp"
#include "sim/world/bullet_conversions.hpp"

namespace aerowrench::sim {
namespace {

std::string field(std::string_view prefix, const SceneObjectSpec& spec, std::string_view name) {
  std::ostringstream out;
  out << prefix << "." << (spec.name.empty() ? "<unnamed>" : spec.name) << "." << name;
  return out.str();
}

void require(bool ok, std::string_view prefix, const SceneObjectSpec& spec, std::string_view name,
             double value, std::string_view expected) {
  if (ok) return;
  std::ostringstream out;
  out << field(prefix, spec, name) << " = " << value << ": expected " << expected;
  throw std::invalid_argument(out.str());
}

bool finite_pose(const Eigen::Isometry3d& X) {
  return X.matrix().allFinite() &&
         (X.linear().transpose() * X.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-9;
}

// Smallest half extent of the shape [m], for continuous collision detection.
double smallest_half_extent(const Geometry& g, const btCollisionShape& shape) {
  switch (g.type) {
    case GeometryType::box:
      return 0.5 * g.box_size_m.minCoeff();
    case GeometryType::cylinder:
      return std::min(g.radius_m, 0.5 * g.length_m);
    case GeometryType::sphere:
      return g.radius_m;
    case GeometryType::mesh:
      break;
  }
  btVector3 lo, hi;
  shape.getAabb(btTransform::getIdentity(), lo, hi);
  const btVector3 extent = hi - lo;
  return 0.5 * extent[extent.minAxis()];
}

}  // namespace

void SceneObjectSpec::validate(std::string_view prefix) const {
  if (name.empty()) {
    throw std::invalid_argument(std::string(prefix) + ".name: empty: expected a name");
  }
  const Geometry& g = geometry;
  switch (g.type) {
    case GeometryType::box:
      for (int i = 0; i < 3; ++i) {
        require(g.box_size_m[i] > 0.0 && std::isfinite(g.box_size_m[i]), prefix, *this,
                "size[" + std::to_string(i) + "]", g.box_size_m[i], "a finite value > 0 [m]");
      }
      break;
    case GeometryType::cylinder:
      require(g.length_m > 0.0 && std::isfinite(g.length_m), prefix, *this, "length", g.length_m,
              "a finite value > 0 [m]");
      [[fallthrough]];
    case GeometryType::sphere:
      require(g.radius_m > 0.0 && std::isfinite(g.radius_m), prefix, *this, "radius", g.radius_m,
              "a finite value > 0 [m]");
      break;
    case GeometryType::mesh:
      if (g.mesh_path.empty()) {
        throw std::invalid_argument(field(prefix, *this, "mesh") + ": empty: expected a file");
      }
      for (int i = 0; i < 3; ++i) {
        require(g.mesh_scale[i] > 0.0 && std::isfinite(g.mesh_scale[i]), prefix, *this,
                "scale[" + std::to_string(i) + "]", g.mesh_scale[i], "a finite value > 0");
      }
      break;
  }
  require(mass_kg >= 0.0 && std::isfinite(mass_kg), prefix, *this, "mass_kg", mass_kg,
          "a finite value >= 0 [kg] (0: static fixture)");
  require(density_kg_m3 >= 0.0 && std::isfinite(density_kg_m3), prefix, *this, "density_kg_m3",
          density_kg_m3, "a finite value >= 0 [kg/m^3] (0: mass_kg gives the mass)");
  require(!(mass_kg > 0.0 && density_kg_m3 > 0.0), prefix, *this, "density_kg_m3", density_kg_m3,
          "0 when mass_kg is given (give the mass or the density, not both)");
  if (!finite_pose(X_WO)) {
    throw std::invalid_argument(field(prefix, *this, "pose") +
                                ": not finite or not a rotation: expected a rigid transform");
  }
  require(v_WO_mps.allFinite(), prefix, *this, "velocity", v_WO_mps.norm(), "finite values");
  require(w_WO_radps.allFinite(), prefix, *this, "angular_velocity", w_WO_radps.norm(),
          "finite values");
  require(std::isfinite(friction), prefix, *this, "friction", friction,
          "a finite value >= 0 (< 0: the world's contact_friction)");
  require(rolling_friction >= 0.0 && std::isfinite(rolling_friction), prefix, *this,
          "rolling_friction", rolling_friction, "a finite value >= 0 [m]");
  require(spinning_friction >= 0.0 && std::isfinite(spinning_friction), prefix, *this,
          "spinning_friction", spinning_friction, "a finite value >= 0 [m]");
  require(restitution <= 1.0 && std::isfinite(restitution), prefix, *this, "restitution",
          restitution, "a value in [0, 1] (< 0: the world's contact_restitution)");
}

SceneObjectSpec table_spec(std::string name, const Eigen::Vector3d& size_m,
                           const Eigen::Vector3d& top_center_W) {
  SceneObjectSpec spec;
  spec.name = std::move(name);
  spec.geometry.type = GeometryType::box;
  spec.geometry.box_size_m = size_m;
  spec.mass_kg = 0.0;
  spec.X_WO.translation() = top_center_W - Eigen::Vector3d(0.0, 0.0, 0.5 * size_m.z());
  return spec;
}

SceneObjects::SceneObjects(World& world) : world_(world) {}

SceneObjects::~SceneObjects() {
  for (Object& o : objects_) world_.bullet_world().removeRigidBody(o.body.get());
}

int SceneObjects::add(const SceneObjectSpec& spec) {
  spec.validate();
  if (find(spec.name) >= 0) {
    throw std::invalid_argument("object." + spec.name + ": the name is used twice");
  }
  const WorldSettings& settings = world_.settings();
  const bool fixture = !spec.is_free();
  Object o;
  o.spec = spec;
  try {
    o.geometry_shape = make_collision_shape(spec.geometry, fixture, settings.collision_margin_m);
    if (!fixture) o.mass = object_mass_properties(spec.geometry, spec.mass_kg, spec.density_kg_m3);
  } catch (const ModelError& e) {
    throw ModelError(field("object", spec, "mesh") + ": " + e.what());
  }
  o.shape = o.geometry_shape;
  o.offset = !fixture && spec.geometry.type == GeometryType::mesh;
  if (o.offset) {
    o.X_OC = o.mass.X_OC();
    auto compound = std::make_shared<btCompoundShape>(false, 1);
    compound->addChildShape(to_bullet(Eigen::Isometry3d(o.X_OC.inverse())), o.shape.get());
    o.shape = std::move(compound);
  }
  const btVector3 inertia = to_bullet(o.mass.inertia_C_kgm2);
  btRigidBody::btRigidBodyConstructionInfo info(o.mass.mass_kg, nullptr, o.shape.get(), inertia);
  info.m_startWorldTransform = to_bullet(Eigen::Isometry3d(spec.X_WO * o.X_OC));
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  info.m_friction = spec.friction >= 0.0 ? spec.friction : settings.contact_friction;
  info.m_rollingFriction = spec.rolling_friction;
  info.m_spinningFriction = spec.spinning_friction;
  info.m_restitution = spec.restitution >= 0.0 ? spec.restitution : settings.contact_restitution;
  info.m_linearSleepingThreshold = settings.sleep_speed_mps;
  info.m_angularSleepingThreshold = settings.sleep_angular_speed_radps;
  o.body = std::make_unique<btRigidBody>(info);
  // No DISABLE_DEACTIVATION: a fixture keeps the ISLAND_SLEEPING state addRigidBody gives it,
  // so that a sleeping object on it is not tested against it, and a free object sleeps by the
  // thresholds (a zero threshold is never undercut).
  if (fixture) {
    o.body->setCollisionFlags(o.body->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    world_.bullet_world().addRigidBody(
        o.body.get(), btBroadphaseProxy::StaticFilter,
        btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  } else {
    if (settings.friction_anchors) {
      o.body->setCollisionFlags(o.body->getCollisionFlags() |
                                btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    }
    const Eigen::Vector3d p_OC_W = spec.X_WO.linear() * o.X_OC.translation();
    o.body->setLinearVelocity(
        to_bullet(Eigen::Vector3d(spec.v_WO_mps + spec.w_WO_radps.cross(p_OC_W))));
    o.body->setAngularVelocity(to_bullet(spec.w_WO_radps));
    if (spec.continuous_collision) {
      const double r = smallest_half_extent(spec.geometry, *o.geometry_shape);
      o.body->setCcdMotionThreshold(r);
      o.body->setCcdSweptSphereRadius(0.5 * r);
    }
    world_.bullet_world().addRigidBody(o.body.get(), btBroadphaseProxy::DefaultFilter,
                                       btBroadphaseProxy::AllFilter);
  }
  objects_.push_back(std::move(o));
  return size() - 1;
}

int SceneObjects::find(std::string_view name) const {
  for (int i = 0; i < size(); ++i) {
    if (objects_[static_cast<std::size_t>(i)].spec.name == name) return i;
  }
  return -1;
}

int SceneObjects::index(std::string_view name) const {
  const int i = find(name);
  if (i >= 0) return i;
  std::string known;
  for (const Object& o : objects_) known += (known.empty() ? "" : ", ") + o.spec.name;
  throw std::invalid_argument("object '" + std::string(name) + "' is not in the scene (objects: " +
                              (known.empty() ? "none" : known) + ")");
}

const SceneObjects::Object& SceneObjects::object(int i) const {
  if (i < 0 || i >= size()) {
    throw std::out_of_range("SceneObjects: object index " + std::to_string(i) + " outside [0, " +
                            std::to_string(size()) + ")");
  }
  return objects_[static_cast<std::size_t>(i)];
}

SceneObjects::Object& SceneObjects::object(int i) {
  return const_cast<Object&>(static_cast<const SceneObjects&>(*this).object(i));
}

Eigen::Isometry3d SceneObjects::pose_W(int i) const {
  const Object& o = object(i);
  const Eigen::Isometry3d X_WC = to_eigen(o.body->getWorldTransform());
  return o.offset ? Eigen::Isometry3d(X_WC * o.X_OC.inverse()) : X_WC;
}

Eigen::Vector3d SceneObjects::center_of_mass_W(int i) const {
  return to_eigen(object(i).body->getWorldTransform().getOrigin());
}

bool SceneObjects::is_asleep(int i) const {
  return object(i).body->getActivationState() == ISLAND_SLEEPING && !is_static(i);
}

Eigen::Vector3d SceneObjects::linear_velocity_W(int i) const {
  const Object& o = object(i);
  const Eigen::Vector3d v_WC = to_eigen(o.body->getLinearVelocity());
  if (!o.offset) return v_WC;
  const Eigen::Vector3d p_CO_W = pose_W(i).linear() * -o.X_OC.translation();
  return v_WC + to_eigen(o.body->getAngularVelocity()).cross(p_CO_W);
}

Eigen::Vector3d SceneObjects::angular_velocity_W(int i) const {
  return to_eigen(object(i).body->getAngularVelocity());
}

Eigen::Matrix3d SceneObjects::inertia_O(int i) const { return object(i).mass.inertia_O_kgm2(); }

BodyLoad SceneObjects::contact_load_W(int i, double dt_s) const {
  return contact_load_on_object(world_, *object(i).body, dt_s);
}

BodyMotion SceneObjects::motion_W(int i) const {
  const btRigidBody& b = *object(i).body;
  BodyMotion m;
  m.mass_kg = mass_kg(i);
  m.c_W_m = to_eigen(b.getCenterOfMassPosition());
  m.v_W_mps = to_eigen(b.getLinearVelocity());
  const Eigen::Matrix3d R_WC = to_eigen(b.getWorldTransform().getBasis());
  const btVector3 inverse_principal = b.getInvInertiaDiagLocal();
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (inverse_principal[k] > 0.0) principal[k] = 1.0 / inverse_principal[k];
  }
  m.h_W_Nms = R_WC * principal.cwiseProduct(R_WC.transpose() * to_eigen(b.getAngularVelocity()));
  return m;
}

void SceneObjects::set_pose_W(int i, const Eigen::Isometry3d& X_WO) {
  if (is_static(i)) {
    throw std::invalid_argument("object '" + spec(i).name + "' is a static fixture: cannot move");
  }
  if (!finite_pose(X_WO)) {
    throw std::invalid_argument("object '" + spec(i).name + "': pose not a rigid transform");
  }
  btRigidBody& b = body(i);
  b.setWorldTransform(to_bullet(Eigen::Isometry3d(X_WO * object(i).X_OC)));
  b.setInterpolationWorldTransform(b.getWorldTransform());
  b.activate();  // a sleeping object is neither integrated nor solved
}

void SceneObjects::set_velocity_W(int i, const Eigen::Vector3d& v_WO, const Eigen::Vector3d& w_WO) {
  if (is_static(i)) {
    throw std::invalid_argument("object '" + spec(i).name + "' is a static fixture: cannot move");
  }
  const Eigen::Vector3d p_OC_W = pose_W(i).linear() * object(i).X_OC.translation();
  body(i).setLinearVelocity(to_bullet(Eigen::Vector3d(v_WO + w_WO.cross(p_OC_W))));
  body(i).setAngularVelocity(to_bullet(w_WO));
  body(i).activate();
}

int SceneObjects::find_body(const void* collision_object) const {
  for (int i = 0; i < size(); ++i) {
    if (objects_[static_cast<std::size_t>(i)].body.get() == collision_object) return i;
  }
  return -1;
}

}  // namespace aerowrench::sim
