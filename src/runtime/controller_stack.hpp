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

#include <optional>
#include <vector>

#include "control/passivity_controller.hpp"
#include "control/rotor_allocation.hpp"
#include "control/rotor_mixer.hpp"
#include "control/wrench_estimator.hpp"
#include "runtime/frame_adapter.hpp"

namespace aerowrench::runtime {

// A command from outside the stack (CoSimulation's step-by-step mode, the Python module): it
// replaces the passivity controller's for one period; the estimator runs as always.
struct ExternalCommand {
  // wrench: the rotor speeds whose squares are the least-squares solution of
  // full_effectiveness() s = [force; torque] (rotor_allocation.hpp), negative squares clamped to
  // 0; for upright rotors the lateral force has no effect and u = −f_z.
  enum class Kind { rotor_speeds, thrust_torque, wrench };
  Kind kind = Kind::thrust_torque;
  control::Vec6 wrench_B = control::Vec6::Zero();     // kind wrench: [f [N]; τ_b [N m]] in Σb
  control::RotorVector rotor_speeds_radps;            // kind rotor_speeds: one per rotor [rad/s]
  double thrust_N = 0.0;                              // kind thrust_torque: u [N]
  control::Vec3 torque_B_Nm = control::Vec3::Zero();  // kind thrust_torque: τ_b, Σb [N m]
};

struct ControlRequest {
  int period_index = 0;                     // k
  BodyStatePaper measured;                  // from the sensors, paper frames
  control::FlatReference reference;         // planner output, paper frames
  std::optional<ExternalCommand> external;  // set: this command instead of the controller's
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

  // The estimator, then the controller (or request.external), then the allocation.
  ControlResponse step(const ControlRequest& request);
  // The estimator's r_k for request k ahead of step(request), which then uses it (the estimator
  // runs once per period either way): what an external controller sees before it commands.
  const control::Vec6& estimate(const ControlRequest& request);

  const ControllerStackConfig& config() const { return config_; }
  const control::RotorAllocation& allocation() const { return allocation_; }

 private:
  struct Command {
    double thrust_N;
    control::Vec3 torque_B_Nm;
  };

  // The response of an external command: rotor speeds as given (u, τ_b from (3) for the
  // estimator's next input), or (u, τ_b) through the allocation.
  void apply_external(const ExternalCommand& command, ControlResponse& response) const;

  ControllerStackConfig config_;
  control::WrenchEstimator estimator_;
  control::PassivityController controller_;
  control::RotorAllocation allocation_;
  std::vector<Command> history_;  // ring of the last d + 1 commands
  int steps_ = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, control::kMaxRotors, 6> full_pinv_;  // of B_full
  std::optional<int> estimated_period_;  // the request whose r_k estimate() computed
  control::Vec6 estimate_ = control::Vec6::Zero();
};

// The estimator input for a measured state and the command acting over the last period.
control::EstimatorInput estimator_input(const BodyStatePaper& measured, double thrust_N,
                                        const control::Vec3& torque_B_Nm);

}  // namespace aerowrench::runtime
