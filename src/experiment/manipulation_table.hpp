#pragma once
// The manipulation experiments of issue 5 (experiments/manipulation/{arm_swing, pick_and_place,
// payload_drop}.yaml), each with and without compensation: the Markdown table of
// `aerowrench manipulation`, our figures beside the targets. Every number in it is read
// from the runs' summary.json (runner.hpp; the per-task means of its `tasks` records), none from
// the logs, so the table can be rebuilt from the output directory alone.
//
// Targets (with compensation):
//   arm_swing       mean ‖e_p‖ with ≤ 0.5 × without.
//   pick_and_place  every task ok; the box within 1 cm of where it sat in the palm through the
//                   carry (max_grasp_drift_m); its final position within 3 cm of the place goal;
//                   the change of mean f̂_z from the `before_grasp` to the `loaded` hold = −m g
//                   within 10 %.
//   payload_drop    max ‖p − p_hover‖ ≤ 10 cm over the `after_drop` hold.
// Without compensation the vehicle is expected to sag under the weight it does not know: a PD
// position loop with the unknown force f leaves the offset e_p = f / K_p (the paper's Remark 9).
// The table says how far each uncompensated task got and compares the sag during `lift` with
// f_z / K_p,z; it does not hold the uncompensated runs to the targets.

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiment/scenario.hpp"

namespace aerowrench::experiment {

// What the table needs of a scenario besides its runs' summaries.
struct ManipulationTargets {
  // pick_and_place: where the box should end: its start position moved by the vehicle's
  // displacement from the first go_to goal to the last carry goal [m] (W).
  std::optional<Eigen::Vector3d> place_goal_W_m;
  double object_weight_N = std::numeric_limits<double>::quiet_NaN();      // grasp object, m g
  double stiffness_z_N_per_m = std::numeric_limits<double>::quiet_NaN();  // K_p,z
};
ManipulationTargets manipulation_targets(const Scenario& scenario);

struct ManipulationCase {
  std::string name;              // arm_swing, pick_and_place or payload_drop
  nlohmann::json with, without;  // summary.json with and without compensation
  ManipulationTargets targets;
};

// Reads DIR/with/summary.json and DIR/without/summary.json. Throws std::runtime_error naming the
// file when one is missing or not JSON.
ManipulationCase read_manipulation_case(const std::string& name, const std::filesystem::path& dir,
                                        const ManipulationTargets& targets);

struct ManipulationCheck {
  std::string experiment;
  std::string what;
  std::string required;
  double value = std::numeric_limits<double>::quiet_NaN();
  bool met = false;
};
std::vector<ManipulationCheck> check_manipulation_targets(
    const std::vector<ManipulationCase>& cases);

std::string manipulation_table_markdown(const std::vector<ManipulationCase>& cases);

}  // namespace aerowrench::experiment
