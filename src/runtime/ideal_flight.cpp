#include "runtime/ideal_flight.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>
#include <stdexcept>
#include <string>

#include "control/rotor_allocation.hpp"
#include "runtime/co_simulation_config.hpp"

namespace aerowrench::runtime {

void IdealFlightConfig::validate(std::string_view prefix) const {
  const std::string p(prefix);
  stack.nominal.validate(p + ".stack.nominal");
  stack.controller.validate(p + ".stack.controller");
  stack.estimator.validate(p + ".stack.estimator");
  if (stack.rotors.empty()) stack.rotor_limits.validate(p + ".stack.rotor_limits");
  plant.validate(p + ".plant");
  const auto reject = [&](std::string_view field, double value, std::string_view expected) {
    std::ostringstream message;
    message << p << "." << field << " = " << value << ": expected " << expected;
    throw std::invalid_argument(message.str());
  };
  if (!(std::isfinite(stack.period_s) && stack.period_s > 0.0)) {
    reject("stack.period_s", stack.period_s, "a finite value > 0");
  }
  if (stack.delay_periods < 0)
    reject("stack.delay_periods", stack.delay_periods, "an integer >= 0");
  if (!(std::isfinite(duration_s) && duration_s >= stack.period_s)) {
    reject("duration_s", duration_s, "a finite value >= stack.period_s");
  }
  check_run_length(p + ".duration_s", duration_s, stack.period_s);  // periods are an int
}

IdealFlightResult fly_ideal(const IdealFlightConfig& config, const IdealPlantState& initial,
                            const ReferenceFn& reference, const ExternalWrenchFn& external,
                            const MeasurementFn& measurement) {
  config.validate();
  if (!reference) throw std::invalid_argument("ideal_flight: reference function is empty");
  const double T = config.stack.period_s;
  const double hover_thrust_N = config.stack.nominal.mass_kg * config.stack.nominal.gravity_mps2;
  IdealPlant plant(config.plant, initial);
  ControllerStack stack(config.stack, plant.state(), hover_thrust_N);
  const control::RotorAllocation rotors(config.stack.allocation_rotors());

  // Commands waiting to act: the front one acts over the current period (delay line of d).
  std::deque<control::Vec4> pending(static_cast<std::size_t>(config.stack.delay_periods),
                                    control::Vec4(hover_thrust_N, 0.0, 0.0, 0.0));
  const int periods = static_cast<int>(std::lround(config.duration_s / T));
  IdealFlightResult result;
  result.samples.reserve(static_cast<std::size_t>(periods));
  for (int k = 0; k < periods; ++k) {
    IdealFlightSample sample;
    sample.t_s = k * T;
    sample.state = plant.state();
    sample.reference = reference(sample.t_s);
    if (external) sample.wrench = external(plant.time_s(), plant.raw_state());

    ControlRequest request{k, sample.state, sample.reference, std::nullopt};
    if (measurement) measurement(k, request.measured, request.reference);
    sample.response = stack.step(request);

    // Ideal rotors: (3) of the commanded speeds, with the nominal rotors.
    pending.push_back(rotors.wrench_from_speeds(sample.response.rotor_speed_cmd_radps));
    sample.applied = pending.front();
    pending.pop_front();
    plant.advance(sample.applied(0), sample.applied.tail<3>(), T, external);
    result.samples.push_back(sample);
  }
  result.final_state = plant.raw_state();
  return result;
}

TrackingError position_tracking_error(const IdealFlightResult& result, double t_begin_s,
                                      double t_end_s) {
  TrackingError e;
  double sum = 0.0, sum_squares = 0.0;
  for (const IdealFlightSample& s : result.samples) {
    if (s.t_s < t_begin_s || s.t_s > t_end_s) continue;
    const double error = (s.state.p_I_m - s.reference.p_d_I_m).norm();
    sum += error;
    sum_squares += error * error;
    e.max_m = std::max(e.max_m, error);
    ++e.samples;
  }
  if (e.samples > 0) {
    e.mean_m = sum / e.samples;
    e.rms_m = std::sqrt(sum_squares / e.samples);
  }
  return e;
}

}  // namespace aerowrench::runtime
