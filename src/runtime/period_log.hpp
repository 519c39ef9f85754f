#pragma once
// The log rows of a run (log_row.hpp): the state half of period k's row is taken at t_k; the
// row waits until the controller's response to request k arrives (d periods later with a compute
// delay d) and is completed with the estimate and the commands.

#include <deque>
#include <optional>

#include "control/types.hpp"
#include "runtime/controller_stack.hpp"
#include "runtime/frame_adapter.hpp"
#include "runtime/log_row.hpp"
#include "runtime/plant.hpp"
#include "runtime/reference.hpp"

namespace aerowrench::runtime {

// Euler angles (paper) → ZYX roll, pitch, yaw of the URDF body in W.
control::Vec3 euler_world(const control::Vec3& eta_paper);
// A generalized moment in Euler coordinates (paper) → the moment on the body in W.
control::Vec3 moment_world(const control::Vec3& tau_eta, const control::Vec3& eta_paper);

class PeriodLog {
 public:
  // Starts the row of t_s [s]: the true state, the reference and the true unknown wrench of the
  // period that ended at t_s (none in the first period), the rotors, servos and tool point.
  void begin(double t_s, const BodyStateWorld& truth, const BodyStatePaper& truth_paper,
             const ReferenceWorld& reference, const std::optional<control::Vec6>& truth_last_period,
             Plant& plant);
  // Completes the oldest open row with its response and returns it.
  LogRow complete(const ControlResponse& response);

 private:
  std::deque<LogRow> pending_;
};

}  // namespace aerowrench::runtime
