#pragma once
// A Python step command → what the co-simulation takes for one period (docs/python.md
// "Commands"). Raises ValueError naming what was expected for a wrong length, NaN or inf, a
// negative rotor speed or an unknown key.

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <optional>

#include "runtime/controller_stack.hpp"

namespace aerowrench::python {

struct StepCommand {
  std::optional<runtime::ExternalCommand> command;  // none: the passivity controller's
  Eigen::VectorXd servo_targets;                    // empty: unchanged
};

// command: None; an array of rotor_count rotor speeds [rad/s]; a pair (u [N], τ_b [N m], Σb);
// or a dict with one of "rotor_speeds_radps", "thrust_N" with "torque_B_Nm", "wrench_B" (6: f
// [N], τ [N m] in Σb) — or none of them: the passivity controller — and optionally
// "servo_targets" (servo_count values [rad or m]).
StepCommand parse_step_command(const pybind11::handle& command, int rotor_count, int servo_count);

}  // namespace aerowrench::python
