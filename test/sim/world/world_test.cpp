// Tests of the world: the ground plane still catches what falls on it although pairs with it are
// skipped while a collider's box clears it (world.cpp near callback), contacts go away when the
// body lifts off, settings are validated, world.contact_solver picks the Bullet classes, and
// world.solver_tolerance_mps ends the solver's sweeps early without changing what rests or slides.

#include "sim/world/world.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "sim/objects/scene_objects.hpp"
#include "sim/world/ground_contact.hpp"

namespace aerowrench::sim {
namespace {

const std::filesystem::path kPelican =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "urdf/pelican.urdf";

int ground_contact_points(World& world) {
  int points = 0;
  btDispatcher* dispatcher = world.bullet_world().getDispatcher();
  for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    if (manifold->getBody0() == world.ground() || manifold->getBody1() == world.ground()) {
      points += manifold->getNumContacts();
    }
  }
  return points;
}

// Dropped from 0.5 m, the Pelican lands on its four feet (spheres of 1 cm radius whose centres
// are 0.18 m below the base origin) and rests with the base origin 0.19 m up, within the 1 mm
// collision margin and a few mm of solver sag.
TEST(World, PelicanDroppedOnTheGroundRestsOnItsFeet) {
  World world;
  RobotOptions options;
  options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  Robot& robot = world.load_robot(kPelican, options);
  EXPECT_EQ(ground_contact_points(world), 0);
  for (int k = 0; k < 2000; ++k) world.step(1e-3);
  EXPECT_NEAR(robot.base_pose_W().translation().z(), 0.19, 5e-3);
  EXPECT_LT(robot.base_linear_velocity_W().norm(), 1e-2);
  EXPECT_GE(ground_contact_points(world), 4);

  // Lifted 1 m, the contacts are dropped at once (not kept stale while the pair is skipped).
  Eigen::Isometry3d X = robot.base_pose_W();
  X.translation().z() += 1.0;
  robot.set_base_pose_W(X);
  robot.set_base_velocity_W(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  world.step(1e-3);
  EXPECT_EQ(ground_contact_points(world), 0);
}

// Upside down, the Pelican comes to rest on its four rotor discs (at z = +0.05 m in the body,
// below the hub box's top at +0.025 m). With the rotors merged into the base's Bullet body the
// contacts are still reported per URDF link (from the compound child of each contact point),
// exactly as with one Bullet link per rotor.
TEST(World, ContactsOnMergedLinksNameTheUrdfLink) {
  for (const bool merged : {true, false}) {
    SCOPED_TRACE(merged ? "merged" : "separate");
    World world;
    RobotOptions options;
    options.merge_fixed_links = merged;
    options.X_WB.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
    options.X_WB.linear() = Eigen::AngleAxisd(3.141592653589793, Eigen::Vector3d::UnitX()).matrix();
    Robot& robot = world.load_robot(kPelican, options);
    for (int k = 0; k < 1000; ++k) world.step(1e-3);
    std::vector<int> rotors;
    for (const char* name : {"rotor_1", "rotor_2", "rotor_3", "rotor_4"}) {
      rotors.push_back(robot.link_index(name));
    }
    EXPECT_EQ(links_touching_ground(world, robot), rotors);
  }
}

TEST(World, RejectsBadSettingsAndSteps) {
  WorldSettings settings;
  settings.solver_iterations = 0;
  EXPECT_THROW(World{settings}, std::invalid_argument);
  settings = WorldSettings{};
  settings.sleep_speed_mps = -0.01;
  try {
    World{settings};
    ADD_FAILURE() << "a negative sleep_speed_mps was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sleep_speed_mps = -0.01"), std::string::npos) << e.what();
  }
  settings = WorldSettings{};
  settings.contact_solver = "Bullet";
  try {
    World{settings};
    ADD_FAILURE() << "contact_solver 'Bullet' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact_solver = 'Bullet': expected project or bullet"),
              std::string::npos)
        << e.what();
  }
  settings = WorldSettings{};
  settings.solver_tolerance_mps = -1e-5;
  EXPECT_THROW(World{settings}, std::invalid_argument);
  World world;
  EXPECT_THROW(world.step(0.0), std::invalid_argument);
  EXPECT_THROW(world.step(-1e-3), std::invalid_argument);
}

// "bullet": stock Bullet's solver and world, not subclasses; "project" (the default): not stock.
TEST(World, ContactSolverPicksStockOrProjectClasses) {
  WorldSettings settings;
  settings.contact_solver = "bullet";
  World stock(settings);
  EXPECT_EQ(typeid(stock.bullet_world()), typeid(btMultiBodyDynamicsWorld));
  EXPECT_EQ(typeid(*stock.bullet_world().getConstraintSolver()),
            typeid(btMultiBodyConstraintSolver));
  if (!project_contact_solver_built()) {
    EXPECT_EQ(WorldSettings{}.contact_solver, "bullet");
    settings.contact_solver = "project";
    EXPECT_THROW(World{settings}, std::invalid_argument);
    GTEST_SKIP() << "built without src/sim/bullet/ (AEROWRENCH_BULLET_EXTENSIONS=OFF)";
  }
  World project;
  EXPECT_EQ(project.settings().contact_solver, "project");
  EXPECT_NE(typeid(project.bullet_world()), typeid(btMultiBodyDynamicsWorld));
  EXPECT_NE(typeid(*project.bullet_world().getConstraintSolver()),
            typeid(btMultiBodyConstraintSolver));
}

