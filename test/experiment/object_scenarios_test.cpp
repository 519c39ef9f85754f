// The shipped object scenarios (experiments/manipulation/objects/), flown in full: a can, a ball
// and a mesh block picked and placed on a table, and the box placed on a shelf and into a bin.
// Each must end with every task ok, the object never more than the slip tolerance (1 cm) from
// where it sat in the gripper, and the object resting where the geometry says: 1 m beyond where
// it was picked (the carry) within the manipulation target of 3 cm, at the height of the surface
// it was put on plus its extent below its frame (to twice the collision margin), and for the bin
// inside its walls.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <string>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"

namespace aerowrench::experiment {
namespace {

struct Expected {
  const char* file;
  double surface_z_m;     // top of the table, shelf or bin floor under the placed object
  double below_origin_m;  // the object's extent below its frame O
  double inside_half_m;   // > 0: O within this of the bin's centre in x and y
};

// Table tops and the bin floor at 0.70 m, the shelf's top at 0.85 m (the scenario files).
// Below O: the box's, ball's and can's half size 0.02 m, the mesh block 0 (its origin is a bottom
// corner). The bin is 12 cm inside; the box 4 cm: its centre stays within 4 cm of the bin's
// centre.
const Expected kScenarios[] = {{"pick_cylinder.yaml", 0.70, 0.02, 0.0},
                               {"pick_sphere.yaml", 0.70, 0.02, 0.0},
                               {"pick_mesh.yaml", 0.70, 0.0, 0.0},
                               {"place_on_shelf.yaml", 0.85, 0.02, 0.0},
                               {"place_in_bin.yaml", 0.70, 0.02, 0.04}};

class ObjectScenario : public ::testing::TestWithParam<Expected> {};

TEST_P(ObjectScenario, PicksCarriesAndPlacesTheObject) {
  const Expected& e = GetParam();
  const auto file = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "manipulation" /
                    "objects" / e.file;
  const Scenario scenario = load_scenario(file, {});
  const RunOutcome outcome = run_scenario(scenario, {});
  ASSERT_EQ(outcome.status.status, "ok") << outcome.status.reason;
  for (const runtime::TaskRecord& t : outcome.status.tasks) {
    EXPECT_EQ(t.status, runtime::TaskStatus::ok)
        << t.name << ": " << runtime::to_string(t.status) << " " << t.message;
  }
  EXPECT_TRUE(outcome.status.tasks_ok);
  EXPECT_LE(outcome.status.max_grasp_drift_m, scenario.sim.sequencer.slip_tolerance_m);

  const sim::SceneObjectSpec* object = nullptr;
  for (const sim::SceneObjectSpec& o : scenario.sim.objects) {
    if (o.name == scenario.sim.grasp_object) object = &o;
  }
  ASSERT_NE(object, nullptr);
  const Eigen::Vector3d picked = object->X_WO.translation();
  const Eigen::Vector3d placed = outcome.status.object_final_p_W_m;
  // Carried from x = 0 to x = 1 m by the vehicle, placed at the same reach as it was picked.
  const Eigen::Vector2d goal_xy = picked.head<2>() + Eigen::Vector2d(1.0, 0.0);
  EXPECT_LT((placed.head<2>() - goal_xy).norm(), 0.03) << placed.transpose();
  const double margin = scenario.sim.world.collision_margin_m;
  EXPECT_NEAR(placed.z(), e.surface_z_m + e.below_origin_m, 2 * margin) << placed.transpose();
  if (e.inside_half_m > 0) {
    EXPECT_LT(std::abs(placed.x() - goal_xy.x()), e.inside_half_m) << placed.transpose();
    EXPECT_LT(std::abs(placed.y()), e.inside_half_m) << placed.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, ObjectScenario, ::testing::ValuesIn(kScenarios),
                         [](const ::testing::TestParamInfo<Expected>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace aerowrench::experiment
