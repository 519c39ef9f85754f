#pragma once
// A robot built from a UrdfModel as one Bullet btMultiBody, and its handle.
//
// Frames. Everything public is in the world frame W (z up) and uses the URDF link frames — not
// Bullet's link frames, which sit at each body's centre of mass along its principal axes
// (URDF link frame = COM frame · X_LC⁻¹). Indices are those of the UrdfModel: link 0 is the root
// ("base"), joint j moves link j + 1.
//
// Merged fixed links (RobotOptions::merge_fixed_links, on by default). A link attached to its
// parent by a fixed joint (rotors, mounts, tool frames) is not a Bullet link of its own: its mass
// and inertia (parallel axis, rotated frames) and its collision shapes (children of the parent's
// btCompoundShape, at the fixed offset) are folded into the nearest ancestor whose joint moves
// (or the root). Every URDF link stays addressable: it is a frame on a Bullet body,
// (bullet_link_index(link), com_frame_in_link(link)), and all poses, velocities and loads go
// through that pair. Why: Bullet's cost per step grows with the number of links (articulated-body
// passes, collider transforms, broadphase proxies); a rigid chain of links is one rigid body, so
// merging changes nothing physical. The four rotors and the arm mount of pelican_arm_pendulum are
// 5 of its 13 Bullet links otherwise (bench/sim_step_bench.cpp has the numbers).
// Massless links (urdf_model.hpp) on fixed joints add nothing to their body; without merging they
// are Bullet links of mass 0 on fixed joints. A massless link on a moving joint is a Bullet link
// of mass 0, moved through the mass below it (the parser has refused those Bullet would lock).
// Joint positions/velocities: [rad], [rad/s] for revolute and continuous joints, [m], [m/s] for
// prismatic ones; fixed joints always report 0 and ignore what is set. Vectors of joint values
// have one entry per joint (UrdfModel::joints order), fixed joints included.
//
// Loads (apply_*) are accumulated and cleared by Bullet after every World::step().
// Setting state (set_*) updates the Bullet kinematics and collider transforms at once.
//
// Joint <dynamics damping friction> (which Bullet ignores) are applied by World::step() as joint
// torques computed from the velocities at the start of the step:
//   τ = −d·q̇ − f·tanh(q̇/ε),  ε = RobotOptions::friction_smoothing_velocity.
// This is explicit: it is stable while d·dt < 2·I_eff and f·dt/ε < 2·I_eff (I_eff the joint's
// effective inertia); choose ε accordingly for light links with large friction.
//
// Position limits of revolute and prismatic joints (lower < upper) are enforced by
// btMultiBodyJointLimitConstraint; continuous joints have none. Effort and velocity limits are
// kept in model() for actuator models; they are not enforced here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string_view>
#include <vector>

#include "sim/model/body_motion.hpp"
#include "sim/model/urdf_model.hpp"
#include "sim/world/world_settings.hpp"

class btMultiBody;
class btMultiBodyDynamicsWorld;
class btMultiBodyLinkCollider;
class btMultiBodyConstraint;
class btCollisionShape;
class btCompoundShape;

namespace aerowrench::sim {

// Velocity of a URDF link frame in the world frame W.
struct LinkVelocity {
  Eigen::Vector3d v_W_mps;    // of the link frame origin [m/s]
  Eigen::Vector3d w_W_radps;  // [rad/s]
};

struct RobotOptions {
  // false: a free-flying base (a vehicle). true: the root link is welded to the world at X_WB
  // (a static fixture such as a table; its meshes become static triangle meshes).
  bool fixed_base = false;
  // Initial pose of the root link frame in the world.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  // Collisions between this robot's own links. Pairs that cannot touch are never tested:
  // parent–child links, links rigidly joined through fixed joints, links without geometry.
  bool self_collision = true;
  // Enforce revolute/prismatic position limits with constraints.
  bool enforce_joint_limits = true;
  // Fold links on fixed joints into their parent's Bullet body (see the top of this file).
  // false: one Bullet link per URDF link (the fixed ones joined by Bullet fixed joints).
  bool merge_fixed_links = true;
  // Dynamic AABB trees in the colliders' compound shapes, so that a pair of colliders tests only
  // the children whose boxes overlap (a quarter of a pelican_arm_pendulum step is saved with
  // self-collision on). false: every child against the other collider; for benchmarks only,
  // the contacts are the same.
  bool compound_aabb_trees = true;
  // ε in the smoothed Coulomb friction −f·tanh(q̇/ε) [rad/s or m/s], > 0.
  double friction_smoothing_velocity = 1e-2;

  // Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

// Kinematic state of a robot in the world frame.
struct RobotState {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // root link frame pose
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();  // velocity of the root link frame origin [m/s]
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();  // angular velocity of the root link [rad/s]
  Eigen::VectorXd q;   // joint positions, one per joint (fixed joints: 0)
  Eigen::VectorXd qd;  // joint velocities, one per joint (fixed joints: 0)
};

class Robot {
 public:
  // Builds the btMultiBody, its colliders and limit constraints and adds them to `world`.
  // Normally called through World::add_robot(). Throws ModelError (e.g. an unreadable mesh, a
  // floating base whose root link and the links fixed to it have no mass) or
  // std::invalid_argument (bad options).
  Robot(btMultiBodyDynamicsWorld& world, const WorldSettings& settings, UrdfModel model,
        const RobotOptions& options);
  ~Robot();  // removes everything from the world
  Robot(const Robot&) = delete;
  Robot& operator=(const Robot&) = delete;

  const UrdfModel& model() const { return model_; }
  const RobotOptions& options() const { return options_; }
  int link_count() const { return model_.link_count(); }
  int joint_count() const { return model_.joint_count(); }
  // Throw ModelError naming the robot's file and the missing name.
  int link_index(std::string_view link_name) const { return model_.link_index(link_name); }
  int joint_index(std::string_view joint_name) const { return model_.joint_index(joint_name); }

  // ---- State -----------------------------------------------------------------------------
  RobotState state() const;
  void set_state(const RobotState& state);  // q, qd must have joint_count() entries

  Eigen::Isometry3d base_pose_W() const;            // X_WB
  Eigen::Vector3d base_linear_velocity_W() const;   // of the root link frame origin [m/s]
  Eigen::Vector3d base_angular_velocity_W() const;  // [rad/s]
  // The three above at once, from one evaluation of Bullet's base transform (each of them builds
  // it from the base quaternion).
  struct BaseMotionW {
    Eigen::Isometry3d X_WB;
    Eigen::Vector3d v_W_mps;  // of the root link frame origin
    Eigen::Vector3d omega_W_radps;
  };
  BaseMotionW base_motion_W() const;
  void set_base_pose_W(const Eigen::Isometry3d& X_WB);
  void set_base_velocity_W(const Eigen::Vector3d& v_WB, const Eigen::Vector3d& w_WB);

  Eigen::Isometry3d link_pose_W(int link) const;  // X_WL of the URDF link frame
  Eigen::Isometry3d link_pose_W(std::string_view link_name) const;
  std::vector<Eigen::Isometry3d> link_poses_W() const;      // all links, one pass
  Eigen::Vector3d link_linear_velocity_W(int link) const;   // of the link frame origin [m/s]
  Eigen::Vector3d link_angular_velocity_W(int link) const;  // [rad/s]
  LinkVelocity link_velocity_W(int link) const;             // both from one pass over the tree

  double joint_position(int joint) const;
  double joint_position(std::string_view joint_name) const;
  double joint_velocity(int joint) const;
  double joint_velocity(std::string_view joint_name) const;
  Eigen::VectorXd joint_positions() const;
  Eigen::VectorXd joint_velocities() const;
  void set_joint_position(int joint, double q);
  void set_joint_velocity(int joint, double qd);
  void set_joint_positions(const Eigen::VectorXd& q);
  void set_joint_velocities(const Eigen::VectorXd& qd);

  // ---- Loads (world frame; cleared after every step) --------------------------------------
  // Force f_W [N] acting at the world point p_W [m] on `link` (the root uses the base).
  void apply_force_W(int link, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W);
  // Pure torque tau_W [N m] on `link`.
  void apply_torque_W(int link, const Eigen::Vector3d& tau_W);

  // A point fixed in a URDF link and the link's +z axis, resolved once (link_point() checks the
  // link) against the Bullet body that carries the link, for a load applied at every step (a
  // rotor): link_point_W() then rotates two vectors by the body's attitude instead of composing
  // the link's pose, and apply_wrench_W() adds force and torque to the body in one call each.
  struct LinkPoint {
    int link = 0;
    int bullet_link = -1;                                 // of the body (−1: the base)
    Eigen::Vector3d lever_C_m = Eigen::Vector3d::Zero();  // from the body's COM, COM frame C
    Eigen::Vector3d z_C = Eigen::Vector3d::UnitZ();       // the link's +z in C
  };
  LinkPoint link_point(int link, const Eigen::Vector3d& p_L_m) const;  // p_L_m in link frame L
  struct LinkPointW {
    Eigen::Vector3d point_W_m;  // the point
    Eigen::Vector3d lever_W_m;  // from its body's centre of mass
    Eigen::Vector3d z_W;        // the link's +z
  };
  LinkPointW link_point_W(const LinkPoint& point) const;
  // Force f_W_N at the point and pure torque tau_W_Nm on its body; `at` is link_point_W(point) at
  // the current state, `point` one of this robot's. Equals apply_force_W(point.link, f_W_N,
  // at.point_W_m) and apply_torque_W(point.link, tau_W_Nm) up to rounding.
  void apply_wrench_W(const LinkPoint& point, const LinkPointW& at, const Eigen::Vector3d& f_W_N,
                      const Eigen::Vector3d& tau_W_Nm);
  // Generalized force on a moving joint [N m] or [N]; throws std::invalid_argument for a fixed
  // joint or a bad index.
  void apply_joint_torque(int joint, double tau);
  // Adds the joint damping and friction torques (see the top of this file) for the current
  // velocities. World::step() calls it once per step before stepping.
  void apply_joint_dynamics();
  // The torques added by the last apply_joint_dynamics(), one per joint [N m] or [N].
  const Eigen::VectorXd& joint_dynamics_torques() const { return joint_dynamics_torques_; }

