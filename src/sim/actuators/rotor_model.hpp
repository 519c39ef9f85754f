#pragma once
// Rotors: commanded speed → motor lag → thrust and reaction torque on the rotor's link.
//
// Per rotor, with w the applied speed [rad/s] and w_c the command clamped to [w_min, w_max]
// (the ESC saturates its input, so the lag never winds up beyond the range):
//   ẇ = (w_c − w)/T,  T = T_up if w_c > w else T_down             (first-order motor lag)
// discretized exactly with w_c held over the step:  w⁺ = w_c + (w − w_c)·exp(−dt/T).
// Thrust ρ_u w² acts along +z of the rotor link at its hub (the link frame's origin, or the
// link's declared <inertial> origin where PyBullet-style files put the propeller: RotorHub); the
// reaction torque on the body is −s·c·w² about that axis, s = +1 for a rotor spinning
// counter-clockwise seen from above (propeller angular velocity along +z), −1 for clockwise — (3)
// of the paper in the URDF frame. The thrust and torque applied over a step use the mean of w² over
// that step, so the impulse they deliver equals that of the continuous lag model exactly.
//
// Rotor is pure math (no Bullet). RotorSet binds rotors to a robot's links and applies them.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "sim/model/robot.hpp"
#include "sim/model/urdf_model.hpp"

namespace aerowrench::sim {

enum class SpinDirection { counter_clockwise, clockwise };  // seen from above (+z of the link)

// "ccw" or "cw".
std::string_view to_string(SpinDirection spin);
// +1 for counter-clockwise (propeller angular velocity along +z of the link), −1 for clockwise.
double spin_sign(SpinDirection spin);

// Where a rotor's thrust acts, in its URDF link: the link frame's origin, or the origin of the
// link's <inertial> element (which cf2x-style files use for a massless propeller link on a
// fixed joint without an origin of its own).
enum class RotorHub { link_origin, inertial_origin };

// "link_origin" or "inertial_origin".
std::string_view to_string(RotorHub hub);

// Defaults: the paper's Pelican (Section 7.1) and the RotorS Pelican motor (pelican.xacro).
struct RotorParams {
  std::string link;  // URDF link: +z = thrust direction
  SpinDirection spin = SpinDirection::counter_clockwise;
  RotorHub hub = RotorHub::link_origin;  // the thrust point in `link`
  double thrust_coeff_Ns2 = 1.8e-5;      // ρ_u in (3): thrust = ρ_u w² [N s²/rad²]
  double drag_coeff_Nms2 = 8.0e-7;       // c in (3): reaction torque = c w² [N m s²/rad²]
  double min_speed_radps = 0.0;          // w_min [rad/s], >= 0
  double max_speed_radps = 838.0;        // w_max [rad/s], > w_min (RotorS max_rot_velocity)
  double time_constant_up_s = 0.0125;    // T_up [s], > 0 (RotorS time_constant_up)
  double time_constant_down_s = 0.025;   // T_down [s], > 0 (RotorS time_constant_down)

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "rotor") const;
};

// One rotor's motor state. Starts at rest at w_min.
class Rotor {
 public:
  explicit Rotor(RotorParams params);  // validates

  // Sets the applied speed (clamped to [w_min, w_max]) and forgets the last step.
  void reset(double speed_radps);
  // Advances the motor by dt_s [s] (> 0) with `command_radps` held; returns the applied speed at
  // the end of the step. A non-finite command is treated as w_min.
  double step(double command_radps, double dt_s);

  const RotorParams& params() const { return params_; }
  double commanded_speed_radps() const { return command_radps_; }          // last command, as given
  double clamped_command_radps() const { return clamped_command_radps_; }  // w_c
  double speed_radps() const { return speed_radps_; }  // applied speed w, end of the last step
  // Mean of w² over the last step [rad²/s²] (w² after reset()).
  double mean_speed_squared() const { return mean_speed_squared_; }
  // η·ρ_u·mean(w²) [N], η the efficiency below.
  double thrust_N() const { return efficiency_ * params_.thrust_coeff_Ns2 * mean_speed_squared_; }
  // Reaction torque on the body about +z of the rotor link [N m]: −η·s·c·mean(w²).
  double reaction_torque_Nm() const;
  // Efficiency η in [0, 1] (1 by default): the share of ρ_u and c the rotor still has (a
  // damaged propeller or a failing motor, runtime/fault_injection.hpp). Throws outside [0, 1].
  void set_efficiency(double efficiency);
  double efficiency() const { return efficiency_; }

