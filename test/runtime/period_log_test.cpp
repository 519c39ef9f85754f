// Tests of the frame conversions of runtime/period_log that the log's world columns use.

#include "runtime/period_log.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {
namespace {

// R_I_B of the paper's ZYX angles, built from rotations about the axes (not from the code under
// test): R = Rz(ψ) Ry(θ) Rx(φ).
control::Mat3 rotation_of(const control::Vec3& eta) {
  return (Eigen::AngleAxisd(eta[2], control::Vec3::UnitZ()) *
          Eigen::AngleAxisd(eta[1], control::Vec3::UnitY()) *
          Eigen::AngleAxisd(eta[0], control::Vec3::UnitX()))
      .toRotationMatrix();
}

// A moment on the body in W, carried into Euler coordinates as the estimator sees it
// (τ_η = Qᵀ τ_B, τ_B = R_I_Bᵀ P τ_W), comes back from moment_world to 1e-12 of its size, at
// attitudes up to 1.4 rad of pitch where Q⁻¹ grows as 1/cos θ ≈ 6.
TEST(PeriodLog, MomentWorldInvertsTheEulerCoordinatesOfAMoment) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), pitch(-1.4, 1.4), moment(-2.0, 2.0);
  for (int i = 0; i < 500; ++i) {
    const control::Vec3 eta(angle(rng), pitch(rng), angle(rng));
    const control::Vec3 tau_W(moment(rng), moment(rng), moment(rng));
    const control::Vec3 tau_B = rotation_of(eta).transpose() * world_to_inertial(tau_W);
    const control::Vec3 tau_eta = control::euler_rate_to_body_rate(eta).transpose() * tau_B;
    EXPECT_LT((moment_world(tau_eta, eta) - tau_W).norm(), 1e-12 * tau_W.norm()) << "sample " << i;
  }
}

}  // namespace
}  // namespace aerowrench::runtime
