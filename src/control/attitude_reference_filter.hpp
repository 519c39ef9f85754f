#pragma once
// The second-order low-pass filter on the attitude reference that Section 5 asks for after (21):
// it turns the raw (φ_d, θ_d) of the inversion of (16) (and ψ_d) into a smooth η_d with its
// derivatives η̇_d, η̈_d, which (14)–(15) need. Per axis, with raw input r:
//   ẍ = ω_n² (r − x) − 2ζω_n ẋ,   i.e.  ż = A z + B r,  z = [x ẋ]ᵀ,
//   A = [0 1; −ω_n² −2ζω_n],  B = [0 ω_n²]ᵀ.
// Discretization: exact for an input held over each control period T (zero-order hold),
//   z_{k+1} = A_d z_k + B_d r_k,  [A_d B_d; 0 1] = exp([A B; 0 0] T),
// computed once at construction (Eigen's matrix exponential). So at every sample the filter
// state equals the continuous filter driven by the held raw reference, for any ω_n T.
//
// update(r_k) returns the state at t_k, z_k, as η_d and η̇_d, and η̈_d = ω_n²(r_k − x_k) −
// 2ζω_n ẋ_k, the filter's acceleration just after t_k (input r_k applied); then it advances the
// state to t_{k+1}. A step in r therefore shows at once in η̈_d, after one period in η_d.
//
// Yaw. If yaw_from_planner (default), ψ_d, ψ̇_d, ψ̈_d pass through from the planner, which is
// smooth and has exact derivatives (filtering would only add lag). Otherwise ψ_d is filtered like
// the other axes, with the raw ψ_d unwrapped to the filter state (r = x + wrap(ψ_raw − x)), so a
// reference crossing ±π is not seen as a 2π step; the yaw state is kept in (−π, π] by shifting
// it by 2π, which the linear filter does not notice. Output ψ_d is always in (−π, π].
//
// No allocation; the filter is a small value type (copy it to evaluate a step without
// committing it).

#include "control/controller_params.hpp"
#include "control/types.hpp"

namespace aerowrench::control {

struct AttitudeReference {
  Vec3 eta_d_rad = Vec3::Zero();          // η_d
  Vec3 eta_dot_d_radps = Vec3::Zero();    // η̇_d
  Vec3 eta_ddot_d_radps2 = Vec3::Zero();  // η̈_d
};

class AttitudeReferenceFilter {
 public:
  // Throws check::ParameterError if params or period_s (> 0, finite) are invalid. Starts at
  // rest at 0.
  AttitudeReferenceFilter(const AttitudeReferenceFilterParams& params, double period_s);

  // Start at rest at eta_rad (ψ wrapped into (−π, π]).
  void reset(const Vec3& eta_rad);

  // One control period. eta_raw_rad = (φ_d, θ_d, ψ_d) raw; psi_dot/psi_ddot are the planner's
  // ψ̇_d [rad/s], ψ̈_d [rad/s²], used only if yaw_from_planner. Inputs must be finite.
  AttitudeReference update(const Vec3& eta_raw_rad, double psi_dot_d_radps,
                           double psi_ddot_d_radps2);

  // The state at the next sample (η_d, η̇_d), before its update.
  Vec3 eta_d_rad() const { return x_; }
  Vec3 eta_dot_d_radps() const { return x_dot_; }

  double period_s() const { return period_s_; }
  const AttitudeReferenceFilterParams& params() const { return params_; }
  // Entries of A_d and B_d (for tests and documentation).
  const Eigen::Matrix2d& transition() const { return A_d_; }
  const Eigen::Vector2d& input_gain() const { return B_d_; }

 private:
  AttitudeReferenceFilterParams params_;
  double period_s_;
  Eigen::Matrix2d A_d_;
  Eigen::Vector2d B_d_;
  Vec3 x_ = Vec3::Zero();      // filtered angles [rad]
  Vec3 x_dot_ = Vec3::Zero();  // their rates [rad/s]
};

}  // namespace aerowrench::control
