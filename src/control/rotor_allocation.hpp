#pragma once
// General multirotor control allocation: (3) generalised to N rotors of any position, thrust
// axis and spin, and its inverse with the saturation priorities of RotorMixer. Paper body frame
// Σb (x forward, y right, z down); positions about the controller's reference point.
//
// Rotor i with s_i = w_i² [rad²/s²] applies f_i = ρ_i s_i a_i and m_i = r_i × f_i − σ_i c_i s_i a_i
// (σ_i = spin_sign). The controller commands only u = −e_zᵀ Σ f_i and τ = Σ m_i:
//   [u τφ τθ τψ]ᵀ = B s   (B 4×N; for the "+" Pelican exactly (3a)-(3d))
// The lateral force e_xᵀ Σ f_i, e_yᵀ Σ f_i of tilted rotors is parasitic: reported, not controlled.
//
// Inverse: with B⁺ the Moore–Penrose pseudo-inverse (once, at construction), the request splits
// into s = t g + α p + β q, g = B⁺e_1 [rad²/s² per N], p = B⁺[0 τφ τθ 0]ᵀ, q = B⁺[0 0 0 τψ]ᵀ, and
// t [N], α, β ∈ [0, 1] are chosen in a priority order under s_min,i <= s_i <= s_max,i:
//  - thrust_roll_pitch_yaw: t = u clamped to the t for which t g alone fits; then the largest α
//    for which some β ∈ [0, 1] fits (yaw may make room for roll/pitch); then the largest β.
//  - roll_pitch_thrust_yaw: the largest α for which some t fits with β = 0; then the t nearest u
//    for which some β ∈ [0, 1] fits; then the largest β.
// Each step is a 1- or 2-variable LP over the 2N box half-planes, solved exactly by eliminating
// the second variable (Fourier–Motzkin: every lower bound <= every upper bound), no iteration.
// For the "+" Pelican this is RotorMixer's closed form, to rounding.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "check/parameter_check.hpp"
#include "control/rotor_mixer.hpp"
#include "control/types.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {

inline constexpr int kMaxRotors = 16;

// Per-rotor vectors and the allocation matrices: fixed maximum size, so mix() never allocates.
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;
using EffectivenessMatrix = Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, kMaxRotors>;
using FullEffectivenessMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRotors>;
using AllocationMatrix = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;

// One rotor as the controller knows it, in Σb about the reference point (the vehicle base origin).
struct RotorGeometry {
  std::string name;                     // e.g. the URDF link; used in messages
  Vec3 position_B_m = Vec3::Zero();     // r_i: hub position [m]
  Vec3 thrust_axis_B = Vec3(0, 0, -1);  // a_i: direction of the thrust on the body (normalised)
  double spin_sign = 1.0;               // σ_i: +1 if the propeller's ω is along a_i, else −1
  double thrust_coeff_Ns2 = 1.8e-5;     // ρ_i [N s²/rad²], > 0
  double drag_coeff_Nms2 = 8.0e-7;      // c_i [N m s²/rad²], >= 0
  double min_speed_radps = 0.0;         // w_min,i [rad/s], >= 0
  double max_speed_radps = 838.0;       // w_max,i [rad/s], > w_min,i, finite

  // Throws check::ParameterError naming `prefix` (name).field: finite position, finite non-zero
  // axis, σ = ±1, ρ > 0, c >= 0, 0 <= w_min < w_max < ∞.
  void validate(std::string_view prefix) const;
};

// A layout the allocation cannot use; the message names the rotors concerned.
class RotorLayoutError : public check::ParameterError {
 public:
  using check::ParameterError::ParameterError;
};

// Wrench ordering as MixerReport: [u τφ τθ τψ] in [N, N m, N m, N m], Σb.
struct AllocationReport {
  bool saturated = false;                         // some part of the request was given up
  std::array<bool, kMaxRotors> rotor_at_limit{};  // rotor i+1 at w_min or w_max (i < N)
  bool input_invalid = false;                     // request not finite: all rotors at w_min
  Vec4 requested = Vec4::Zero();                  // [u τφ τθ τψ] asked for
  Vec4 achieved = Vec4::Zero();                   // B s of the returned speeds
  Vec4 given_up = Vec4::Zero();                   // requested − achieved
  Eigen::Vector2d lateral_force_B_N = Eigen::Vector2d::Zero();  // e_x, e_y of Σ f_i, uncontrolled
  double thrust_scale_N = 0.0;                                  // t kept [N]
  double roll_pitch_scale = 0.0;                                // α
  double yaw_scale = 0.0;                                       // β
};

