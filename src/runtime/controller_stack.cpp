#include "runtime/controller_stack.hpp"

#include <Eigen/QR>
#include <stdexcept>
#include <string>

namespace aerowrench::runtime {

control::EstimatorInput estimator_input(const BodyStatePaper& measured, double thrust_N,
                                        const control::Vec3& torque_B_Nm) {
  control::EstimatorInput in;
  in.eta_rad = measured.eta_rad;
  in.eta_dot_radps = measured.eta_dot_radps;
  in.p_dot_I_mps = measured.p_dot_I_mps;
  in.thrust_cmd_N = thrust_N;
  in.torque_cmd_B_Nm = torque_B_Nm;
  return in;
}

std::vector<control::RotorGeometry> ControllerStackConfig::allocation_rotors() const {
  return rotors.empty() ? control::plus_quad_rotors(nominal, rotor_limits) : rotors;
}

namespace {

control::MeasuredState measured_state(const BodyStatePaper& s) {
  control::MeasuredState m;
  m.p_I_m = s.p_I_m;
  m.p_dot_I_mps = s.p_dot_I_mps;
  m.eta_rad = s.eta_rad;
  m.eta_dot_radps = s.eta_dot_radps;
  return m;
}

int checked_delay(int delay_periods) {
  if (delay_periods < 0) {
    throw std::invalid_argument("runtime.delay_periods = " + std::to_string(delay_periods) +
                                ": expected an integer >= 0");
  }
  return delay_periods;
}

}  // namespace

ControllerStack::ControllerStack(const ControllerStackConfig& config, const BodyStatePaper& initial,
                                 double initial_thrust_N)
    : config_(config),
      estimator_(config.nominal, config.estimator, config.period_s),
      controller_(config.nominal, config.controller, config.period_s, config.controller_coriolis),
      allocation_(config.allocation_rotors(), config.mixer_priority),
      history_(static_cast<std::size_t>(checked_delay(config.delay_periods) + 1),
               Command{initial_thrust_N, control::Vec3::Zero()}) {
  full_pinv_ = allocation_.full_effectiveness().completeOrthogonalDecomposition().pseudoInverse();
  estimator_.reset(estimator_input(initial, initial_thrust_N, control::Vec3::Zero()));
  controller_.reset(measured_state(initial));
}

const control::Vec6& ControllerStack::estimate(const ControlRequest& request) {
  if (estimated_period_ == request.period_index) return estimate_;
  // The command acting over [t_{k−1}, t_k] was computed at k − 1 − d: the oldest in the ring.
  const Command& acting = history_[static_cast<std::size_t>(steps_) % history_.size()];
  estimate_ = estimator_.update(
      estimator_input(request.measured, acting.thrust_N, acting.torque_B_Nm));  // (12)
  estimated_period_ = request.period_index;
  return estimate_;
}

ControlResponse ControllerStack::step(const ControlRequest& request) {
  const std::size_t depth = history_.size();
  ControlResponse response;
  response.period_index = request.period_index;
  response.wrench_estimate = estimate(request);

  if (request.external) {
    apply_external(*request.external, response);
  } else {
    control::ControllerInput input;
    input.state = measured_state(request.measured);
    input.reference = request.reference;
    input.wrench_estimate = response.wrench_estimate;
    response.controller = controller_.update(input);  // (14)–(21)
    response.thrust_cmd_N = response.controller.thrust_N;
    response.torque_cmd_B_Nm = response.controller.torque_B_Nm;

    const control::AllocationOutput mixed =
        allocation_.mix(response.thrust_cmd_N, response.torque_cmd_B_Nm);  // inverse of (3)
    response.rotor_speed_cmd_radps = mixed.rotor_speeds_radps;
    response.allocation = mixed.report;
  }

  // This command replaces the oldest one; it will act d periods from now.
  history_[static_cast<std::size_t>(steps_) % depth] =
      Command{response.thrust_cmd_N, response.torque_cmd_B_Nm};
  ++steps_;
  return response;
}

void ControllerStack::apply_external(const ExternalCommand& command,
                                     ControlResponse& response) const {
  // No passivity-controller terms this period (η_d = 0 in the log) but the command itself.
  const auto record = [&response] {
    response.controller.thrust_N = response.thrust_cmd_N;
    response.controller.torque_B_Nm = response.torque_cmd_B_Nm;
  };
  if (command.kind != ExternalCommand::Kind::thrust_torque) {
    if (command.kind == ExternalCommand::Kind::rotor_speeds) {
      response.rotor_speed_cmd_radps = command.rotor_speeds_radps;
    } else {
      response.rotor_speed_cmd_radps = (full_pinv_ * command.wrench_B).cwiseMax(0.0).cwiseSqrt();
    }
    const control::Vec4 wrench = allocation_.wrench_from_speeds(response.rotor_speed_cmd_radps);
    response.thrust_cmd_N = wrench[0];
    response.torque_cmd_B_Nm = wrench.tail<3>();
    response.allocation.requested = wrench;
    response.allocation.achieved = wrench;
    record();
    return;
  }
  response.thrust_cmd_N = command.thrust_N;
  response.torque_cmd_B_Nm = command.torque_B_Nm;
  const control::AllocationOutput mixed = allocation_.mix(command.thrust_N, command.torque_B_Nm);
  response.rotor_speed_cmd_radps = mixed.rotor_speeds_radps;
  response.allocation = mixed.report;
  record();
}

}  // namespace aerowrench::runtime
