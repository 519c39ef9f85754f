#pragma once
// Every physics setting of the simulated world, explicit. Bullet's own defaults silently change
// the dynamics; the defaults here undo that, and World (world.cpp) and Robot (sim/model/robot.cpp)
// apply them. Setting by setting, Bullet 3.24's default → this project's, and why:
//
//  - Precision: Bullet is used in double precision only (pkg-config bullet-float64, which
//    defines BT_USE_DOUBLE_PRECISION; the *-float64 libraries). Headers and libraries of the
//    two builds must agree or the ABI breaks silently; the float build also loses the 1e-9
//    agreement of the kinematics tests and the momentum balance over 10 s.
//  - Velocity damping (btMultiBody::setLinearDamping/setAngularDamping): 0.04 → 0 on the base
//    and every link. Bullet's damping is a non-physical exponential decay of every velocity;
//    aerodynamic drag is modelled explicitly (sim/aero/disturbance_drag.hpp) or not at all, so the
//    estimator sees only what is modelled.
//  - Velocity clamp (setMaxCoordinateVelocity): 100 → 1e4. Bullet clips every base and joint
//    velocity coordinate to it each step; 100 rad/s is within reach of a spinning part or a
//    light finger in a collision, 1e4 is out of reach of this project's robots.
//  - Sleeping (canSleep, activation state): off for robots. A multibody that falls asleep
//    ignores addBaseForce/addJointTorque — a hovering vehicle at rest on the ground would never
//    take off. Robot builds with canSleep = false and every collider DISABLE_DEACTIVATION.
//    Free scene objects sleep as in Bullet (0.8 m/s, 1 rad/s → sleep_speed_mps,
//    sleep_angular_speed_radps): one that has moved slower than both for 2 s (Bullet's
//    gDeactivationTime, left as it is) stops and is no longer solved until something touches
//    it. Islands join bodies in contact, not bodies that are merely near
//    (sim/bullet/contact_island_world.hpp), so a box resting on a table under the hovering arm
//    sleeps; with contact_solver "bullet", Bullet's own islands, under which it does not.
//  - Joint damping/friction: Bullet stores URDF <dynamics> but never applies it; Robot applies
//    it as joint torques (sim/model/robot.hpp).
//  - Gyroscopic term: on (Bullet's default, kept): without it angular momentum drifts ~30%.
//  - Solver and world: Bullet's, or subclasses of them (contact_solver; src/sim/bullet/README.md).
//  - Solver: 10 → 50 iterations of the sequential-impulse solver, for contacts and joint limits
//    (grasping and resting contacts need more than 10); SOLVER_USE_2_FRICTION_DIRECTIONS is
//    ORed into the world's solver mode (the mode is only ever ORed into, never assigned: the
//    world's constructor already sets flags there). Bullet's erp2 = 0.2 is kept. Bullet's early
//    end of the sweeps (solver_tolerance_mps), off in Bullet, is on at 1e-4 with the warm start
//    from the whole last impulse (solver_warm_start 1, Bullet's 0.85).
//  - Contacts: friction 0.5 → contact_friction (0.8) on every collider and on the ground (Bullet
//    multiplies the two sides' coefficients); restitution 0 (no bouncing feet); collision
//    margin 0.04 m → 1 mm on every convex shape (a 4 cm margin is larger than a finger).
//    Pairs that cannot touch are never tested (world.cpp): colliders of links rigidly joined
//    through fixed joints, a link and its parent's rigid group, all pairs of one robot with
//    self-collision off, and links without geometry (no collision group).
//  - Ground: a static plane z = 0, normal +z, in the static collision group (never paired with
//    other static objects such as fixed-base fixtures).
//  - Stepping: stepSimulation(dt, 0): exactly one step of dt per call, no substeps and no
//    interpolation; a fresh World per run (Bullet's caches make a reused world
//    non-deterministic).

#include <Eigen/Core>
#include <string>

