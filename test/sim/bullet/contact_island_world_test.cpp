// Tests of sleeping scene objects and of the islands that decide it (contact_island_world.hpp):
// a box at rest on a table falls asleep after Bullet's 2 s also while a hovering vehicle is
// within the broadphase margin of it (stock Bullet keeps the two in one island, and the
// never-sleeping vehicle keeps the box awake); a box dropped on a sleeping one wakes it and the
// stack comes to rest where it does with sleeping off; zero thresholds mean never.

#include "sim/bullet/contact_island_world.hpp"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/objects/scene_objects.hpp"
#include "sim/world/world.hpp"

namespace aerowrench::sim {
namespace {

constexpr double kDt = 1e-3;  // [s]
const std::filesystem::path kPelican =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf";

SceneObjectSpec cube(const std::string& name, const Eigen::Vector3d& p_W) {
  SceneObjectSpec spec;
  spec.name = name;
  spec.geometry.type = GeometryType::box;
  spec.geometry.box_size_m = Eigen::Vector3d::Constant(0.04);
  spec.mass_kg = 0.2;
  spec.X_WO.translation() = p_W;
  return spec;
}

// Table top at z = 0.5 m; a 4 cm cube set down on it at (1.1, 0.1).
struct TableScene {
  explicit TableScene(const WorldSettings& settings = {}) : world(settings), objects(world) {
    objects.add(table_spec("table", Eigen::Vector3d(0.6, 0.8, 0.5), Eigen::Vector3d(1, 0, 0.5)));
    box = objects.add(cube("box", Eigen::Vector3d(1.1, 0.1, 0.5205)));
  }
  World world;
  SceneObjects objects;
  int box = -1;
};

// A Pelican held in place (its weight cancelled at its centre of mass) with its front-left
// foot (a 1 cm sphere 0.18 m below the base origin) 2 cm above the box: the exact boxes are
// apart, the broadphase boxes (grown by 5 cm) overlap.
TEST(ContactIslandWorld, BoxUnderAHoveringVehicleFallsAsleep) {
  TableScene scene;
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(1.0, 0.0, 0.54 + 0.02 + 0.19);
  Robot& pelican = scene.world.load_robot(kPelican, options);
  const Eigen::Vector3d weight_W = pelican.total_mass_kg() * scene.world.settings().gravity_W;
  auto hover_for = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds / kDt); ++k) {
      pelican.apply_force_W(0, -weight_W, pelican.base_pose_W().translation());
      scene.world.step(kDt);
    }
  };
  hover_for(1.9);
  EXPECT_FALSE(scene.objects.is_asleep(scene.box)) << "asleep before 2 s at rest";
  const btBroadphasePair* pair = scene.world.bullet_world().getPairCache()->findPair(
      pelican.collider(0).getBroadphaseHandle(),
      scene.objects.body(scene.box).getBroadphaseHandle());
  ASSERT_NE(pair, nullptr) << "the vehicle and the box are not a broadphase pair: the test "
                              "no longer shows what Bullet's own islands would do";
  hover_for(0.6);
  EXPECT_TRUE(scene.objects.is_asleep(scene.box));
  EXPECT_LT((pelican.base_pose_W().translation() - options.X_WB.translation()).norm(), 1e-6);
  // Asleep means stopped where it rested: one half side above the table top, to the margin.
  EXPECT_NEAR(scene.objects.pose_W(scene.box).translation().z(), 0.52,
              scene.world.settings().collision_margin_m);
  EXPECT_EQ(scene.objects.linear_velocity_W(scene.box).norm(), 0.0);
}

// A second cube dropped from 5 cm onto the sleeping one wakes it in the step of contact; both
// come to rest where they do with sleeping off, to 10 µm (a hundredth of the collision margin;
// the run with sleeping stops the µm creep of a stack that the run without it keeps).
TEST(ContactIslandWorld, ADroppedCubeWakesTheSleepingOneAndTheStackRestsAsWithoutSleep) {
  WorldSettings no_sleep;
  no_sleep.sleep_speed_mps = 0.0;
  no_sleep.sleep_angular_speed_radps = 0.0;
  TableScene sleeping, awake(no_sleep);
  auto step_both = [&](int steps) {
    for (int k = 0; k < steps; ++k) {
      sleeping.world.step(kDt);
      awake.world.step(kDt);
    }
  };
  step_both(2500);
  ASSERT_TRUE(sleeping.objects.is_asleep(sleeping.box));
  EXPECT_FALSE(awake.objects.is_asleep(awake.box));
  const Eigen::Vector3d drop_W(1.1, 0.1, 0.52 + 0.04 + 0.05);
  const int top_sleeping = sleeping.objects.add(cube("top", drop_W));
  const int top_awake = awake.objects.add(cube("top", drop_W));
  bool woke = false;
  for (int k = 0; k < 200 && !woke; ++k) {
    step_both(1);
    woke = !sleeping.objects.is_asleep(sleeping.box);
    if (woke) {
      EXPECT_LT(sleeping.objects.pose_W(top_sleeping).translation().z(), 0.56 + 0.002)
          << "woke before the top cube reached it";
    }
  }
  EXPECT_TRUE(woke) << "the falling cube did not wake the sleeping one";
  step_both(3000);
  EXPECT_TRUE(sleeping.objects.is_asleep(sleeping.box));
  EXPECT_TRUE(sleeping.objects.is_asleep(top_sleeping));
  EXPECT_NEAR(sleeping.objects.pose_W(top_sleeping).translation().z(), 0.56,
              2 * sleeping.world.settings().collision_margin_m);
  for (int i : {sleeping.box, top_sleeping}) {
    const double gap =
        (sleeping.objects.pose_W(i).translation() -
         awake.objects.pose_W(i == sleeping.box ? awake.box : top_awake).translation())
            .norm();
    EXPECT_LT(gap, 1e-5) << sleeping.objects.spec(i).name;
  }
}

TEST(ContactIslandWorld, ZeroThresholdsNeverSleep) {
  WorldSettings settings;
  settings.sleep_speed_mps = 0.0;
  TableScene scene(settings);
  for (int k = 0; k < 3000; ++k) scene.world.step(kDt);
  EXPECT_FALSE(scene.objects.is_asleep(scene.box));
}

}  // namespace
}  // namespace aerowrench::sim
