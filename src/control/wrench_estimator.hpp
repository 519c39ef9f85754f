#pragma once
// The momentum-based estimator of external wrench and unmodeled dynamics, Section 4 of the
// paper: r = [f̂_u; τ̂_u] follows the unknown wrench w = [f_u; τ_u] of (4) through
// G_i(s) = ω_n,i² / (s² + 2ζ_i ω_n,i s + ω_n,i²), (10)–(11), with k1 = 2ζω_n, k1 k2 = ω_n² (13).
// f̂_u is in Σi (z down) [N]; τ̂_u is in Euler-angle coordinates like τ_u in (4b) [N m].
//
// Continuous form. With the generalized momentum q = [m ṗ; M(η)η̇] of (7) and the known part
// of its rate (9), β = [−u R(η)i3 + m g; Q(η)ᵀτ_b + C(η, η̇)ᵀη̇], (12) is, per component,
//   ẋ = r + β,   ṙ = k1(−r + k2(q − x)),                        x(0) = q(0), r(0) = 0.
// x(0) = q(0) replaces the paper's "q(0) = 0 before take-off" (docs/design.md "Paper pitfalls",
// item 4): the estimator may start anywhere at rest without a transient. With e = q − x and
// q̇ = β + w (9),
//   ė = w − r,   ṙ = k1(k2 e − r)        ⇒   r̈ + k1 ṙ + k1 k2 r = k1 k2 w,   (13)
// so r = G(s) w, and w itself is never needed: only q and β are.
//
// Discretization (period T). Samples t_k = kT carry η_k, η̇_k, ṗ_k and the command (u, τ_b)
// that was HELD over (t_{k−1}, t_k] (the last command the controller issued; with a compute
// delay, the one the vehicle was acting on). Over that interval the estimator knows the
// momentum change Δq = q_k − q_{k−1} exactly and the impulse J = ∫β dt by quadrature:
//   ∫R i3 dt  ≈ T/2 (b_{k−1} + b_k) + T²/12 (ḃ_{k−1} − ḃ_k),  b = R i3, ḃ = R (ω_b × i3)  (2b)
//   ∫Qᵀ dt    ≈ T/2 (Q_{k−1} + Q_k)ᵀ + T²/12 (Q̇_{k−1} − Q̇_k)ᵀ
//   ∫Cᵀη̇ dt  ≈ T/2 (c_{k−1} + c_k),  c = C(η, η̇)ᵀη̇
// (the corrected trapezoidal rule, error O(T⁵) per interval, where the integrand's derivative
// is known from η̇; the plain trapezoidal rule, O(T³), for Cᵀη̇, whose derivative needs η̈).
// Then w̄_k = (Δq − J)/T is the mean of w over the interval, and the state z = [e; r] advances
// exactly for that held input:
//   z_k = Φ z_{k−1} + Γ w̄_k,   [Φ Γ; 0 1] = exp([A B; 0 0] T),  A = [0 −1; k1k2 −k1], B = [1; 0],
// which is (12) driven by inputs consistent with the samples (q̇ − β constant on each interval).
// Why this is G(s) at the samples: the map w̄ → r is the step-invariant (zero-order-hold)
// equivalent of G, so r_k equals the continuous response of G at t_k to the staircase of
// interval means of w — exactly so for w constant on each interval (a step at a sample
// instant: r_k is the sampled step response, with no extra delay; a constant w is recovered
// exactly, Corollary 1). For a smooth w the staircase differs from w by a zero-mean sawtooth
// per interval, and the error at the samples is ≈ (T²/12)(G ẅ)(t_k), at most
// (T²/12) max|ẅ| ∫|g| dt (g the impulse response of G; ∫|g| = 1 for ζ ≥ 1). The quadrature
// adds (T²/12)|c̈| (the trapezoid on Cᵀη̇) and O(T⁴) (the corrected terms) to w̄.
// Φ, Γ are computed once in the constructor (Eigen's matrix exponential); update() is a
// handful of fixed-size operations, with no allocation.
//
// Invalid samples. If an input is not finite, update() keeps the state and the estimate, flags
// last_input_valid() = false and returns the previous estimate. The next valid sample bridges
// the gap of n missed periods: Δq and J over nT (J by the same quadrature with T → nT, the
// command of that sample assumed held throughout), then n + 1 steps of Φ, Γ with the mean w̄.
// Before reset() (or after a reset() with an invalid input) the first valid update() resets
// the estimator at that sample and returns zero.

#include <string_view>

#include "control/nominal_model.hpp"
#include "control/types.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {

// Bandwidth of (11) per component of r = [f̂_u (x, y, z); τ̂_u (φ, θ, ψ)].
struct EstimatorParams {
  Vec6 natural_frequency_radps = Vec6::Constant(7.0);  // ω_n,i, Section 7.1 [rad/s]
  Vec6 damping_ratio = Vec6::Constant(1.0);            // ζ_i, Section 7.1

  // Throws check::ParameterError naming `prefix`.field[i], its value and the allowed range (> 0).
  void validate(std::string_view prefix = "estimator") const;