namespace aerowrench::sim {

// Whether this build has src/sim/bullet/ (CMake option AEROWRENCH_BULLET_EXTENSIONS, on by
// default), and with it WorldSettings::contact_solver "project".
bool project_contact_solver_built();

struct WorldSettings {
  // Gravity in the world frame W (z up) [m/s²]. Standard gravity by default.
  Eigen::Vector3d gravity_W = Eigen::Vector3d(0.0, 0.0, -9.80665);
  // Velocity damping of the base and every link, per second [1/s], >= 0. Bullet's default is
  // 0.04; here 0, so that drag is modelled explicitly (or not at all).
  double linear_damping = 0.0;
  double angular_damping = 0.0;
  // Bullet clamps every base/joint velocity coordinate to this [m/s or rad/s], > 0. Bullet's
  // default 100 would clip spinning parts; 1e4 is out of reach for this project's robots.
  double max_coordinate_velocity = 1e4;
  // Constraint solver iterations per step (contacts, joint limits), >= 1. Bullet's default is
  // 10; grasping needs more.
  int solver_iterations = 50;
  // The solver ends a step's sweeps early, before solver_iterations, once a whole sweep changed
  // no row's relative velocity (contact normal, friction, joint limit or motor) by more than
  // this [m/s or rad/s], >= 0 (Bullet's m_leastSquaresResidualThreshold, 0 there: every step
  // runs all solver_iterations sweeps). With solver_warm_start 1, resting contacts meet 1e-4 in
  // most steps (a tower of 4 boxes: 30 of 50 sweeps on average; 64 boxes in 16 towers: 0.60 of
  // the step time of tolerance 0 and warm start 0.85, bench/engine_bench.cpp); a sliding cube
  // then stops 0.4 % short (test/sim/world/world_test.cpp).
  double solver_tolerance_mps = 1e-4;
  // The share of each contact row's last impulse the solver starts a step from, in [0, 1]
  // (Bullet's m_warmstartingFactor; its default 0.85). 1: a resting contact starts at last
  // step's solution, so that solver_tolerance_mps can end its sweeps early; the converged
  // impulses are the same, only the starting point of the sweeps moves. After an impact the
  // whole last impulse is a worse start: a box landing at 1.25 m/s ends 0.10 mm off sideways
  // (0.026 mm at 0.85; test/sim/objects/scene_objects_test.cpp).
  double solver_warm_start = 1.0;
  // Contact friction coefficient of every collider (Bullet combines two by product), >= 0.
  double contact_friction = 0.8;
  // Contact restitution of every collider, in [0, 1].
  double contact_restitution = 0.0;
  // Collision margin of every convex collision shape [m], in (0, 0.1]. Bullet's default of
  // 0.04 m is larger than a finger; 1 mm keeps contacts where the geometry is.
  double collision_margin_m = 0.001;
  // A static ground plane z = 0 (normal +z), with contact_friction and contact_restitution.
  bool ground_plane = true;
  // A free scene object that moves slower than both for 2 s falls asleep: it stops (velocity
  // set to zero) and its contacts are not solved until a moving body touches it [m/s, rad/s],
  // >= 0; 0 = never. Bullet's 0.8 m/s and 1 rad/s would stop a slowly sliding object; these
  // are below the creep of a box resting under 20 solver iterations (~1e-7 m/s).
  double sleep_speed_mps = 0.01;
  double sleep_angular_speed_radps = 0.05;
  // Static friction without creep on every contact of a free scene object (Bullet's friction
  // anchors, CF_HAS_FRICTION_ANCHOR, off by default in Bullet): a contact point that stays inside
  // its friction cone keeps its points on both bodies, and the friction rows correct their
  // tangential drift as the normal row corrects penetration. Without them a box held by friction
  // creeps ~0.2 mm/s in the palm, its four face contacts thin to an edge and it slips: of six
  // box positions within ±2 mm of pick_and_place's (its own among them), 4 slip 2.4–3.5 cm at 10
  // solver iterations and 3 slip 3.2–3.6 cm at 20; with anchors none moves more than 4.4 mm at 5
  // to 50 (measured with the flat finger pads that urdf/pelican_arm.urdf had before its domes;
  // docs/grasping.md for the grasp as it is).
  bool friction_anchors = true;
  // The constraint solver and the dynamics world (src/sim/bullet/README.md):
  //  "project": src/sim/bullet/'s subclasses of Bullet's (written against Bullet 3.24): a
  //    multibody's contact rows set up against one M⁻¹ per step, no per-step prediction of link
  //    transforms, islands that join bodies in contact;
  //  "bullet": stock btMultiBodyConstraintSolver and btMultiBodyDynamicsWorld. The same physics
  //    to rounding; sleeping by Bullet's own islands, which join bodies whose broadphase boxes
  //    overlap, so a free object at rest near a robot (which never sleeps) stays awake.
  // "project" by default; "bullet", the only one, in a build without src/sim/bullet/.
  std::string contact_solver = project_contact_solver_built() ? "project" : "bullet";

  // Throws std::invalid_argument naming the field, its value and the allowed range, e.g.
  // "world.solver_iterations = 0: expected a value in [1, 10000]".
  void validate() const;
};

}  // namespace aerowrench::sim
