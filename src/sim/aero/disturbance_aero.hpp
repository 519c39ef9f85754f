#pragma once
// The aerodynamic disturbance: the vehicle's body and rotor drag (disturbance_drag.hpp) in the
// sum of all air flows of the scene (wind, fans; none = still air, where drag still opposes the
// vehicle's own motion). One object per vehicle, so that quadratic drag sees the total relative
// velocity once, rather than once per flow.
//
// Case study C of the paper (Section 7.2.3) with the defaults: fan (FanJetParams defaults, a
// 40 cm fan at 1.1 m blowing along world +x at 5.2 m/s), the vehicle hovering level at the fan's
// height, its nearest rotor disc 20 cm from the fan ("at a distance of about 20 cm from the
// aerial vehicle"; the centre-to-fan reading would put the rotors inside the fan): COM
// 0.20 + 0.21 + 0.128 = 0.538 m downstream, rotors at 404 rad/s (hover of 1.2 kg at the paper's
// ρ_u). Force ≈ 0.81 N along +x: rotor drag ≈ 0.48 N (rotors 1 and 3 in the jet core, 2 and 4
// at its edge) + body drag ≈ 0.33 N. The paper's estimate in front of the fan is ≈ 0.8 N.
// Checked in test/sim/aero/disturbance_aero_test.cpp.

#include <span>
#include <string_view>

#include "sim/aero/air_flow.hpp"
#include "sim/aero/disturbance.hpp"
#include "sim/aero/disturbance_drag.hpp"

namespace aerowrench::sim {

struct AeroDragParams {
  bool body_drag_enabled = true;
  BodyDragParams body;
  bool rotor_drag_enabled = true;
  RotorDragParams rotor;

  // Throws std::invalid_argument naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "aero") const;
};

class AerodynamicDisturbance final : public Disturbance {
 public:
  // Validates `params`; takes the flows (their random streams included).
  AerodynamicDisturbance(const AeroDragParams& params, CombinedAirFlow air);

  // Advances the flows to t_s, then sums body and rotor drag. rotor_speeds_radps must have one
  // entry per rotor when rotor drag is enabled (std::invalid_argument otherwise).
  Wrench wrench(double t_s, const VehicleState& state,
                std::span<const double> rotor_speeds_radps) override;

  // The two parts of the last wrench() (for logs).
  const Wrench& last_body_drag() const { return last_body_; }
  const Wrench& last_rotor_drag() const { return last_rotor_; }
  const CombinedAirFlow& air() const { return air_; }

 private:
  AeroDragParams params_;
  BodyDrag body_;
  RotorDrag rotor_;
  CombinedAirFlow air_;
  Wrench last_body_;
  Wrench last_rotor_;
};

}  // namespace aerowrench::sim
