#pragma once
// The log rows of a run (log_row.hpp): the state half of period k's row is taken at t_k; the
// row waits until the controller's response to request k arrives (d periods later with a compute
// delay d) and is completed with the estimate and the commands, and with the energy balance of
// (20) (docs/passivity.md), whose residual bridges the rows in the order they complete.

#include <deque>
#include <optional>

#include "control/euler_kinematics.hpp"
#include "control/passivity_accounting.hpp"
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

// moment_world of several moments at one attitude: R_I_B Q⁻ᵀ built once (Q⁻¹ of (1c) in closed
// form), from trig = control::EulerTrig(η).
class WorldMoments {
 public:
  explicit WorldMoments(const control::EulerTrig& trig);
  control::Vec3 operator()(const control::Vec3& tau_eta) const;  // τ_η = Qᵀ τ_B → τ_W

 private:
  control::Mat3 R_I_B_Q_inverse_transpose_;
};

class PeriodLog {
 public:
  // params: the controller's gains and nominal m, I_b (control::passivity_params); period_s: T
  // [s].
  PeriodLog(const control::PassivityParams& params, double period_s);

  // Starts the row of t_s [s]: the true state, the reference and the true unknown wrench of the
  // period that ended at t_s (none in the first period) and its physical split (none without
  // CoSimulationConfig::physical_wrench), the rotors, servos and tool point. eta_trig:
  // control::EulerTrig(truth_paper.eta_rad).
  void begin(double t_s, const BodyStateWorld& truth, const BodyStatePaper& truth_paper,
             const control::EulerTrig& eta_trig, const ReferenceWorld& reference,
             const std::optional<control::Vec6>& truth_last_period,
             const std::optional<WrenchSplit>& physical_last_period, Plant& plant);
  // Completes the oldest open row with its response and returns it.
  LogRow complete(const ControlResponse& response);

 private:
  struct Pending {
    LogRow row;
    BodyStatePaper truth;              // the true state at t_k, paper frames
    control::EulerTrig eta_trig;       // control::EulerTrig(truth.eta_rad)
    WorldMoments to_world;             // at truth.eta_rad
    control::FlatReference reference;  // p_d, ṗ_d at t_k, paper frames (the rest unused)
  };
  std::deque<Pending> pending_;
  control::PassivityParams params_;
  double period_s_;
  std::optional<control::PassivityTerms> previous_;  // of the last completed row
};

}  // namespace aerowrench::runtime
