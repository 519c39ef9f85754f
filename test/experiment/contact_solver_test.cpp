// world.contact_solver: the project's Bullet subclasses (src/sim/bullet/) and stock Bullet give
// the same manipulation outcome. experiments/manipulation/pick_and_place.yaml, run in full with
// each, meets the targets of `aerowrench manipulation` (manipulation_table.hpp) with both: every
// task ok, the box within 1 cm of where it sat in the palm through the carry, its final position
// within 3 cm of the place goal, and the change of mean f̂_z from `before_grasp` to `loaded`
// −m g within 10 %. The two runs agree to a tolerance, not bit for bit: the shared M⁻¹ and the
// friction cone's quotient differ from Bullet's arithmetic in rounding, and under Bullet's
// islands the box does not sleep on the table. Measured: the final positions differ by 1.6 mm,
// drift 0.3 mm with both, place error 2.2 cm with both, f̂_z change −1.971 N with both.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "experiment/manipulation_table.hpp"
#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "sim/world/world_settings.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kFile = std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" /
                                    "manipulation" / "pick_and_place.yaml";

struct Outcome {
  RunOutcome run;
  double place_error_m = NAN;
  double weight_change_N = NAN;  // mean f̂_z over `loaded` − over `before_grasp`
  double weight_N = NAN;
};

double mean_f_hat_z(const nlohmann::json& summary, const std::string& task) {
  for (const nlohmann::json& t : summary.at("tasks")) {
    if (t.at("name") == task) return t.at("mean_f_hat_W_N").at(2).get<double>();
  }
  return NAN;
}

Outcome run_with(const std::string& contact_solver) {
  Scenario s = load_scenario(kFile, {"world.contact_solver=" + contact_solver});
  s.sim.controller_thread = false;
  const ManipulationTargets targets = manipulation_targets(s);
  Outcome o;
  o.run = run_scenario(s, RunOptions{});
  o.place_error_m = (o.run.status.object_final_p_W_m - targets.place_goal_W_m.value()).norm();
  o.weight_change_N =
      mean_f_hat_z(o.run.summary, "loaded") - mean_f_hat_z(o.run.summary, "before_grasp");
  o.weight_N = targets.object_weight_N;
  return o;
}

void expect_targets_met(const Outcome& o, const std::string& solver) {
  const runtime::RunStatus& status = o.run.status;
  ASSERT_EQ(status.status, "ok") << solver << ": " << status.reason;
  for (const auto& task : status.tasks) {
    EXPECT_EQ(task.status, runtime::TaskStatus::ok)
        << solver << ": " << task.name << " " << runtime::to_string(task.status) << ": "
        << task.message;
  }
  EXPECT_TRUE(status.tasks_ok) << solver;
  EXPECT_LT(status.max_grasp_drift_m, 0.01) << solver;
  EXPECT_LT(o.place_error_m, 0.03)
      << solver << ": box at " << status.object_final_p_W_m.transpose();
  EXPECT_NEAR(o.weight_change_N, -o.weight_N, 0.1 * o.weight_N) << solver;
}

TEST(ContactSolver, ProjectAndBulletGiveTheSamePickAndPlaceOutcome) {
  if (!sim::project_contact_solver_built()) {
    GTEST_SKIP() << "built without src/sim/bullet/ (AEROWRENCH_BULLET_EXTENSIONS=OFF)";
  }
  const Outcome project = run_with("project");
  const Outcome bullet = run_with("bullet");
  expect_targets_met(project, "project");
  expect_targets_met(bullet, "bullet");
  // The same outcome, to a few millimetres and a hundredth of the weight.
  EXPECT_LT((project.run.status.object_final_p_W_m - bullet.run.status.object_final_p_W_m).norm(),
            0.005);
  EXPECT_NEAR(project.weight_change_N, bullet.weight_change_N, 0.01 * project.weight_N);
  // Not the same run: stock Bullet's arithmetic is not the project's.
  EXPECT_NE(project.run.status.object_final_p_W_m, bullet.run.status.object_final_p_W_m);
}

}  // namespace
}  // namespace aerowrench::experiment
