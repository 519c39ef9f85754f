// Tests of control/nominal_model: M(η), Ṁ, and the Coriolis matrix C(η, η̇) of (4b), against
// finite differences, Property 1 / (6), (8), and an independently integrated rigid body.
//
// The checker satisfies_coriolis_properties() is itself tested: it must reject the closed form
// printed under (4b) (euler_coriolis_matrix_as_printed), which satisfies (6) only along η̇.

#include "control/nominal_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <vector>

#include "control/euler_kinematics.hpp"
#include "control/vehicle_params.hpp"

namespace aerowrench::control {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kSamples = 500;

using CoriolisFn = Mat3 (*)(const Vec3&, const Vec3&, const Mat3&);

Mat3 pelican_inertia() { return VehicleParams{}.inertia_body_kgm2; }

// A general, physically valid inertia: principal moments (3.0, 4.1, 5.6)·10⁻³ kg m² (triangle
// inequality holds) about axes rotated away from the body axes, so every entry is non-zero.
Mat3 general_inertia() {
  const Mat3 axes = (Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized())).toRotationMatrix();
  return axes * Vec3(3.0e-3, 4.1e-3, 5.6e-3).asDiagonal() * axes.transpose();
}

class RandomStates {
 public:
  explicit RandomStates(unsigned seed) : rng_(seed) {}
  Vec3 eta_rad() {
    std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-1.3, 1.3);
    return {angle(rng_), pitch(rng_), angle(rng_)};
  }
  Vec3 vector(double bound) {
    std::uniform_real_distribution<double> u(-bound, bound);
    return {u(rng_), u(rng_), u(rng_)};
  }
  // Uniformly distributed direction scaled to `norm`.
  Vec3 vector_of_norm(double norm) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Vec3(n(rng_), n(rng_), n(rng_)).normalized() * norm;
  }

 private:
  std::mt19937 rng_;
};

// Central differences along η̇ at h = 1e-6: truncation ~h²|M'''| and rounding ~ε|M|/h are both
// below 1e-9·|I_b|(1 + |η̇|)³ for |θ| < 1.3 (|Q| and its derivatives stay O(1/cos θ) ≈ 4).
constexpr double kStep = 1e-6;
constexpr double kRelativeTolerance = 1e-8;

Mat3 inertia_matrix_derivative_by_differences(const Vec3& eta, const Vec3& eta_dot,
                                              const Mat3& inertia) {
  return (euler_inertia_matrix(eta + kStep * eta_dot, inertia) -
          euler_inertia_matrix(eta - kStep * eta_dot, inertia)) /
         (2.0 * kStep);
}

double scale_of(const Mat3& inertia, const Vec3& eta_dot) {
  return inertia.norm() * (1.0 + eta_dot.norm()) * (1.0 + eta_dot.norm());
}

// Property 1 and (8) for a candidate factorization C, with Ṁ taken from finite differences of
// M (not from euler_inertia_matrix_derivative) so the check is independent of the code under test:
//   (6)  η̇ᵀ(Ṁ − 2C)η̇ = 0,   (8)  Ṁ = C + Cᵀ,   vᵀ(Ṁ − 2C)v = 0 for the arbitrary v.
testing::AssertionResult satisfies_coriolis_properties(CoriolisFn coriolis, const Vec3& eta,
                                                       const Vec3& eta_dot, const Mat3& inertia,
                                                       const Vec3& v) {
  const Mat3 M_dot = inertia_matrix_derivative_by_differences(eta, eta_dot, inertia);
  const Mat3 C = coriolis(eta, eta_dot, inertia);
  const double tolerance = kRelativeTolerance * scale_of(inertia, eta_dot);
  const double along_eta_dot = eta_dot.dot((M_dot - 2.0 * C) * eta_dot);
  const double sum_error = (M_dot - C - C.transpose()).norm();
  const double along_v = v.dot((M_dot - 2.0 * C) * v) / std::max(v.squaredNorm(), 1e-300);
  std::ostringstream failures;
  if (!(std::abs(along_eta_dot) <= tolerance * eta_dot.squaredNorm())) {
    failures << " (6) η̇ᵀ(Ṁ−2C)η̇ = " << along_eta_dot << ";";
  }
  if (!(sum_error <= tolerance)) failures << " (8) |Ṁ − C − Cᵀ| = " << sum_error << ";";
  if (!(std::abs(along_v) <= tolerance)) failures << " vᵀ(Ṁ−2C)v/|v|² = " << along_v << ";";
  if (failures.str().empty()) return testing::AssertionSuccess();
  return testing::AssertionFailure()
         << "at η = " << eta.transpose() << ", η̇ = " << eta_dot.transpose() << " (tolerance "
         << tolerance << "):" << failures.str();
}

