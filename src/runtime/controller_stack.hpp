#pragma once
// What runs on the controller thread every control period: the estimator (12), the
// passivity-based controller (14)–(21) and the rotor allocation ((3) generalised to the
// vehicle's rotors, control/rotor_allocation.hpp), exactly as they would run on the vehicle. It
// owns all controller and estimator state; the sim thread never touches it.
//
// Compute delay. With a delay of d control periods the command computed from sample k is
// applied from t_{k+d} to t_{k+d+1}. The estimator's known-input term must use the command that
// was acting on the vehicle over the last period (docs/design.md "Paper pitfalls", item 4), so the
// stack remembers its last d + 1 commands: at sample k that is the command computed at k − 1 − d
// (before the first commands exist, the initial command, which the runtime applies too).

#include <vector>

#include "control/passivity_controller.hpp"
#include "control/rotor_allocation.hpp"
#include "control/rotor_mixer.hpp"
#include "control/wrench_estimator.hpp"
#include "runtime/frame_adapter.hpp"

namespace aerowrench::runtime {

struct ControlRequest {
  int period_index = 0;              // k
  BodyStatePaper measured;           // from the sensors, paper frames
  control::FlatReference reference;  // planner output, paper frames
};

struct ControlResponse {
  int period_index = 0;
  control::RotorVector rotor_speed_cmd_radps;             // one per rotor [rad/s]
  double thrust_cmd_N = 0.0;                              // u asked of the allocation
  control::Vec3 torque_cmd_B_Nm = control::Vec3::Zero();  // τ_b asked of the allocation
  control::Vec6 wrench_estimate = control::Vec6::Zero();  // r = [f̂_u Σi; τ̂_u]
  control::ControllerOutput controller;
  control::AllocationReport allocation;
};

struct ControllerStackConfig {
  control::VehicleParams nominal;  // mass, inertia, gravity (and l, ρ_u, c of a "+" layout)
  // The rotors as the controller knows them (runtime/nominal_vehicle.hpp). Empty: the paper's
  // "+" Pelican (3) of nominal.arm_length_m, thrust_coeff_Ns2, drag_coeff_Nms2 within
  // rotor_limits (control::plus_quad_rotors), for vehicles without a URDF (the ideal plant).
  std::vector<control::RotorGeometry> rotors;
  control::ControllerParams controller;
  control::EstimatorParams estimator;
  control::RotorLimits rotor_limits;  // only used with empty rotors
  control::MixerPriority mixer_priority = control::MixerPriority::thrust_roll_pitch_yaw;
  double period_s = 0.01;  // control period T [s]
  int delay_periods = 0;   // compute delay d, >= 0
  // The C of the controller's (15). Only tests change it, to show what the misprinted C under
  // (4b) does to the passivity of (20b) (docs/passivity.md); the estimator keeps the correct one.
  control::CoriolisMatrixFn controller_coriolis = &control::euler_coriolis_matrix;

  // `rotors`, or the "+" Pelican of `nominal` and `rotor_limits` when it is empty.
  std::vector<control::RotorGeometry> allocation_rotors() const;
};

class ControllerStack {
 public:
  // `initial` is the state the estimator and controller start from (at rest); `initial_thrust_N`
  // and zero torque form the command assumed before the first one is computed.
  ControllerStack(const ControllerStackConfig& config, const BodyStatePaper& initial,
                  double initial_thrust_N);

  ControlResponse step(const ControlRequest& request);

  const ControllerStackConfig& config() const { return config_; }

 private:
  struct Command {
    double thrust_N;
    control::Vec3 torque_B_Nm;
  };

  ControllerStackConfig config_;
  control::WrenchEstimator estimator_;
  control::PassivityController controller_;
  control::RotorAllocation allocation_;
  std::vector<Command> history_;  // ring of the last d + 1 commands
  int steps_ = 0;
};

// The estimator input for a measured state and the command acting over the last period.
control::EstimatorInput estimator_input(const BodyStatePaper& measured, double thrust_N,
                                        const control::Vec3& torque_B_Nm);

}  // namespace aerowrench::runtime
