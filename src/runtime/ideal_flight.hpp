#pragma once
// Closed-loop flight of the controller stack on the ideal rigid body (ideal_plant.hpp): the
// estimator (12), the passivity-based controller (14)–(21) and the rotor allocation (3) run every
// control period T exactly as on the vehicle (runtime/controller_stack.hpp), and the plant is
// integrated over the period with the command held (zero-order hold), d periods late with a
// compute delay d. The rotor speeds become (u, τ_b) through (3) with the nominal rotors
// (ideal rotors: no lag, no mismatch), so allocation saturation reaches the body.
//
// At t_k = kT: the true state is sampled (optionally corrupted by a MeasurementFn, for fault
// tests), the reference is evaluated, the stack computes a command; the plant then advances
// over [t_k, t_{k+1}] under the command computed at k − d (before k = d: hover thrust m g, no
// torque, the command the stack assumes too). No threads, no clock: the result is a function
// of the inputs alone.

#include <functional>
#include <string_view>
#include <vector>

#include "control/passivity_controller.hpp"
#include "runtime/controller_stack.hpp"
#include "runtime/ideal_plant.hpp"

namespace aerowrench::runtime {

struct IdealFlightConfig {
  ControllerStackConfig stack;  // nominal vehicle, gains, estimator, rotor limits, T, delay
  IdealPlantParams plant;       // the true rigid body (default: the nominal Pelican)
  double duration_s = 10.0;     // flown time [s]; rounded to whole control periods

  // Throws std::invalid_argument (check::ParameterError is one) naming the field.
  void validate(std::string_view prefix = "ideal_flight") const;
};

// Planner output at time t [s], paper frames.
using ReferenceFn = std::function<control::FlatReference(double t_s)>;
// Changes what the controller is given at period k (the recorded state stays the true one).
using MeasurementFn = std::function<void(int period_index, BodyStatePaper& measured,
                                         control::FlatReference& reference)>;

struct IdealFlightSample {
  double t_s = 0.0;                  // t_k
  BodyStatePaper state;              // true state at t_k
  control::FlatReference reference;  // reference at t_k (as evaluated, before any corruption)
  ExternalWrench wrench;             // the unknown wrench at t_k
  ControlResponse response;          // what the stack computed at t_k
  control::Vec4 applied = control::Vec4::Zero();  // [u τφ τθ τψ] held over [t_k, t_{k+1}]
};

struct IdealFlightResult {
  std::vector<IdealFlightSample> samples;  // k = 0 … N − 1
  IdealPlantState final_state;             // at t_N = N T
};

// Flies `config` from `initial` (the estimator and controller are reset there) along
// `reference` under `external` (may be empty). `measurement` may be empty.
IdealFlightResult fly_ideal(const IdealFlightConfig& config, const IdealPlantState& initial,
                            const ReferenceFn& reference, const ExternalWrenchFn& external = {},
                            const MeasurementFn& measurement = {});

// Position tracking error ‖p − p_d‖ over the samples with t in [t_begin_s, t_end_s].
struct TrackingError {
  double mean_m = 0.0;
  double max_m = 0.0;
  double rms_m = 0.0;
  int samples = 0;
};
TrackingError position_tracking_error(const IdealFlightResult& result, double t_begin_s,
                                      double t_end_s);

}  // namespace aerowrench::runtime
