#pragma once
// Band-limited noise: the first-order Gauss–Markov (Ornstein–Uhlenbeck) process
//   dx = −x/τ dt + σ √(2/τ) dW,
// stationary N(0, σ²), autocorrelation E[x(t) x(t+Δ)] = σ² e^{−|Δ|/τ}, one-sided power spectral
// density (2σ²τ/π) / (1 + ω²τ²) in ω [rad/s] (a first-order low-pass, corner 1/τ).
// It starts in its stationary distribution and is advanced with the exact discretization
//   x⁺ = a x + σ √(1 − a²) n,  a = e^{−Δt/τ},  n ~ N(0, 1),
// valid for any step Δt >= 0 (so variable steps give the same statistics).

#include "sim/random.hpp"

namespace aerowrench::sim {

class GaussMarkovProcess {
 public:
  // sigma >= 0 [unit of x], correlation_time_s τ > 0 [s]; draws x(0) ~ N(0, σ²) from rng.
  // Throws std::invalid_argument for values outside these ranges.
  GaussMarkovProcess(double sigma, double correlation_time_s, Rng& rng);

  double value() const { return x_; }
  double sigma() const { return sigma_; }
  double correlation_time_s() const { return tau_s_; }

  // Advances by dt_s >= 0 [s], drawing one normal from rng when dt_s > 0.
  void advance(double dt_s, Rng& rng);

 private:
  double sigma_;
  double tau_s_;
  double x_ = 0.0;
  double cached_dt_s_ = -1.0;  // step of the cached coefficients
  double a_ = 0.0;             // e^{−Δt/τ}
  double b_ = 0.0;             // σ √(1 − a²)
};

}  // namespace aerowrench::sim