class NominalModelTest : public testing::TestWithParam<bool> {
 protected:
  Mat3 inertia() const { return GetParam() ? general_inertia() : pelican_inertia(); }
};

INSTANTIATE_TEST_SUITE_P(Inertias, NominalModelTest, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& info) {
                           return info.param ? std::string("General") : std::string("Pelican");
                         });

TEST_P(NominalModelTest, InertiaMatrixIsSymmetricPositiveDefinite) {
  RandomStates states(11);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad();
    const Mat3 M = euler_inertia_matrix(eta, inertia());
    const Mat3 Q = euler_rate_to_body_rate(eta);
    EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
    EXPECT_LT((M - Q.transpose() * inertia() * Q).norm(), 1e-15 * M.norm());
    // Kinetic energy ½η̇ᵀMη̇ = ½ωᵀI_bω > 0.
    const Vec3 eta_dot = states.vector(3.0);
    const Vec3 omega_B = Q * eta_dot;
    const double energy = omega_B.dot(inertia() * omega_B);
    EXPECT_NEAR(eta_dot.dot(M * eta_dot), energy, 1e-14 * energy);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(M).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(NominalModelTest, InertiaMatrixDerivativeMatchesCentralDifference) {
  RandomStates states(12);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0);
    const Mat3 fd = inertia_matrix_derivative_by_differences(eta, eta_dot, inertia());
    EXPECT_LT((euler_inertia_matrix_derivative(eta, eta_dot, inertia()) - fd).norm(),
              kRelativeTolerance * scale_of(inertia(), eta_dot))
        << eta.transpose() << " | " << eta_dot.transpose();
  }
}

TEST_P(NominalModelTest, CorrectedCoriolisMatrixSatisfiesPropertiesForAnyVector) {
  RandomStates states(13);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0), v = states.vector(5.0);
    EXPECT_TRUE(satisfies_coriolis_properties(&euler_coriolis_matrix, eta, eta_dot, inertia(), v));
  }
}

// Ṁ − 2C is skew-symmetric as a matrix, which is the statement behind "for any v".
TEST_P(NominalModelTest, MDotMinusTwoCIsSkewSymmetric) {
  RandomStates states(14);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0);
    const Mat3 N = euler_inertia_matrix_derivative(eta, eta_dot, inertia()) -
                   2.0 * euler_coriolis_matrix(eta, eta_dot, inertia());
    EXPECT_LT((N + N.transpose()).norm(), 1e-15 * scale_of(inertia(), eta_dot));
  }
}

// The checker has teeth: the printed closed form passes (6) along η̇ but fails (8) and the
// quadratic form at random v. (It would pass for a spherical inertia, where [S(ω), I_b] = 0.)
TEST_P(NominalModelTest, CheckerRejectsCoriolisMatrixAsPrinted) {
  RandomStates states(15);
  int rejected = 0, rejected_for_sum = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0), v = states.vector(5.0);
    const testing::AssertionResult result = satisfies_coriolis_properties(
        &euler_coriolis_matrix_as_printed, eta, eta_dot, inertia(), v);
    if (!result) {
      ++rejected;
      const std::string message = result.message();
      EXPECT_EQ(message.find("(6)"), std::string::npos) << message;  // (6) holds along η̇
      if (message.find("(8)") != std::string::npos) ++rejected_for_sum;
    }
  }
  EXPECT_GE(rejected, kSamples * 99 / 100);
  EXPECT_GE(rejected_for_sum, kSamples * 99 / 100);
}

