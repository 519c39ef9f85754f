#pragma once
// Rotor mixer: the inverse of (3), with saturation. Rotor layout (docs/design.md "Paper pitfalls",
// item 6): rotor 1 back, 2 left, 3 front, 4 right at l from the centre; in the paper's body frame
// (x forward, y right, z down) r1 = (−l,0,0), r2 = (0,−l,0), r3 = (l,0,0), r4 = (0,l,0). Rotors
// 1 and 3 spin counter-clockwise seen from above (reaction torque +c w² about z_b down), 2 and 4
// clockwise. With s_i = w_i² [rad²/s²], (3) reads
//   u  = ρ_u (s1 + s2 + s3 + s4)        (3a)
//   τφ = l ρ_u (s2 − s4)                (3b)
//   τθ = l ρ_u (s3 − s1)                (3c)
//   τψ = c (s1 − s2 + s3 − s4)          (3d)
// and its inverse, s = t·1 + d_rp + d_y with t = u/(4ρ_u) and
//   d_rp = [−τθ, τφ, τθ, −τφ]ᵀ/(2lρ_u),   d_y = τψ/(4c) [1, −1, 1, −1]ᵀ.
//
// Saturation (s_i must lie in [w_min², w_max²]): the request is split into its thrust, roll/pitch
// and yaw parts and each is kept as far as the limits allow, in a priority order:
//  - thrust_roll_pitch_yaw (default): t is clamped into [w_min², w_max²] (thrust is given up only
//    if it alone is infeasible); then the roll/pitch part is scaled by the largest α ∈ [0, 1]
//    that fits around t (roll and pitch scaled together, so the torque keeps its direction);
//    then the yaw part by the largest β ∈ [0, 1] that fits. Yaw goes first, then roll/pitch,
//    thrust last.
//  - roll_pitch_thrust_yaw: roll/pitch is scaled only if it does not fit in the speed range at
//    all; the collective t is then moved (by the least amount) so that it fits; then yaw as
//    above. This keeps attitude authority at the cost of thrust near the limits.
// The report gives what was requested, what (3) yields from the returned speeds, and the
// difference per component (u, τφ, τθ, τψ).

#include <array>
#include <string_view>

#include "control/types.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {

struct RotorLimits {
  double min_speed_radps = 0.0;    // w_min [rad/s], >= 0
  double max_speed_radps = 838.0;  // w_max [rad/s], > w_min (RotorS Pelican maximum)

  // Throws check::ParameterError naming `prefix`.field, its value and the allowed range.
  void validate(std::string_view prefix = "rotor_limits") const;
};

enum class MixerPriority { thrust_roll_pitch_yaw, roll_pitch_thrust_yaw };

// Wrench ordering used by the mixer: [u τφ τθ τψ] in [N, N m, N m, N m], body frame z down.
struct MixerReport {
  bool saturated = false;                // some part of the request was given up
  std::array<bool, 4> rotor_at_limit{};  // rotor i+1 at w_min or w_max after allocation
  bool input_invalid = false;            // request not finite: all rotors at w_min
  Vec4 requested = Vec4::Zero();         // [u τφ τθ τψ] asked for
  Vec4 achieved = Vec4::Zero();          // (3) of the returned speeds
  Vec4 given_up = Vec4::Zero();          // requested − achieved
};

struct MixerOutput {
  Vec4 rotor_speeds_radps = Vec4::Zero();  // w_1..w_4 [rad/s], within the limits
  MixerReport report;
};

class RotorMixer {
 public:
  // Uses arm_length_m, thrust_coeff_Ns2 and drag_coeff_Nms2 of `vehicle`. Validates both.
  RotorMixer(const VehicleParams& vehicle, const RotorLimits& limits,
             MixerPriority priority = MixerPriority::thrust_roll_pitch_yaw);

  // Inverse of (3) with the saturation policy above. No allocation.
  MixerOutput mix(double thrust_N, const Vec3& torque_B_Nm) const;

  // (3): rotor speeds [rad/s] → [u τφ τθ τψ].
  Vec4 wrench_from_speeds(const Vec4& rotor_speeds_radps) const;

  const RotorLimits& limits() const { return limits_; }
  MixerPriority priority() const { return priority_; }

 private:
  double arm_length_m_;
  double thrust_coeff_Ns2_;
  double drag_coeff_Nms2_;
  RotorLimits limits_;
  MixerPriority priority_;
};

// (3) as a free function: rotor speeds [rad/s] → [u τφ τθ τψ] for the given vehicle constants.
Vec4 wrench_from_rotor_speeds(const Vec4& rotor_speeds_radps, const VehicleParams& vehicle);

}  // namespace aerowrench::control
