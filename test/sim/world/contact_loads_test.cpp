// Tests of the contact loads read from Bullet's manifolds (sim/world/contact_loads.hpp): for a
// single rigid body the loads must close its momentum balance m Δv/dt = m g + F_contact at every
// step, the landing impact included, and under a sideways push held by friction they must
// carry the friction force; with both contact solvers.

#include "sim/world/contact_loads.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace aerowrench::sim {
namespace {

const std::filesystem::path kPelican =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf";

World make_world(const std::string& solver) {
  WorldSettings settings;
  settings.contact_solver = solver;
  return World(settings);
}

class ContactLoads : public ::testing::TestWithParam<std::string> {};

// Dropped from 0.3 m: the balance closes to rounding (1e-9 of the weight) in flight, at the
// impact and at rest, and at rest the ground carries the weight.
TEST_P(ContactLoads, CloseTheMomentumBalanceOfARigidBodyThroughTheLanding) {
  if (GetParam() == "project" && !project_contact_solver_built()) GTEST_SKIP();
  World world = make_world(GetParam());
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
  Robot& robot = world.load_robot(kPelican, options);
  ASSERT_EQ(robot.body_motions_W().size(), 1u);  // the rotors are merged into the base
  const double dt = 1e-3;
  const Eigen::Vector3d g = world.settings().gravity_W;
  double largest_contact_N = 0.0;
  BodyLoad load;
  for (int k = 0; k < 1500; ++k) {
    const BodyMotion before = robot.body_motions_W()[0];
    world.step(dt);
    const BodyMotion after = robot.body_motions_W()[0];
    load = contact_loads_on_bodies(world, robot, dt)[0];
    const Eigen::Vector3d balance =
        before.mass_kg * ((after.v_W_mps - before.v_W_mps) / dt - g) - load.force_W_N;
    ASSERT_LT(balance.norm(), 1e-9 * before.mass_kg * g.norm()) << "step " << k;
    largest_contact_N = std::max(largest_contact_N, load.force_W_N.norm());
  }
  const double weight_N = robot.total_mass_kg() * g.norm();
  EXPECT_GT(largest_contact_N, 2.0 * weight_N);  // the impact was seen
  EXPECT_NEAR(load.force_W_N.z(), weight_N, 1e-3 * weight_N);
}

// A 2 N sideways push on the resting vehicle (friction holds up to μ m g ≈ 9 N): the contact
// loads carry −2 N along x, which only the friction impulses can give.
TEST_P(ContactLoads, CarryTheFrictionThatHoldsASidewaysPush) {
  if (GetParam() == "project" && !project_contact_solver_built()) GTEST_SKIP();
  World world = make_world(GetParam());
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.2);
  Robot& robot = world.load_robot(kPelican, options);
  const double dt = 1e-3;
  BodyLoad load;
  for (int k = 0; k < 1500; ++k) {
    robot.apply_force_W(0, Eigen::Vector3d(2.0, 0.0, 0.0), robot.com_W());
    world.step(dt);
    load = contact_loads_on_bodies(world, robot, dt)[0];
  }
  EXPECT_LT(robot.base_linear_velocity_W().norm(), 1e-3);
  EXPECT_NEAR(load.force_W_N.x(), -2.0, 1e-3);
  EXPECT_NEAR(load.force_W_N.y(), 0.0, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Solvers, ContactLoads, ::testing::Values("project", "bullet"));

TEST(ContactLoads, RefuseANonPositiveStep) {
  World world;
  Robot& robot = world.load_robot(kPelican);
  EXPECT_THROW(contact_loads_on_bodies(world, robot, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::sim
