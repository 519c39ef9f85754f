#include "runtime/frame_adapter.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control/euler_kinematics.hpp"

namespace aerowrench::runtime {
namespace {

Eigen::Quaterniond world_quaternion_from_zyx(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
         Eigen::AngleAxisd(roll, Vec3::UnitX());
}

TEST(FrameAdapter, EulerAnglesKeepRollAndFlipPitchAndYaw) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  for (int i = 0; i < 200; ++i) {
    const double roll = angle(rng), pitch = angle(rng), yaw = 2.5 * angle(rng);
    BodyStateWorld world;
    world.q_W_B = world_quaternion_from_zyx(roll, pitch, yaw);
    const BodyStatePaper paper = to_paper(world);
    EXPECT_NEAR(paper.eta_rad[0], roll, 1e-12);
    EXPECT_NEAR(paper.eta_rad[1], -pitch, 1e-12);
    EXPECT_NEAR(paper.eta_rad[2], -yaw, 1e-12);
  }
}

TEST(FrameAdapter, HoverIsLevelAndUpIsNegativeZ) {
  BodyStateWorld world;
  world.p_W_m = Vec3(1.0, 2.0, 3.0);
  world.v_W_mps = Vec3(0.1, 0.2, 0.3);
  const BodyStatePaper paper = to_paper(world);
  EXPECT_TRUE(paper.p_I_m.isApprox(Vec3(1.0, -2.0, -3.0)));
  EXPECT_TRUE(paper.p_dot_I_mps.isApprox(Vec3(0.1, -0.2, -0.3)));
  EXPECT_TRUE(paper.eta_rad.isZero(1e-15));
}

TEST(FrameAdapter, EulerRatesMatchFiniteDifferencesOfTheConvertedAttitude) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dt = 1e-6;
  for (int i = 0; i < 100; ++i) {
    BodyStateWorld world;
    world.q_W_B = world_quaternion_from_zyx(u(rng), u(rng), 3.0 * u(rng));
    world.omega_W_radps = 3.0 * Vec3(u(rng), u(rng), u(rng));
    // Central difference of η along the world-frame rotation ω_W: error O(dt²) + O(ε/dt).
    BodyStateWorld later = world, earlier = world;
    const double angle = world.omega_W_radps.norm() * dt;
    const Vec3 axis = world.omega_W_radps.normalized();
    later.q_W_B = Eigen::AngleAxisd(angle, axis) * world.q_W_B;
    earlier.q_W_B = Eigen::AngleAxisd(-angle, axis) * world.q_W_B;
    const Vec3 finite_difference = (to_paper(later).eta_rad - to_paper(earlier).eta_rad) / (2 * dt);
    EXPECT_LT((to_paper(world).eta_dot_radps - finite_difference).norm(), 1e-7);
  }
}

TEST(FrameAdapter, PaperRotationMapsBodyVectorsLikeTheWorldOne) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q_W_B = world_quaternion_from_zyx(u(rng), u(rng), u(rng));
  const Vec3 v_Bu(u(rng), u(rng), u(rng));
  const Vec3 v_W = q_W_B * v_Bu;
  const Mat3 R_I_B = control::rotation_from_euler(to_paper({.q_W_B = q_W_B}).eta_rad);
  EXPECT_TRUE((R_I_B * flip_yz(v_Bu)).isApprox(world_to_inertial(v_W), 1e-12));
}

// The per-step state read from a rotation matrix is the period's state without the angles: the
// same position, velocity, rates and body rate, and R(η), Q(η) of its η; flip_yz of a matrix is
// P R P with P = diag(1, −1, −1) multiplied out.
TEST(FrameAdapter, StepStateFromARotationMatrixIsThePaperStateWithoutTheAngles) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Mat3 P = Vec3(1.0, -1.0, -1.0).asDiagonal();
  for (int i = 0; i < 200; ++i) {
    BodyStateWorld world;
    world.p_W_m = 5.0 * Vec3(u(rng), u(rng), u(rng));
    world.v_W_mps = 2.0 * Vec3(u(rng), u(rng), u(rng));
    world.q_W_B = world_quaternion_from_zyx(1.4 * u(rng), 1.4 * u(rng), 3.0 * u(rng));
    world.omega_W_radps = 3.0 * Vec3(u(rng), u(rng), u(rng));
    const Mat3 R_W_B = world.q_W_B.toRotationMatrix();
    EXPECT_EQ(flip_yz(R_W_B), Mat3(P * R_W_B * P));
    const BodyStatePaper paper = to_paper(world);
    const StepStatePaper step =
        to_paper_step(world.p_W_m, world.v_W_mps, R_W_B, world.omega_W_radps);
    EXPECT_EQ(step.p_I_m, paper.p_I_m);
    EXPECT_EQ(step.p_dot_I_mps, paper.p_dot_I_mps);
    EXPECT_LT((step.eta_dot_radps - paper.eta_dot_radps).norm(), 1e-11);
    EXPECT_LT((step.omega_B_radps - paper.omega_B_radps).norm(), 1e-12);
    EXPECT_LT((step.omega_B_radps - step.Q * step.eta_dot_radps).norm(), 1e-11);
    EXPECT_LT((step.R_I_B - control::rotation_from_euler(paper.eta_rad)).norm(), 1e-12);
    EXPECT_LT((step.Q - control::euler_rate_to_body_rate(paper.eta_rad)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace aerowrench::runtime
