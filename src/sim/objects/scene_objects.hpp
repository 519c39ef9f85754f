#pragma once
// Objects in the scene besides the robots: static fixtures (a table: a box of given size and
// pose) and free rigid objects (box, cylinder, sphere, convex mesh) with mass, friction and an
// initial pose and velocity, added to a World's Bullet world, with their pose and velocity
// observable.
//
// Frames. An object's frame O is its geometry frame as in URDF: the centre of a box or sphere,
// the centre of a cylinder along its z axis, the mesh's own frame. Mass properties are those of
// the solid of uniform density (sim/objects/object_mass_properties.hpp): for a box, cylinder or
// sphere the centre of mass is at O and the principal axes are O's; a mesh's (the solid of its
// convex hull) follow from the mesh, so its origin need not be its centroid. Bullet's body frame
// is the principal frame C: for a mesh the hull sits in a btCompoundShape at X_CO, and poses and
// velocities here are converted to O's.
//
// Why btRigidBody and not a 0-link btMultiBody: a free rigid body needs no generalized
// coordinates; Bullet integrates a btRigidBody directly and its contacts with multibody links
// are solved by the same btMultiBodyConstraintSolver (mixed rigid/multibody rows), and it is the
// body that btMultiBodyFixedConstraint attaches to a link (grasp_monitor.hpp). It is also a
// little cheaper. bench/scene_objects_bench.cpp (pelican_arm on a fixed base, arm servos,
// 50 solver iterations, dt = 1 ms; median CPU time per step of 5 repetitions on the 2-core VM,
// 2026-12-23): no object 3.3 µs; a 0.2 kg box resting on a table 11.5 µs as btRigidBody,
// 11.3 µs as 0-link btMultiBody; the box held by the two fingers' domes 14.2 µs vs 14.9 µs.
// Contacts dominate: held with 10 solver iterations 8.7 µs (still held); attached (fixed
// constraint, fingers open) 12.4 µs.
//
// Settings, against Bullet's defaults: damping 0 (Bullet 0), sleeping below
// WorldSettings::sleep_speed_mps and sleep_angular_speed_radps for 2 s (Bullet 0.8 m/s and
// 1 rad/s; a finger or another moving body touching a sleeping object wakes it in the step of
// contact, sim/bullet/contact_island_world.hpp), friction anchors (WorldSettings::friction_anchors;
// Bullet off: static friction creeps), friction from the spec (Bullet 0.5; default WorldSettings::
// contact_friction, combined by product with the other side), rolling and spinning friction 0
// unless given, restitution 0 unless given, collision margin WorldSettings::collision_margin_m
// (Bullet 0.04 m), continuous collision detection optional (for small fast objects: motion
// threshold and swept-sphere radius half the smallest extent).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/model/body_motion.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/objects/object_mass_properties.hpp"
#include "sim/world/contact_loads.hpp"
#include "sim/world/world.hpp"

class btRigidBody;
class btCollisionShape;

namespace aerowrench::sim {

struct SceneObjectSpec {
  std::string name;   // unique in the scene, non-empty
  Geometry geometry;  // box, cylinder, sphere or mesh (URDF conventions: sim/model/urdf_model.hpp)
  // > 0: a free object [kg]; 0 (and no density): a static fixture (never moves; velocity ignored).
  double mass_kg = 0.0;
  // > 0 (with mass_kg 0): a free object of mass density · volume [kg/m³].
  double density_kg_m3 = 0.0;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // initial pose of O in W
  Eigen::Vector3d v_WO_mps = Eigen::Vector3d::Zero();      // initial velocity of O [m/s]
  Eigen::Vector3d w_WO_radps = Eigen::Vector3d::Zero();    // initial angular velocity [rad/s]
  double friction = -1.0;          // Coulomb coefficient, >= 0; < 0: contact_friction
  double rolling_friction = 0.0;   // Bullet rolling friction [m], >= 0
  double spinning_friction = 0.0;  // Bullet spinning friction [m], >= 0
  double restitution = -1.0;       // in [0, 1]; < 0: contact_restitution
  bool continuous_collision = false;

  bool is_free() const { return mass_kg > 0.0 || density_kg_m3 > 0.0; }

  // Throws std::invalid_argument naming `prefix`.name.field, its value and the allowed range.
  void validate(std::string_view prefix = "object") const;
};

// A table: a static box of full extents size_m [m] whose top face centre is at top_center_W.
SceneObjectSpec table_spec(std::string name, const Eigen::Vector3d& size_m,
                           const Eigen::Vector3d& top_center_W);

class SceneObjects {
 public:
  explicit SceneObjects(World& world);
  ~SceneObjects();  // removes every object from the Bullet world
  SceneObjects(const SceneObjects&) = delete;
  SceneObjects& operator=(const SceneObjects&) = delete;

  // Validates the spec, builds the shape (meshes through MeshCache) and adds it; returns its
  // index. Throws std::invalid_argument (bad spec, duplicate name) or ModelError (mesh).
  int add(const SceneObjectSpec& spec);

  int size() const { return static_cast<int>(objects_.size()); }
  // Index of the named object, or -1.
  int find(std::string_view name) const;
  // Same, but throws std::invalid_argument listing the objects there are.
  int index(std::string_view name) const;
  const SceneObjectSpec& spec(int i) const { return object(i).spec; }
  bool is_static(int i) const { return object(i).mass.mass_kg == 0.0; }
  // A free object at rest that Bullet has stopped solving (WorldSettings::sleep_speed_mps).
  bool is_asleep(int i) const;
  double mass_kg(int i) const { return object(i).mass.mass_kg; }
  // Volume, mass, centre of mass and principal inertia in O (all zero for a fixture).
  const ObjectMassProperties& mass_properties(int i) const { return object(i).mass; }

  Eigen::Isometry3d pose_W(int i) const;            // X_WO
  Eigen::Vector3d center_of_mass_W(int i) const;    // C in W [m]
  Eigen::Vector3d linear_velocity_W(int i) const;   // of O [m/s]
  Eigen::Vector3d angular_velocity_W(int i) const;  // [rad/s]
  Eigen::Matrix3d inertia_O(int i) const;           // about O, in O [kg m²]
  BodyMotion motion_W(int i) const;                 // about C (a fixture: zero mass)
  // The contact loads on object i in the step of dt_s [s] just taken (world/contact_loads.hpp).
  BodyLoad contact_load_W(int i, double dt_s) const;
  // Both wake a sleeping object. Free objects only.
  void set_pose_W(int i, const Eigen::Isometry3d& X_WO);  // teleport
  void set_velocity_W(int i, const Eigen::Vector3d& v_WO, const Eigen::Vector3d& w_WO);

  // Bullet access (contact queries, attachment constraints): its frame is C (see Frames).
  btRigidBody& body(int i) { return *object(i).body; }
  const btRigidBody& body(int i) const { return *object(i).body; }
  // The object whose body is `collision_object`, or -1.
  int find_body(const void* collision_object) const;

 private:
  struct Object {
    SceneObjectSpec spec;
    ObjectMassProperties mass;  // zero mass for a fixture
    bool offset = false;        // C is not O: shape is a compound
    Eigen::Isometry3d X_OC = Eigen::Isometry3d::Identity();
    std::shared_ptr<btCollisionShape> geometry_shape;  // in O
    std::shared_ptr<btCollisionShape> shape;           // in C: geometry_shape or a compound
    std::unique_ptr<btRigidBody> body;
  };
  const Object& object(int i) const;
  Object& object(int i);

  World& world_;
  std::vector<Object> objects_;
};

}  // namespace aerowrench::sim
