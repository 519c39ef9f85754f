// Tests of control/euler_kinematics: R(η) of (1), Q(η) of (1c), its time derivative, and the
// inverse map, each against an independent construction (Eigen::AngleAxis, finite differences).

#include "control/euler_kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace aerowrench::control {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kSamples = 500;

// Random attitudes away from the singularity of Assumption 1 (|θ| < 1.3 rad) and random rates.
class RandomStates {
 public:
  explicit RandomStates(unsigned seed) : rng_(seed) {}
  Vec3 eta_rad() {
    std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-1.3, 1.3);
    return {angle(rng_), pitch(rng_), angle(rng_)};
  }
  Vec3 eta_dot_radps() {
    std::uniform_real_distribution<double> rate(-4.0, 4.0);
    return {rate(rng_), rate(rng_), rate(rng_)};
  }

 private:
  std::mt19937 rng_;
};

Mat3 rotation_by_angle_axis(const Vec3& eta_rad) {
  return (Eigen::AngleAxisd(eta_rad[2], Vec3::UnitZ()) *
          Eigen::AngleAxisd(eta_rad[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(eta_rad[0], Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 vee(const Mat3& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

// Finite-difference step: central differences have truncation error ~h²·|f'''| and rounding
// error ~ε/h; at h = 1e-6 both are below 1e-9 for these unit-scale functions.
constexpr double kStep = 1e-6;
constexpr double kDerivativeTolerance = 1e-8;

TEST(EulerKinematics, SkewIsTheCrossProductMatrix) {
  const Vec3 a(0.3, -1.7, 2.2), b(-0.9, 0.4, 1.1);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((skew(a) + skew(a).transpose()).norm(), 1e-15);
}

TEST(EulerKinematics, RotationIsOrthonormalWithUnitDeterminant) {
  RandomStates states(1);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad();
    const Mat3 R = rotation_from_euler(eta);
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14) << eta.transpose();
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << eta.transpose();
  }
}

TEST(EulerKinematics, RotationIsYawThenPitchThenRollAboutMovingAxes) {
  RandomStates states(2);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad();
    EXPECT_LT((rotation_from_euler(eta) - rotation_by_angle_axis(eta)).norm(), 1e-14)
        << eta.transpose();
  }
}

TEST(EulerKinematics, RotationMapsBodyDownToInertialDownAtLevelAttitude) {
  // Frames of the paper: at η = 0 the body frame coincides with Σi (both z down).
  EXPECT_LT((rotation_from_euler(Vec3::Zero()) - Mat3::Identity()).norm(), 1e-15);
  // A positive roll tilts body y (right wing) downwards: its inertial z component is positive.
  EXPECT_GT(rotation_from_euler(Vec3(0.2, 0.0, 0.0))(2, 1), 0.0);
  // A positive pitch lifts the nose: body x gets a negative (upward) inertial z component.
  EXPECT_LT(rotation_from_euler(Vec3(0.0, 0.2, 0.0))(2, 0), 0.0);
}

TEST(EulerKinematics, EulerFromRotationRoundTrip) {
  RandomStates states(3);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad();
    EXPECT_LT((euler_from_rotation(rotation_from_euler(eta)) - eta).norm(), 1e-12)
        << eta.transpose();
  }
}

TEST(EulerKinematics, EulerFromRotationWrapsEquivalentAnglesIntoRange) {
  const Vec3 wound(2.0 * kPi + 0.4, 0.3, -2.0 * kPi - 1.0);
  const Vec3 eta = euler_from_rotation(rotation_from_euler(wound));
  EXPECT_LT((eta - Vec3(0.4, 0.3, -1.0)).norm(), 1e-12);
  EXPECT_LT((rotation_from_euler(eta) - rotation_from_euler(wound)).norm(), 1e-14);
}

TEST(EulerKinematics, QMatchesPrintedMatrixAtLevelAttitude) {
  EXPECT_LT((euler_rate_to_body_rate(Vec3::Zero()) - Mat3::Identity()).norm(), 1e-15);
}

TEST(EulerKinematics, QDotMatchesCentralDifferenceAlongEtaDot) {
  RandomStates states(4);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.eta_dot_radps();
    const Mat3 fd = (euler_rate_to_body_rate(eta + kStep * eta_dot) -
                     euler_rate_to_body_rate(eta - kStep * eta_dot)) /
                    (2.0 * kStep);
    const Mat3 Q_dot = euler_rate_to_body_rate_derivative(eta, eta_dot);
    EXPECT_LT((Q_dot - fd).norm(), kDerivativeTolerance * (1.0 + eta_dot.norm()))
        << eta.transpose() << " | " << eta_dot.transpose();
  }
}

// ω_b = Qη̇ checked without Q: Ṙ = R S(ω_b) by (2b), so S(ω_b) = RᵀṘ with Ṙ from finite
// differences of R along the trajectory η + tη̇.
TEST(EulerKinematics, BodyRateEqualsRotationDerivative) {
  RandomStates states(5);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 eta = states.eta_rad(), eta_dot = states.eta_dot_radps();
    const Mat3 R_dot =
        (rotation_from_euler(eta + kStep * eta_dot) - rotation_from_euler(eta - kStep * eta_dot)) /
        (2.0 * kStep);
    const Mat3 S = rotation_from_euler(eta).transpose() * R_dot;
    const double scale = 1.0 + eta_dot.norm();
    EXPECT_LT((S + S.transpose()).norm(), kDerivativeTolerance * scale);  // S is skew
    EXPECT_LT((vee(S) - euler_rate_to_body_rate(eta) * eta_dot).norm(),
              kDerivativeTolerance * scale)
        << eta.transpose() << " | " << eta_dot.transpose();
  }
}