  // Gains of (12) from (11): k1 = 2ζω_n [1/s], k2 = ω_n²/k1 [1/s] (docs/design.md "Paper pitfalls",
  // item 5).
  Vec6 k1_per_s() const;
  Vec6 k2_per_s() const;
};

// One sample, in the paper's frames (Σi z down, Σb z down).
struct EstimatorInput {
  Vec3 eta_rad = Vec3::Zero();          // η = [φ θ ψ] at t_k
  Vec3 eta_dot_radps = Vec3::Zero();    // η̇ at t_k
  Vec3 p_dot_I_mps = Vec3::Zero();      // ṗ in Σi at t_k
  double thrust_cmd_N = 0.0;            // u held over (t_{k−1}, t_k] (commanded, not measured)
  Vec3 torque_cmd_B_Nm = Vec3::Zero();  // τ_b held over (t_{k−1}, t_k] (commanded)
};

// Exact discretization of one component of (12) for the held mean w̄ (see the file comment):
// z_k = transition z_{k−1} + input_gain w̄_k, z = [e; r] with e = q − x.
struct EstimatorComponentDiscretization {
  Eigen::Matrix2d transition;  // Φ
  Eigen::Vector2d input_gain;  // Γ
};
EstimatorComponentDiscretization discretize_estimator_component(double natural_frequency_radps,
                                                                double damping_ratio,
                                                                double period_s);

// The filter G(s) of (11) as (12) discretizes it, all six components: z = [e; r] advances as
// z_k = Φ z_{k−1} + Γ w̄_k for a mean w̄ held over the period. The estimator feeds it the mean of
// w over each period; the metrics feed it the true unknown wrench (what an exact implementation
// of (12) would estimate, experiment/metrics.hpp).
class EstimatorFilter {
 public:
  // Discretizes each component for period_s [s] (parameters validated by the caller).
  EstimatorFilter(const EstimatorParams& params, double period_s);

  void reset();                              // z = 0
  const Vec6& step(const Vec6& w_mean);      // one period; returns r
  const Vec6& output() const { return r_; }  // r

 private:
  // Φ = [phi11 phi12; phi21 phi22], Γ = [gamma1; gamma2] per component.
  Vec6 phi11_, phi12_, phi21_, phi22_, gamma1_, gamma2_;
  Vec6 e_ = Vec6::Zero();  // q − x
  Vec6 r_ = Vec6::Zero();  // the estimate
};

class WrenchEstimator {
 public:
  // The factorization of C(η, η̇) used in the Cᵀη̇ term of (9). The default satisfies (8);
  // euler_coriolis_matrix_as_printed may be passed only to demonstrate the paper's misprint.
  using CoriolisMatrixFn = control::CoriolisMatrixFn;

  // Validates nominal and params and requires 0 < period_s and ω_n,i period_s < π (below the
  // Nyquist frequency); throws check::ParameterError. Not reset: see the file comment.
  WrenchEstimator(const VehicleParams& nominal, const EstimatorParams& params, double period_s,
                  CoriolisMatrixFn coriolis = &euler_coriolis_matrix);

  // Starts at rest at this sample: x = q(at_rest), r = 0 (its command is not used).
  void reset(const EstimatorInput& at_rest);

  // One control period: the sample at t_k (command held over (t_{k−1}, t_k]); returns r(t_k)
  // = [f̂_u Σi [N]; τ̂_u Euler coordinates [N m]], (12).
  const Vec6& update(const EstimatorInput& sample);

  const Vec6& estimate() const { return filter_.output(); }
  Vec3 force_I_N() const { return estimate().head<3>(); }   // f̂_u in Σi [N]
  Vec3 moment_N_m() const { return estimate().tail<3>(); }  // τ̂_u in Euler coordinates [N m]
  bool last_input_valid() const { return last_input_valid_; }
  bool initialized() const { return initialized_; }

  double period_s() const { return period_s_; }
  const EstimatorParams& params() const { return params_; }
  const VehicleParams& nominal() const { return nominal_; }

 private:
  // What the quadrature needs from one sample.
  struct SampleTerms {
    Vec6 momentum = Vec6::Zero();            // q of (7)
    Vec3 thrust_axis_I = Vec3::Zero();       // b = R i3
    Vec3 thrust_axis_rate_I = Vec3::Zero();  // ḃ = R(ω_b × i3)
    Mat3 Q = Mat3::Identity();
    Mat3 Q_dot = Mat3::Zero();
    Vec3 coriolis_term = Vec3::Zero();  // C(η, η̇)ᵀη̇
  };
  SampleTerms terms_of(const EstimatorInput& sample) const;

  VehicleParams nominal_;
  EstimatorParams params_;
  double period_s_;
  CoriolisMatrixFn coriolis_;
  EstimatorFilter filter_;
  SampleTerms previous_;
  int missed_periods_ = 0;
  bool initialized_ = false;
  bool last_input_valid_ = true;
};

}  // namespace aerowrench::control
