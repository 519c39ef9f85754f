#pragma once
// Servos: position-controlled joints with the torque–speed limits of a geared DC motor, in
// physical units (as on a Dynamixel or hobby-servo datasheet), applied as joint torques.
//
// Per joint, position q, velocity v = q̇ and target q*, with T = effort_limit (stall torque or
// current limit) and V = velocity_limit (no-load speed):
//   τ_pd = kp (q* − q) − kd v                                     (the servo's position loop)
//   τ ∈ [lo(v), hi(v)],  hi(v) = clamp(T (1 − v/V), −T, T),  lo(v) = clamp(−T (1 + v/V), −T, T)
// i.e. full torque T at stall, no torque in the direction of motion at the no-load speed V and
// braking beyond it (back-EMF), |τ| ≤ T always:   τ = clamp(τ_pd, lo(v), hi(v)).
//
// Discretization (ServoDiscretization):
//  - implicit_velocity (default): the torque over a step of dt uses the end-of-step velocity
//    v⁺ = v + dt·τ/I and position q + dt·v⁺ (the joint's own motion, decoupled, I = its
//    effective inertia 1/(M⁻¹)_jj with all other coordinates free, floating base included).
//    That is a monotone scalar equation, solved exactly in closed form. It stays stable at
//    dt = 1 ms where the explicit form is not: an 8 g finger with T/V = 10 N / 0.12 m/s has
//    (T/V)·dt/m ≈ 10 ≫ 2. I underestimated only adds damping; it is refreshed from Bullet every
//    ServoSetOptions::inertia_refresh_steps steps.
//  - explicit_torque: τ evaluated at the start-of-step q and v (stable only while
//    kd·dt < 2I, (T/V)·dt < 2I and kp·dt² < 4I).
// The torque actually applied over each step is reported (applied_torques()).
//
// Why an explicit PD torque and not Bullet's btMultiBodyJointMotor. Both were measured on
// pelican_arm_pendulum with its five servos tracking moving targets, rotors, colliders, self-
// collision and ground, dt = 1 ms (bench/sim_step_bench.cpp --benchmark_repetitions=5, median
// CPU time per step on the shared 2-core VM at a load average of 7): ServoSet implicit_velocity
// 10.6 µs, explicit_torque 11.6 µs, five btMultiBodyJointMotor constraints 27.8 µs.
// The motors cost 2.6× because each becomes solver rows iterated with the world's 50 solver
// iterations every step; the PD torque is a few flops per joint plus an M⁻¹ column every
// inertia_refresh_steps steps. Beyond cost, the motor's gains are dimensionless (they set an
// end-of-step velocity error and depend on dt and the link inertia), its torque limit is an
// impulse limit without the speed-dependent envelope of a DC motor, and its torque is known
// only after the solve (getAppliedImpulse / dt). The PD servo has datasheet units (N m/rad,
// N m s/rad, stall torque, no-load speed), the torque-speed envelope above, and its torque is
// exactly what is applied and logged. Hence ServoSet, implicit_velocity by default (stable for
// the 8 g fingers at 1 ms, where explicit_torque is not).

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace aerowrench::sim {

class Robot;

// Gains and limits in the joint's SI units: revolute [N m/rad], [N m s/rad], [N m], [rad/s];
// prismatic [N/m], [N s/m], [N], [m/s].
struct ServoParams {
  std::string joint;            // URDF joint (revolute, continuous or prismatic)
  double kp = 0.0;              // position gain, >= 0
  double kd = 0.0;              // velocity gain, >= 0
  double effort_limit = 0.0;    // T: stall torque/force (or the configured current limit), > 0
  double velocity_limit = 0.0;  // V: no-load speed, > 0

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "servo") const;
};

enum class ServoDiscretization { implicit_velocity, explicit_torque };

// The torque–speed envelope [lo(v), hi(v)] above.
double servo_torque_upper_limit(const ServoParams& params, double velocity);
double servo_torque_lower_limit(const ServoParams& params, double velocity);

// Torque of the explicit model at the start-of-step state.
double servo_torque_explicit(const ServoParams& params, double position, double velocity,
                             double target);

// Torque of the implicit_velocity model over a step of dt_s [s] (> 0) for a joint of effective
// inertia `effective_inertia` [kg m²] or [kg] (> 0; +infinity gives the explicit envelope with
// the predicted position q + dt·v).
double servo_torque_implicit(const ServoParams& params, double position, double velocity,
                             double target, double effective_inertia, double dt_s);

struct ServoSetOptions {
  ServoDiscretization discretization = ServoDiscretization::implicit_velocity;
  // The effective inertias are recomputed from Bullet every this many apply() calls (>= 1).
  int inertia_refresh_steps = 10;

  void validate() const;  // throws std::invalid_argument
};

// The servos of one robot. Targets start at the joints' positions at construction (hold pose)
// and are clamped to the URDF position limits, like a servo's own min/max position limits.
class ServoSet {
 public:
  // Resolves each servo's joint; throws ModelError for a missing joint and std::invalid_argument
  // for a fixed joint or bad parameters/options.
  ServoSet(std::vector<ServoParams> params, Robot& robot, const ServoSetOptions& options = {});

  int size() const { return static_cast<int>(params_.size()); }
  const ServoParams& params(int i) const { return params_.at(static_cast<std::size_t>(i)); }
  int joint_index(int i) const { return joints_.at(static_cast<std::size_t>(i)); }
  const ServoSetOptions& options() const { return options_; }

  void set_target(int i, double target);
  void set_targets(const Eigen::VectorXd& targets);  // size() entries
  const Eigen::VectorXd& targets() const { return targets_; }

  // Computes every servo's torque for the coming step of dt_s [s] from the robot's current
  // state and adds it with Robot::apply_joint_torque(). Call once per step, before
  // World::step().
  void apply(Robot& robot, double dt_s);
  // Torques applied by the last apply() [N m] or [N] (zeros before the first).
  const Eigen::VectorXd& applied_torques() const { return applied_; }

  // Recomputes the effective inertias 1/(M⁻¹)_jj at the robot's current state now (call after
  // teleporting the robot with set_state()).
  void refresh_effective_inertias(Robot& robot);
  const Eigen::VectorXd& effective_inertias() const { return inertias_; }

 private:
  void compute_effective_inertias(Robot& robot, bool recompute_dynamics);

  std::vector<ServoParams> params_;
  std::vector<int> joints_;
  std::vector<int> dof_;  // Bullet dof index (6 + dof offset) of each servo's joint
  ServoSetOptions options_;
  Eigen::VectorXd targets_;
  Eigen::VectorXd lower_, upper_;  // target clamp (−inf, +inf without position limits)
  Eigen::VectorXd applied_;
  Eigen::VectorXd inertias_;
  int steps_since_refresh_ = 0;
};

}  // namespace aerowrench::sim
