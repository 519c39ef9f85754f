// DiscreteMultiBodyWorld leaves out btMultiBodyDynamicsWorld's prediction of the multibody link
// transforms (discrete_multibody_world.hpp). Test: the same scene stepped in both worlds — a
// floating two-link multibody that falls onto a static slab, and a damped rigid box that falls
// onto the multibody — has the same state after every step, bit for bit, through contacts of the
// multibody with the slab and with the box.

#include "sim/bullet/discrete_multibody_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "sim/bullet/falling_scene.hpp"

namespace aerowrench::sim {
namespace {

using test::FallingScene;
using test::kDt;

TEST(DiscreteMultiBodyWorld, StepsAsBtMultiBodyDynamicsWorldBitForBit) {
  FallingScene<btMultiBodyDynamicsWorld> stock;
  FallingScene<DiscreteMultiBodyWorld> discrete;
  ASSERT_EQ(stock.state(), discrete.state());
  int steps_in_contact = 0;
  double lowest_base_z_m = 1.0;
  double slowest_box_vz_mps = 0.0;
  for (int k = 0; k < 1500; ++k) {
    stock.world->stepSimulation(kDt, 0, kDt);
    discrete.world->stepSimulation(kDt, 0, kDt);
    ASSERT_EQ(stock.state(), discrete.state()) << "after step " << k + 1;
    ASSERT_EQ(stock.contact_points(), discrete.contact_points()) << "after step " << k + 1;
    if (discrete.contact_points() > 0) ++steps_in_contact;
    lowest_base_z_m = std::min(lowest_base_z_m, discrete.multibody->getBasePos().z());
    slowest_box_vz_mps = std::min(slowest_box_vz_mps, discrete.box->getLinearVelocity().z());
  }
  // The run is one the prediction could have mattered in: the multibody landed and folded, the
  // box fell (and, damped, more slowly than in vacuum) and came to rest on it.
  EXPECT_GT(steps_in_contact, 1000);
  EXPECT_LT(lowest_base_z_m, 0.1);
  EXPECT_GT(discrete.box->getWorldTransform().getOrigin().z(), 0.03);
  EXPECT_LT(slowest_box_vz_mps, -0.5);
  EXPECT_LT(discrete.box->getLinearVelocity().norm(), 0.05);
}

}  // namespace
}  // namespace aerowrench::sim