// Cη̇ is the rigid-body term: with ω = Qη̇, ω̇ = Qη̈ + Q̇η̇, Euler's equation I_bω̇ + ω×I_bω = τ
// premultiplied by Qᵀ gives Mη̈ + [Qᵀ(ω×I_bω) + QᵀI_bQ̇η̇] = Qᵀτ. Both factorizations agree on it.
TEST_P(NominalModelTest, CoriolisTermAlongEtaDotIsTheRigidBodyTerm) {
  RandomStates states(16);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0);
    const Mat3 Q = euler_rate_to_body_rate(eta);
    const Mat3 Q_dot = euler_rate_to_body_rate_derivative(eta, eta_dot);
    const Vec3 omega_B = Q * eta_dot;
    const Vec3 expected = Q.transpose() * (omega_B.cross(inertia() * omega_B)) +
                          Q.transpose() * inertia() * Q_dot * eta_dot;
    const double tolerance = 1e-15 * scale_of(inertia(), eta_dot);
    EXPECT_LT((euler_coriolis_matrix(eta, eta_dot, inertia()) * eta_dot - expected).norm(),
              tolerance);
    EXPECT_LT(
        (euler_coriolis_matrix_as_printed(eta, eta_dot, inertia()) * eta_dot - expected).norm(),
        tolerance);
  }
}

// Cᵀη̇ without C: equal to the matrix's transpose times η̇, and to Ṁη̇ − Cη̇ by (8) with Ṁ from
// finite differences of M.
TEST_P(NominalModelTest, CoriolisTransposeTimesRateMatchesTheMatrix) {
  RandomStates states(17);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.vector(4.0);
    const Mat3 C = euler_coriolis_matrix(eta, eta_dot, inertia());
    const Vec3 fast = euler_coriolis_transpose_times_rate(EulerTrig(eta), eta_dot, inertia());
    const double scale = scale_of(inertia(), eta_dot) * eta_dot.norm();
    EXPECT_LT((fast - C.transpose() * eta_dot).norm(), 1e-15 * scale) << "sample " << i;
    const Vec3 by_sum =
        inertia_matrix_derivative_by_differences(eta, eta_dot, inertia()) * eta_dot - C * eta_dot;
    EXPECT_LT((fast - by_sum).norm(), kRelativeTolerance * scale) << "sample " << i;
  }
}

// Rigid-body state integrated on SO(3), independent of the Euler-angle model.
struct BodyState {
  Eigen::Quaterniond attitude;  // body to inertial
  Vec3 omega_B;                 // [rad/s]
};

BodyState body_derivative(const BodyState& s, const Mat3& inertia, const Vec3& torque_B) {
  const Eigen::Quaterniond half_rate(0.0, 0.5 * s.omega_B.x(), 0.5 * s.omega_B.y(),
                                     0.5 * s.omega_B.z());
  BodyState d;
  d.attitude.coeffs() = (s.attitude * half_rate).coeffs();  // q̇ = ½ q ⊗ (0, ω_b)
  d.omega_B = inertia.inverse() * (torque_B - s.omega_B.cross(inertia * s.omega_B));  // (2c)
  return d;
}

BodyState add_scaled(const BodyState& s, const BodyState& d, double h) {
  BodyState r;
  r.attitude.coeffs() = s.attitude.coeffs() + h * d.attitude.coeffs();
  r.omega_B = s.omega_B + h * d.omega_B;
  return r;
}

BodyState rk4_step(const BodyState& s, const Mat3& inertia, const Vec3& torque_B, double h) {
  const BodyState k1 = body_derivative(s, inertia, torque_B);
  const BodyState k2 = body_derivative(add_scaled(s, k1, h / 2), inertia, torque_B);
  const BodyState k3 = body_derivative(add_scaled(s, k2, h / 2), inertia, torque_B);
  const BodyState k4 = body_derivative(add_scaled(s, k3, h), inertia, torque_B);
  BodyState next;
  next.attitude.coeffs() =
      s.attitude.coeffs() + h / 6 *
                                (k1.attitude.coeffs() + 2 * k2.attitude.coeffs() +
                                 2 * k3.attitude.coeffs() + k4.attitude.coeffs());
  next.attitude.normalize();
  next.omega_B = s.omega_B + h / 6 * (k1.omega_B + 2 * k2.omega_B + 2 * k3.omega_B + k4.omega_B);
  return next;
}

Vec3 wrap_to_pi(Vec3 angles) {
  for (int i = 0; i < 3; ++i) angles[i] = std::remainder(angles[i], 2.0 * kPi);
  return angles;
}

