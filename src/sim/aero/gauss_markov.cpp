#include "sim/aero/gauss_markov.hpp"

#include <cmath>

#include "check/parameter_check.hpp"

namespace aerowrench::sim {

GaussMarkovProcess::GaussMarkovProcess(double sigma, double correlation_time_s, Rng& rng)
    : sigma_(sigma), tau_s_(correlation_time_s) {
  check::require_non_negative("gauss_markov.sigma", sigma);
  check::require_positive("gauss_markov.correlation_time_s", correlation_time_s);
  x_ = sigma_ * rng.normal();
}

void GaussMarkovProcess::advance(double dt_s, Rng& rng) {
  check::require_non_negative("gauss_markov.advance dt_s", dt_s);
  if (dt_s == 0.0) {
    return;
  }
  if (dt_s != cached_dt_s_) {
    const double r = dt_s / tau_s_;
    a_ = std::exp(-r);
    b_ = sigma_ * std::sqrt(-std::expm1(-2.0 * r));  // σ √(1 − e^{−2Δt/τ})
    cached_dt_s_ = dt_s;
  }
  x_ = a_ * x_ + b_ * rng.normal();
}

}  // namespace aerowrench::sim