// Free 5 cm cubes of 0.1 kg on the ground, never asleep, stepped at 1 ms.
struct Cubes {
  World world;
  SceneObjects objects{world};

  Cubes(double tolerance_mps, double warm_start, const std::vector<Eigen::Vector3d>& centres_W,
        const Eigen::Vector3d& v0_mps = Eigen::Vector3d::Zero())
      : Cubes(settings(tolerance_mps, warm_start), centres_W, v0_mps) {}
  Cubes(const WorldSettings& s, const std::vector<Eigen::Vector3d>& centres_W,
        const Eigen::Vector3d& v0_mps = Eigen::Vector3d::Zero())
      : world(s) {
    for (std::size_t i = 0; i < centres_W.size(); ++i) {
      SceneObjectSpec spec;
      spec.name = "cube_" + std::to_string(i);
      spec.geometry.box_size_m = Eigen::Vector3d::Constant(0.05);
      spec.mass_kg = 0.1;
      spec.X_WO.translation() = centres_W[i];
      spec.v_WO_mps = v0_mps;
      objects.add(spec);
    }
  }
  // The defaults with sleeping off.
  static WorldSettings settings() {
    WorldSettings s;
    s.sleep_speed_mps = 0.0;
    s.sleep_angular_speed_radps = 0.0;
    return s;
  }
  static WorldSettings settings(double tolerance_mps, double warm_start) {
    WorldSettings s = settings();
    s.solver_tolerance_mps = tolerance_mps;
    s.solver_warm_start = warm_start;
    return s;
  }
  // Bullet's count of the sweeps it ran in the last island it solved.
  int sweeps() {
    return static_cast<btSequentialImpulseConstraintSolver*>(
               world.bullet_world().getConstraintSolver())
        ->m_analyticsData.m_numIterationsUsed;
  }
};

std::vector<Eigen::Vector3d> tower() {
  return {{0, 0, 0.025}, {0, 0, 0.075}, {0, 0, 0.125}, {0, 0, 0.175}};
}

// A tower of four cubes at rest for 1 s: with a tolerance of 0.1 mm/s and the warm start from the
// whole last impulse the solver ends its sweeps early in most steps (measured: a mean of 30 of
// 50, 41 % of the steps still run all 50), where it runs all 50 in every step at tolerance 0;
// the tower stays where it was and the two runs agree to 0.6 µm (measured).
TEST(World, SolverToleranceEndsTheSweepsOfRestingContactsEarly) {
  Cubes all(0.0, 0.85, tower());
  Cubes early(1e-4, 1.0, tower());
  int early_sweeps = 0;
  for (int k = 0; k < 1000; ++k) {
    all.world.step(1e-3);
    early.world.step(1e-3);
    EXPECT_EQ(all.sweeps(), 50);
    early_sweeps += early.sweeps();
  }
  EXPECT_LE(early_sweeps, 40 * 1000);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d p_all = all.objects.pose_W(i).translation();
    const Eigen::Vector3d p_early = early.objects.pose_W(i).translation();
    EXPECT_LT((p_all - tower()[static_cast<std::size_t>(i)]).norm(), 1e-3) << "cube " << i;
    EXPECT_LT((p_early - p_all).norm(), 2e-6) << "cube " << i;
  }
}

// The defaults are the early end: a resting tower runs at most 40 of the 50 sweeps of
// solver_iterations on average, as with the keys set (the test above: 30 measured).
TEST(World, DefaultSolverKeysEndTheSweepsOfRestingContactsEarly) {
  Cubes defaults(Cubes::settings(), tower());
  int sweeps = 0;
  for (int k = 0; k < 1000; ++k) {
    defaults.world.step(1e-3);
    sweeps += defaults.sweeps();
  }
  EXPECT_LE(sweeps, 40 * 1000);
}

// A cube sliding at 1 m/s stops about v²/(2 μ g) = 7.97 cm away (μ = 0.8 · 0.8; Bullet's stop is
// 3 % short, 7.71 cm). With the tolerance and the warm start it stops 0.29 mm (0.4 %) shorter
// (measured): the price of sweeps that end while a sliding contact's rows still change by up to
// 0.1 mm/s.
TEST(World, SolverToleranceKeepsASlidingCubesStop) {
  const std::vector<Eigen::Vector3d> start = {{0, 0, 0.025}};
  Cubes all(0.0, 0.85, start, Eigen::Vector3d(1.0, 0, 0));
  Cubes early(1e-4, 1.0, start, Eigen::Vector3d(1.0, 0, 0));
  for (int k = 0; k < 500; ++k) {
    all.world.step(1e-3);
    early.world.step(1e-3);
  }
  const double expected_m = 1.0 / (2.0 * 0.64 * 9.80665);
  const double x_all = all.objects.pose_W(0).translation().x();
  const double x_early = early.objects.pose_W(0).translation().x();
  EXPECT_NEAR(x_all, expected_m, 4e-3);
  EXPECT_NEAR(x_early, x_all, 5e-4);
  EXPECT_LT(early.objects.linear_velocity_W(0).norm(), 1e-3);
}

}  // namespace
}  // namespace aerowrench::sim