// The trig read from R (no sine or cosine) against that of the angles euler_from_rotation
// finds, on rotations built independently (Eigen::AngleAxis), to 4 ulp of 1.
TEST(EulerKinematics, TrigFromTheRotationIsThatOfItsAngles) {
  RandomStates states(6);
  for (int i = 0; i < kSamples; ++i) {
    const Mat3 R = rotation_by_angle_axis(states.eta_rad());
    const EulerTrig from_R(R), from_angles(euler_from_rotation(R));
    constexpr double kUlps = 4.0 * std::numeric_limits<double>::epsilon();
    EXPECT_NEAR(from_R.sin_phi, from_angles.sin_phi, kUlps);
    EXPECT_NEAR(from_R.cos_phi, from_angles.cos_phi, kUlps);
    EXPECT_NEAR(from_R.sin_theta, from_angles.sin_theta, kUlps);
    EXPECT_NEAR(from_R.cos_theta, from_angles.cos_theta, kUlps);
    EXPECT_NEAR(from_R.sin_psi, from_angles.sin_psi, kUlps);
    EXPECT_NEAR(from_R.cos_psi, from_angles.cos_psi, kUlps);
    EXPECT_GE(from_R.cos_theta, 0.0);
  }
}

// At a pitch of exactly π/2 the rows it divides by vanish: the angles' own trig, finite.
TEST(EulerKinematics, TrigFromTheRotationAtThePitchSingularity) {
  Mat3 R;
  R << 0.0, 0.0, 1.0,  //
      0.0, 1.0, 0.0,   //
      -1.0, 0.0, 0.0;  // Ry(π/2)
  const EulerTrig from_R(R), from_angles(euler_from_rotation(R));
  EXPECT_EQ(from_R.sin_theta, from_angles.sin_theta);
  EXPECT_EQ(from_R.cos_theta, from_angles.cos_theta);
  EXPECT_EQ(from_R.sin_phi, from_angles.sin_phi);
  EXPECT_EQ(from_R.cos_psi, from_angles.cos_psi);
}

// The closed-form Q⁻¹ against Eigen's inverse of Q, and Q⁻¹Q = I, away from the singularity.
TEST(EulerKinematics, BodyRateToEulerRateInvertsQ) {
  RandomStates states(7);
  for (int i = 0; i < kSamples; ++i) {
    const EulerTrig trig(states.eta_rad());
    const Mat3 Q = euler_rate_to_body_rate(trig);
    const Mat3 Q_inverse = body_rate_to_euler_rate(trig);
    const double scale = 1.0 / (trig.cos_theta * trig.cos_theta);  // |Q⁻¹| grows as 1/cθ
    EXPECT_LT((Q_inverse * Q - Mat3::Identity()).norm(), 1e-14 * scale);
    EXPECT_LT((Q_inverse - Q.inverse()).norm(), 1e-14 * scale);
  }
}

}  // namespace
}  // namespace aerowrench::control
