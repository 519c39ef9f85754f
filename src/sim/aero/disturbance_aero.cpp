#include "sim/aero/disturbance_aero.hpp"

#include <string>
#include <utility>

namespace aerowrench::sim {
namespace {

const AeroDragParams& validated(const AeroDragParams& p) {
  p.validate();
  return p;
}

}  // namespace

void AeroDragParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  body.validate(p + ".body");
  rotor.validate(p + ".rotor");
}

AerodynamicDisturbance::AerodynamicDisturbance(const AeroDragParams& params, CombinedAirFlow air)
    : params_(validated(params)), body_(params.body), rotor_(params.rotor), air_(std::move(air)) {}

Wrench AerodynamicDisturbance::wrench(double t_s, const VehicleState& state,
                                      std::span<const double> rotor_speeds_radps) {
  air_.advance_to(t_s);
  last_body_ = params_.body_drag_enabled ? body_.wrench(state, air_) : Wrench{};
  last_rotor_ =
      params_.rotor_drag_enabled ? rotor_.wrench(state, rotor_speeds_radps, air_) : Wrench{};
  return last_body_ + last_rotor_;
}

}  // namespace aerowrench::sim