struct AllocationOutput {
  RotorVector rotor_speeds_radps;  // w_1..w_N [rad/s], within each rotor's limits
  AllocationReport report;
};

class RotorAllocation {
 public:
  // Validates each rotor (4 <= N <= kMaxRotors) and that B has rank 4 (see check_rotor_layout
  // (a)); throws check::ParameterError / RotorLayoutError. Thrust axes are stored normalised.
  explicit RotorAllocation(std::vector<RotorGeometry> rotors,
                           MixerPriority priority = MixerPriority::thrust_roll_pitch_yaw);

  // Inverse of (3) generalised, with the saturation priority above. No heap allocation.
  AllocationOutput mix(double thrust_N, const Vec3& torque_B_Nm) const;

  // (3) generalised: rotor speeds [rad/s] (size N, else std::invalid_argument) → [u τφ τθ τψ] = B
  // s.
  Vec4 wrench_from_speeds(const RotorVector& rotor_speeds_radps) const;
  // [Σ f_i [N]; Σ m_i [N m]] in Σb: the full 6-D wrench, lateral force included.
  Vec6 full_wrench_from_speeds(const RotorVector& rotor_speeds_radps) const;

  int rotor_count() const { return static_cast<int>(rotors_.size()); }
  const std::vector<RotorGeometry>& rotors() const { return rotors_; }
  const EffectivenessMatrix& effectiveness() const { return B_; }                // B, 4×N
  const FullEffectivenessMatrix& full_effectiveness() const { return B_full_; }  // 6×N
  const AllocationMatrix& pseudo_inverse() const { return B_pinv_; }             // B⁺, N×4
  MixerPriority priority() const { return priority_; }

 private:
  std::vector<RotorGeometry> rotors_;
  MixerPriority priority_;
  FullEffectivenessMatrix B_full_;
  EffectivenessMatrix B_;
  AllocationMatrix B_pinv_;
  RotorVector thrust_direction_;  // g = B⁺e_1 [rad²/s² / N]
  RotorVector s_min_, s_max_;     // w_min,i², w_max,i² [rad²/s²]
};

// Thresholds of check_rotor_layout ((a) also in the constructor).
inline constexpr double kLayoutRankTolerance = 1e-6;     // σ_min/σ_max of row-normalised B
inline constexpr double kLayoutMomentMargin = 0.05;      // δ as a fraction of the vehicle's scale
inline constexpr double kLayoutMaxHoverImbalance = 1.5;  // max/min rotor thrust at hover

// Refuses a layout the allocation cannot fly, throwing RotorLayoutError that names the rotors:
//  (a) rank: B, each row scaled to unit norm (rows carry different units), must have
//      σ_min/σ_max >= kLayoutRankTolerance. Else the left null vectors say which wrench
//      component cannot be produced ("no roll moment", "no independent yaw moment: tied to
//      thrust"), with the likely cause: all spins equal, hubs coincident or collinear.
//  (c) balance: at hover (s = B⁺[u_h 0 0 0]ᵀ) the largest over the smallest rotor thrust ρ_i s_i
//      must be <= kLayoutMaxHoverImbalance (the signature of spins that do not cancel yaw, or
//      of a rotor order/position that does not match the layout); names the most and least
//      loaded rotors and their share of the hover thrust.
//  (b) margin: mix(u_h, 0) must not saturate, nor mix(u_h, ±δ e_k) for roll, pitch and yaw with
//      δ_rp = kLayoutMomentMargin · u_h · mean ‖r_i‖ and δ_yaw = kLayoutMomentMargin · Σ |m_i,z|
//      at hover (for upright rotors the sum of the reaction torques c_i s_i); names the rotors
//      out of their limits and the speed they would need.
// Checked in the order (a), (c), (b). Also validates each rotor and u_h > 0.
void check_rotor_layout(const std::vector<RotorGeometry>& rotors, double hover_thrust_N);

// The "+" layout of RotorMixer (rotor 1 back, 2 left, 3 front, 4 right at arm_length_m, spins
// +, −, +, −, upright), named rotor_1..rotor_4, with `vehicle`'s ρ, c and `limits`.
std::vector<RotorGeometry> plus_quad_rotors(const VehicleParams& vehicle,
                                            const RotorLimits& limits);

}  // namespace aerowrench::control