// (4b) with τ_u = 0 along a trajectory of the true rigid body: η(t) from the integrated
// attitude, η̇ and η̈ from central differences of η(t). Spacing h = 1e-3 s: the truncation
// error h²/12·|η⁗| (|η⁗| ~ |ω|⁴ ≈ 100 rad/s⁴ here) is ~1e-5 of the balance's size (measured
// 0.6–1.2e-5), rounding 4ε/h² ≈ 1e-9 rad/s², RK4 at 1e-4 s far below both. Tolerance 5e-5 of
// the size; Cη̇ is ≥ 10% of it at every sample, so a wrong or missing C fails by 2000×.
TEST_P(NominalModelTest, EulerAngleModelReproducesIntegratedRigidBody) {
  const Vec3 torque_B(2.0e-3, -1.5e-3, 1.0e-3);  // [N m]
  BodyState state{Eigen::Quaterniond(rotation_from_euler(Vec3(0.3, -0.2, 2.9))),
                  Vec3(2.0, -1.5, 2.5)};
  constexpr double kRk4Step = 1e-4, kDifferenceStep = 1e-3;
  constexpr int kStepsPerDifference = 10;
  std::vector<Vec3> eta_history;
  for (int step = 0; step <= 4000; ++step) {
    if (step % kStepsPerDifference == 0) {
      eta_history.push_back(euler_from_rotation(state.attitude.toRotationMatrix()));
    }
    state = rk4_step(state, inertia(), torque_B, kRk4Step);
  }
  double worst_residual = 0.0, smallest_coriolis = INFINITY;
  for (std::size_t k = 1; k + 1 < eta_history.size(); ++k) {
    const Vec3& eta = eta_history[k];
    ASSERT_LT(std::abs(eta[1]), 1.3) << "trajectory left the tested range at sample " << k;
    const Vec3 forward = wrap_to_pi(eta_history[k + 1] - eta);
    const Vec3 backward = wrap_to_pi(eta - eta_history[k - 1]);
    const Vec3 eta_dot = (forward + backward) / (2.0 * kDifferenceStep);
    const Vec3 eta_ddot = (forward - backward) / (kDifferenceStep * kDifferenceStep);
    const Vec3 inertial_term = euler_inertia_matrix(eta, inertia()) * eta_ddot;
    const Vec3 coriolis_term = euler_coriolis_matrix(eta, eta_dot, inertia()) * eta_dot;
    const Vec3 input_term = euler_rate_to_body_rate(eta).transpose() * torque_B;
    const double size = inertial_term.norm() + coriolis_term.norm() + input_term.norm();
    worst_residual =
        std::max(worst_residual, (inertial_term + coriolis_term - input_term).norm() / size);
    smallest_coriolis = std::min(smallest_coriolis, coriolis_term.norm() / size);
  }
  EXPECT_LT(worst_residual, 5e-5);
  EXPECT_GT(smallest_coriolis, 0.1);
}

// docs/design.md "Paper pitfalls", item 1, quantified. (C_printed − C)ᵀη̇ = Qᵀ(ω × I_bω) with ω =
// Qη̇, so the printed form biases the Cᵀη̇ term of (9) by the gyroscopic moment. With the Pelican
// inertia at |η̇| = 3 rad/s this is a few 10⁻³ N m (measured over 500 random directions, |φ|, |θ|,
// |ψ| < 0.5: median 4.2e-3, largest 7.9e-3 N m), to be compared with ~0.1 N m pendulum moments.
TEST(NominalModelPrinted, TransposedTermDiffersByGyroscopicMoment) {
  RandomStates states(17);
  const Mat3 inertia = pelican_inertia();
  std::vector<double> differences;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta(states.vector(0.5)), eta_dot = states.vector_of_norm(3.0);
    const Mat3 Q = euler_rate_to_body_rate(eta);
    const Vec3 omega_B = Q * eta_dot;
    const Vec3 difference = (euler_coriolis_matrix_as_printed(eta, eta_dot, inertia).transpose() -
                             euler_coriolis_matrix(eta, eta_dot, inertia).transpose()) *
                            eta_dot;
    EXPECT_LT((difference - Q.transpose() * omega_B.cross(inertia * omega_B)).norm(), 1e-15);
    differences.push_back(difference.norm());
  }
  std::sort(differences.begin(), differences.end());
  const double median = differences[differences.size() / 2], largest = differences.back();
  RecordProperty("median_difference_Nm", std::to_string(median));
  RecordProperty("largest_difference_Nm", std::to_string(largest));
  EXPECT_GT(median, 1e-3);
  EXPECT_GT(largest, 1e-3);
  EXPECT_LT(largest, 1e-2);
}

}  // namespace
}  // namespace aerowrench::control
