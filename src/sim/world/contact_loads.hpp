#pragma once
// The contact loads Bullet applied to each body of a robot in the step just taken, read from the
// contact manifolds it keeps after the step (as the grasp monitor reads finger forces).
//
// Per manifold point, the solver's impulses over the step are the normal impulse λ_n along
// m_normalWorldOnB and the two friction impulses λ₁, λ₂ along m_lateralFrictionDir1/2 (all three
// written back by btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish in Bullet 3.24).
// They act on the manifold's body 0 at its point on A and, opposite, on body 1 at its point on B:
//   f = (λ_n n + λ₁ d₁ + λ₂ d₂) / dt   [N]
// Every point is counted (contact with the ground, scene objects, tables, and the robot's own
// links when self-collision is on). Not counted: rolling and spinning friction (torsional rows,
// scene objects with rolling_friction or spinning_friction > 0) and attachment constraints.

#include <vector>

#include "sim/model/robot.hpp"
#include "sim/world/world.hpp"

class btCollisionObject;

namespace aerowrench::sim {

// The resultant of the loads on one body over a step, as a constant force and moment.
struct BodyLoad {
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_about_W_origin_Nm = Eigen::Vector3d::Zero();  // Σ p_W × f_W
};

// One entry per Bullet body of `robot` (index = Bullet link index + 1, as Robot::body_motions_W),
// for the step of dt_s [s] (> 0) just taken.
std::vector<BodyLoad> contact_loads_on_bodies(World& world, const Robot& robot, double dt_s);
// The same into `loads` (resized), allocating nothing once it has the size.
void contact_loads_on_bodies(World& world, const Robot& robot, double dt_s,
                             std::vector<BodyLoad>& loads);
// The same for one collision object (a scene object's btRigidBody).
BodyLoad contact_load_on_object(World& world, const btCollisionObject& object, double dt_s);

}  // namespace aerowrench::sim
