// experiments/vehicles/hexa_pick_and_place.yaml: the Pelican's pick and place flown by the
// hexacopter urdf/hexa_arm.urdf (4-joint arm, three-point domed gripper), held to the Pelican's
// targets (experiment/manipulation_table.hpp): every task ok, the box within 1 cm of where it
// sat in the palm, set down within 3 cm of the place goal (its start moved by the vehicle's
// displacement; and on the second table, 1 m from its start), and the change of mean f̂_z from the
// `before_grasp` to the `loaded` hold = −m g within 10 %. The controller knows the bare vehicle's
// mass: the box's weight reaches it only through the estimator. The friction grasp is checked for
// more than one box position, as the Pelican's (manipulation_test.cpp): five more within ±2 mm,
// flown to the end of the carry at the scenario's contact-solver iteration count.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "experiment/manipulation_table.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kFile = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
                                    "vehicles" / "hexa_pick_and_place.yaml";

// The summary's record of the task `name` (an empty object if there is none).
const nlohmann::json& task(const nlohmann::json& summary, const std::string& name) {
  static const nlohmann::json kNone = nlohmann::json::object();
  for (const nlohmann::json& t : summary.at("tasks")) {
    if (t.value("name", "") == name) return t;
  }
  ADD_FAILURE() << "no task named " << name;
  return kNone;
}

// Mean f̂_z over a task's settled half (summary.json `mean_f_hat_W_N`) [N].
double mean_f_hat_z(const nlohmann::json& summary, const std::string& name) {
  const nlohmann::json& t = task(summary, name);
  return t.contains("mean_f_hat_W_N") ? t["mean_f_hat_W_N"][2].get<double>() : std::nan("");
}

void expect_every_task_ok(const runtime::RunStatus& status, const std::string& what) {
  ASSERT_EQ(status.status, "ok") << what << ": " << status.reason;
  for (const runtime::TaskRecord& r : status.tasks) {
    EXPECT_EQ(r.status, runtime::TaskStatus::ok)
        << what << ": " << r.name << " " << runtime::to_string(r.status) << ": " << r.message;
  }
  EXPECT_TRUE(status.tasks_ok) << what;
}

TEST(HexaManipulation, PickAndPlaceMeetsThePelicansTargets) {
  const Scenario s = load_scenario(kFile);
  const ManipulationTargets targets = manipulation_targets(s);
  ASSERT_TRUE(targets.place_goal_W_m.has_value());
  const RunOutcome run = run_scenario(s, {});
  expect_every_task_ok(run.status, "nominal");
  // The box stayed within 1 cm of where it sat in the palm while grasped.
  ASSERT_TRUE(std::isfinite(run.status.max_grasp_drift_m));
  EXPECT_LT(run.status.max_grasp_drift_m, 0.01);
  // Within 3 cm of the target's place goal: the start moved by the vehicle from the first go_to
  // to the last carry goal, which `lower` leaves 1 cm above the grasp height (place sets the box
  // down with the arm). So the goal is 1 cm above the table, and the box stands on the table
  // 1 m from where it started.
  const Eigen::Vector3d& final_m = run.status.object_final_p_W_m;
  EXPECT_LT((final_m - *targets.place_goal_W_m).norm(), 0.03)
      << final_m.transpose() << " vs " << targets.place_goal_W_m->transpose();
  EXPECT_LT((*targets.place_goal_W_m - Eigen::Vector3d(1.10, 0.0, 0.73)).norm(), 1e-12);
  EXPECT_NEAR(final_m.z(), 0.72, 1e-3);  // on table_b, whose top is at 0.7 m
  EXPECT_LT((final_m - Eigen::Vector3d(1.10, 0.0, 0.72)).norm(), 0.03) << final_m.transpose();
  // The estimate saw the box's weight and nothing else: same arm pose, before and after.
  const double weight_N = targets.object_weight_N;
  EXPECT_NEAR(weight_N, 0.2 * 9.80665, 1e-12);
  const double before = mean_f_hat_z(run.summary, "before_grasp");
  const double loaded = mean_f_hat_z(run.summary, "loaded");
  EXPECT_NEAR(loaded - before, -weight_N, 0.1 * weight_N)
      << "f_hat_z before the grasp " << before << " N, loaded " << loaded << " N";
}

// The grasp does not hinge on where exactly the box stands: at the scenario's solver iteration
// count, offsets of up to 2 mm (the domes press on other points of its faces) all hold through
// grasp, lift, hold and carry within 1 cm (the scenario's comment gives the drift at 5 to 50
// iterations and with other approach heights and arm speeds).
TEST(HexaManipulation, GraspHoldsForBoxPositionsWithin2mm) {
  const Scenario nominal = load_scenario(kFile);
  std::size_t carry_end = 0;
  for (std::size_t i = 0; i < nominal.sim.tasks.size(); ++i) {
    if (nominal.sim.tasks[i].name == "carry") carry_end = i + 1;
  }
  ASSERT_GT(carry_end, 0u);
  for (const Eigen::Vector2d& offset_m :
       {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-0.002, 0.0), Eigen::Vector2d(0.002, 0.0),
        Eigen::Vector2d(0.0, 0.002), Eigen::Vector2d(0.0, -0.002),
        Eigen::Vector2d(-0.001, 0.001)}) {
    const std::string what =
        "offset " + std::to_string(offset_m.x()) + " " + std::to_string(offset_m.y()) + " m";
    Scenario s = nominal;
    s.sim.tasks.resize(carry_end);
    s.duration_s = 20.0;  // the carry ends at ~14.4 s
    s.sim.controller_thread = false;
    for (auto& object : s.sim.objects) {
      if (object.name == "box") object.X_WO.translation().head<2>() += offset_m;
    }
    const RunOutcome run = run_scenario(s, {});
    expect_every_task_ok(run.status, what);
    ASSERT_TRUE(std::isfinite(run.status.max_grasp_drift_m)) << what;
    EXPECT_LT(run.status.max_grasp_drift_m, 0.01) << what;
    // carried: 1 m along x, 0.15 m up, with the vehicle
    const Eigen::Vector3d start(0.10 + offset_m.x(), offset_m.y(), 0.72);
    EXPECT_LT((run.status.object_final_p_W_m - start - Eigen::Vector3d(1.0, 0.0, 0.15)).norm(),
              0.03)
        << what << ": " << run.status.object_final_p_W_m.transpose();
  }
}

}  // namespace
}  // namespace aerowrench::experiment