 private:
  // a = exp(−dt/T), 1 − a and 1 − a² for one time constant T and step dt: three exponentials
  // that a fixed step would otherwise recompute at every step.
  struct LagFactors {
    double dt_s = 0.0;  // 0: not computed yet
    double a = 0.0, one_minus_a = 0.0, one_minus_a2 = 0.0;
  };
  static LagFactors lag_factors(double dt_s, double tau_s);

  RotorParams params_;
  LagFactors lag_up_, lag_down_;  // T = time_constant_up_s / time_constant_down_s
  double command_radps_ = 0.0;
  double clamped_command_radps_ = 0.0;
  double speed_radps_ = 0.0;
  double mean_speed_squared_ = 0.0;
  double efficiency_ = 1.0;
};

// The hub of a rotor in its link's frame [m]: zero for RotorHub::link_origin, the <inertial>
// origin for RotorHub::inertial_origin. Throws ModelError naming the file and link when the link
// declares no <inertial>.
Eigen::Vector3d rotor_hub_in_link(const UrdfModel& model, const RotorParams& rotor);

// What one rotor applies to its link in a step, in W.
struct RotorLoad {
  int link = 0;                                           // URDF link index
  Eigen::Vector3d force_W_N = Eigen::Vector3d::Zero();    // thrust along the link's +z
  Eigen::Vector3d point_W_m = Eigen::Vector3d::Zero();    // the hub
  Eigen::Vector3d torque_W_Nm = Eigen::Vector3d::Zero();  // reaction torque about +z
};

// The rotors of one robot, in the order of the vehicle configuration (rotor 1 first).
class RotorSet {
 public:
  // Resolves each rotor's link and hub in the model of `robot`, the one robot apply() loads;
  // throws ModelError naming a missing link.
  RotorSet(std::vector<RotorParams> params, const Robot& robot);

  int size() const { return static_cast<int>(rotors_.size()); }
  const Rotor& rotor(int i) const { return rotors_.at(static_cast<std::size_t>(i)); }
  int link_index(int i) const { return hubs_.at(static_cast<std::size_t>(i)).link; }
  // rotor_hub_in_link() of rotor i [m].
  const Eigen::Vector3d& hub_in_link(int i) const {
    return hubs_L_.at(static_cast<std::size_t>(i));
  }

  // Sets every rotor's applied speed (clamped). speeds.size() == size().
  void reset(const Eigen::VectorXd& speeds_radps);
  // Advances every motor by dt_s with the commands held. commands.size() == size().
  void step(const Eigen::VectorXd& commands_radps, double dt_s);
  // Adds each rotor's thrust (at its hub, along its link's +z) and reaction torque (about
  // its +z) to `robot`, the robot it was built for (std::invalid_argument otherwise), as left by
  // the last step()/reset(). Call before World::step().
  void apply(Robot& robot) const;
  // The same, and what it added, rotor by rotor, into `loads` (resized to size()).
  void apply(Robot& robot, std::vector<RotorLoad>& loads) const;
  // Rotor::set_efficiency of rotor i (0-based).
  void set_efficiency(int i, double efficiency) {
    rotors_.at(static_cast<std::size_t>(i)).set_efficiency(efficiency);
  }

  Eigen::VectorXd commanded_speeds_radps() const;
  Eigen::VectorXd speeds_radps() const;
  Eigen::VectorXd thrusts_N() const;
  Eigen::VectorXd reaction_torques_Nm() const;

 private:
  void apply(Robot& robot, std::vector<RotorLoad>* loads) const;

  const Robot* robot_;
  std::vector<Rotor> rotors_;
  std::vector<Eigen::Vector3d> hubs_L_;  // per rotor, in its link frame [m]
  std::vector<Robot::LinkPoint> hubs_;   // per rotor, its hub and axis on its body in robot_
};

}  // namespace aerowrench::sim