  // ---- Mass properties at the current state, from Bullet's per-link COM and inertia --------
  double total_mass_kg() const;
  Eigen::Vector3d com_W() const;
  Eigen::Matrix3d inertia_about_com_W() const;  // [kg m²], world axes
  // Every Bullet body, index = Bullet link index + 1 (0: the base), from one pass over the tree.
  std::vector<BodyMotion> body_motions_W() const;
  // The same into `bodies` (resized), allocating nothing once it has the size.
  void body_motions_W(std::vector<BodyMotion>& bodies) const;

  // ---- Bullet access (for actuators, constraints, contact queries) -------------------------
  btMultiBody& multibody() { return *multibody_; }
  const btMultiBody& multibody() const { return *multibody_; }
  // Bullet link index (−1 = base) of the body that carries URDF link `link`.
  int bullet_link_index(int link) const;
  // Bullet link index whose joint is URDF joint `joint`, or −1 for a merged fixed joint.
  int bullet_joint_index(int joint) const;
  // The URDF link whose collision geometry is child `child_shape` of the compound of Bullet link
  // `bullet_link` (a btManifoldPoint's m_index0/m_index1 for that collider). An index outside the
  // compound gives the link that roots the body.
  int link_of_collider_child(int bullet_link, int child_shape) const;
  // The collider of a link's body (every body has one; a body without geometry has an empty
  // compound). Links merged into one body share it.
  btMultiBodyLinkCollider& collider(int link);
  const btMultiBodyLinkCollider& collider(int link) const;
  // X_LC: the Bullet (principal-axis COM) frame of a link's body in the URDF link frame.
  const Eigen::Isometry3d& com_frame_in_link(int link) const { return X_LC_[link]; }

 private:
  // The build steps, in the constructor's order: Bullet's results depend on the order of links,
  // colliders and constraints, so each keeps the order of the URDF's links and joints.
  struct BodyPlan;
  // The Bullet bodies (links on fixed joints merged into their parent's with merge_fixed_links)
  // and their mass properties; fills X_LC_, X_CL_, body_of_link_, bullet_joint_, body_root_link_.
  BodyPlan plan_bodies();
  // The btMultiBody: base, one Bullet link and joint per body after it, damping; adds it to the
  // world.
  void build_multibody(const BodyPlan& plan, const WorldSettings& settings);
  // One collider per body with its collision filter, added to the world; then the collider
  // transforms from the initial state.
  void add_colliders(const BodyPlan& plan, const WorldSettings& settings);
  // The compound shape of `body` (its links' collision shapes in its COM frame); fills
  // shape_links_[body] and keeps the child shapes in shapes_.
  std::shared_ptr<btCompoundShape> body_shape(int body, const BodyPlan& plan,
                                              const std::vector<bool>& is_static, double margin_m);
  // A btMultiBodyJointLimitConstraint for each revolute and prismatic joint with limits.
  void add_joint_limits();

  void check_link(int link) const;
  void check_joint(int joint) const;
  void update_kinematics();

  btMultiBodyDynamicsWorld& world_;
  UrdfModel model_;
  RobotOptions options_;
  std::vector<Eigen::Isometry3d> X_LC_;  // per link: its body's COM frame in the URDF link frame
  std::vector<Eigen::Isometry3d> X_CL_;  // per link: X_LC_⁻¹
  std::vector<int> body_of_link_;        // per link: Bullet link index of its body (−1 = base)
  std::vector<int> bullet_joint_;        // per joint: Bullet link index, −1 when merged
  // Per body (Bullet index + 1): the URDF link of each child shape of its compound.
  std::vector<std::vector<int>> shape_links_;
  std::vector<int> body_root_link_;  // per body (Bullet index + 1): the link that roots it
  std::unique_ptr<btMultiBody> multibody_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;  // per body (Bullet index + 1)
  std::vector<std::shared_ptr<btCollisionShape>> shapes_;            // owned or cached
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limit_constraints_;
  Eigen::VectorXd joint_dynamics_torques_;
};

}  // namespace aerowrench::sim
