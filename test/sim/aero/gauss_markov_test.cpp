#include "sim/aero/gauss_markov.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/statistics.hpp"

namespace aerowrench::sim {
namespace {

using test::sample_autocorrelation;
using test::sample_mean;
using test::sample_variance;

// σ = 0.7, τ = 0.5 s sampled every 0.05 s, 10⁶ samples (5·10⁴ s, 10⁵ correlation times).
// Standard errors: variance ≈ σ² √(2τ/(N h)) = 0.45% relative, autocorrelation ≈ 0.005.
TEST(GaussMarkovProcess, VarianceAndAutocorrelationMatch) {
  Rng rng(11);
  constexpr double kSigma = 0.7;
  constexpr double kTau = 0.5;
  constexpr double kStep = 0.05;
  GaussMarkovProcess x(kSigma, kTau, rng);
  std::vector<double> samples(1'000'000);
  for (double& s : samples) {
    x.advance(kStep, rng);
    s = x.value();
  }
  EXPECT_NEAR(sample_mean(samples), 0.0, 0.01);
  EXPECT_NEAR(sample_variance(samples), kSigma * kSigma, 0.03 * kSigma * kSigma);
  for (const std::size_t lag : {5u, 10u, 20u}) {  // τ/2, τ, 2τ
    EXPECT_NEAR(sample_autocorrelation(samples, lag),
                std::exp(-static_cast<double>(lag) * kStep / kTau), 0.025)
        << "lag " << lag;
  }
}

// The discretization is exact: one step of τ gives correlation e⁻¹ as well as ten of τ/10.
// 2·10⁵ samples, standard error of the correlation ≈ 0.002.
TEST(GaussMarkovProcess, ExactForCoarseAndVariableSteps) {
  Rng rng(12);
  GaussMarkovProcess coarse(1.0, 0.2, rng);
  GaussMarkovProcess variable(1.0, 0.2, rng);
  std::vector<double> a(200'000);
  std::vector<double> b(200'000);
  for (std::size_t i = 0; i < a.size(); ++i) {
    coarse.advance(0.2, rng);
    a[i] = coarse.value();
    for (const double h : {0.01, 0.07, 0.12}) {  // sums to 0.2
      variable.advance(h, rng);
    }
    b[i] = variable.value();
  }
  EXPECT_NEAR(sample_autocorrelation(a, 1), std::exp(-1.0), 0.01);
  EXPECT_NEAR(sample_autocorrelation(b, 1), std::exp(-1.0), 0.01);
  EXPECT_NEAR(sample_variance(a), 1.0, 0.02);
  EXPECT_NEAR(sample_variance(b), 1.0, 0.02);
}

TEST(GaussMarkovProcess, ZeroStepAndZeroSigma) {
  Rng rng(3);
  GaussMarkovProcess x(1.0, 1.0, rng);
  const double before = x.value();
  const Rng rng_before = rng;
  x.advance(0.0, rng);
  EXPECT_EQ(x.value(), before);
  EXPECT_TRUE(rng == rng_before);  // no draw
  GaussMarkovProcess silent(0.0, 1.0, rng);
  silent.advance(0.3, rng);
  EXPECT_EQ(silent.value(), 0.0);
}

TEST(GaussMarkovProcess, RejectsBadArguments) {
  Rng rng(3);
  EXPECT_THROW(GaussMarkovProcess(-1.0, 1.0, rng), std::invalid_argument);
  EXPECT_THROW(GaussMarkovProcess(1.0, 0.0, rng), std::invalid_argument);
  GaussMarkovProcess x(1.0, 1.0, rng);
  EXPECT_THROW(x.advance(-1e-3, rng), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
