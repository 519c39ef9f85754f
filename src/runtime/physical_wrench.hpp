#pragma once
// The physical wrench on the base, split by source, beside the unknown wrench of
// ground_truth_wrench.hpp (docs/design.md "Ground truth for the estimator").
//
// The unknown wrench w_u is the residual of the nominal model (4) under the commanded inputs:
//   w_u = n − c,  n = [m(p̈ − g); Mη̈ + Cη̇] (nominal rigid-body terms),  c = [−u R i₃; Qᵀτ]
// (what the controller believes its rotors apply). The simulated base, a rigid body of true mass
// m_b and inertia I_b (the base link and the links merged into it, mismatch applied), obeys
// Newton–Euler; with every moment taken about the base link origin o, the point the nominal
// model takes for the centre of mass, and c the true one:
//   b = [m_b(p̈_c − g); Qᵀ Rᵀ (dH_c/dt + (c − o) × m_b(p̈_c − g))] = rotors + aero + contacts +
//   joints.
// So w_u splits into five parts that add up to it, up to how well Bullet's step conserves the
// base's momentum (the balance the tests check):
//   joints    the reaction of the moving links (arm, gripper, pendulum) on the base, from their
//             own momentum: −(dP/dt − m g − F_ext) and the same for the angular momentum, F_ext
//             being their contact loads and any rotor on them;
//   aero      the disturbances (fan, wind, drag, profiles) as applied to the base;
//   contacts  the contact loads on the base's own collider (ground, objects, its own links);
//   actuator  the rotor wrench applied minus the commanded one c (motor lag, saturation, lost
//             thrust, wrong rotor constants);
//   mismatch  n − b: the nominal rigid-body terms against the true base's (mass, inertia and
//             centre of mass that the nominal model gets wrong; a centre of mass off o puts
//             the lever arm of the weight and the thrust here, not in actuator).
// Every part is a mean over the control period of per-step values, each step's in the paper's
// frames at the state at its start (force in Σi [N], moment in Euler coordinates [N m], as
// LogRow::truth_paper), so that the five add up in the same coordinates as w_u.
// An object attached to the gripper (grasp.attach) counts as one of the moving links while
// attached: its weight and its contacts with anything but the robot reach the base as joints.
// Not in any part: Bullet's multibody velocity damping (world.linear_damping, angular_damping, 0 by
// default) is in no part.

#include <vector>

#include "control/euler_kinematics.hpp"
#include "control/types.hpp"
#include "runtime/frame_adapter.hpp"
#include "runtime/wrench_source.hpp"
#include "sim/actuators/rotor_model.hpp"
#include "sim/model/robot.hpp"
#include "sim/objects/scene_objects.hpp"
#include "sim/world/contact_loads.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::runtime {

// A disturbance wrench as applied to the base: force at a point plus a pure torque, W.
struct AppliedWrench {
  Vec3 force_W_N = Vec3::Zero();
  Vec3 point_W_m = Vec3::Zero();
  Vec3 torque_W_Nm = Vec3::Zero();
};

class PhysicalWrenchSplit {
 public:
  explicit PhysicalWrenchSplit(const Eigen::Vector3d& gravity_W_mps2);

  // At t_k, before the period's first step: the command held over it (as
  // GroundTruthWrench::begin_period) and the robot's motion then (read from the robot before the
  // first add_step only: after it, the robot must be moved by physics steps alone, each followed
  // by add_step); carried_object (>= 0): the object of `objects` attached to the robot over this
  // period (grasp.attach), which moves with the links.
  void begin_period(double thrust_cmd_N, const Vec3& torque_cmd_B_Nm, const sim::Robot& robot,
                    const sim::SceneObjects* objects = nullptr, int carried_object = -1);
  // After each physics step of dt_s [s]: the base state at the step's start (paper frames), the
  // rotor loads and the disturbance wrench that were applied over it.
  void add_step(const StepStatePaper& state_at_start, const std::vector<sim::RotorLoad>& rotors,
                const AppliedWrench& aero, sim::World& world, const sim::Robot& robot, double dt_s);
  // At t_{k+1}: the parts, given the period's unknown wrench (GroundTruthWrench::end_period).
  WrenchSplit end_period(const control::Vec6& unknown_wrench) const;

 private:
  Vec3 gravity_W_mps2_;
  double thrust_cmd_N_ = 0.0;
  Vec3 torque_cmd_B_Nm_ = Vec3::Zero();
  std::vector<sim::BodyMotion> bodies_;  // the motion at the start of the next step
  std::vector<sim::BodyMotion> bodies_after_;
  bool bodies_at_last_step_end_ = false;  // bodies_ holds the motion after the last add_step
  std::vector<sim::BodyLoad> contacts_;   // scratch: the contact loads of a step
  std::vector<char> rotor_on_base_;       // per rotor of add_step: is its link merged into the base
  const sim::SceneObjects* objects_ = nullptr;
  int carried_index_ = -1;   // the attached object, or −1
  sim::BodyMotion carried_;  // its motion at the start of the next step
  WrenchSplit integral_{};   // ∫ part dt (mismatch: unused)
  control::Vec6 commanded_integral_ = control::Vec6::Zero();      // ∫ c dt
  control::Vec6 base_inertial_integral_ = control::Vec6::Zero();  // ∫ b dt
  double duration_s_ = 0.0;
};

}  // namespace aerowrench::runtime
