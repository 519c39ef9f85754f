// The shipped example vehicles (experiments/vehicles/) fly the circle of the paper's case study A
// with the shipped defaults and no hand tuning: the controller knows the robot itself (no nominal
// block), the default gains are fitted to each vehicle. Targets: status ok, mean ‖e_p‖ over the
// circle ≤ 2 cm with compensation (the paper's < 2 cm on hardware), a steady hover before it
// (max ‖e_p‖ ≤ 2 cm over the second half of `settle`), and compensation helping.

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "experiment/runner.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

const std::filesystem::path kVehicles =
    std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments" / "vehicles";

// Largest e_p_norm_m of log.csv over [begin_s, end_s].
double max_error_m(const std::filesystem::path& log, double begin_s, double end_s) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  int t_col = -1, e_col = -1, col = 0;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col) {
    if (name == "t_s") t_col = col;
    if (name == "e_p_norm_m") e_col = col;
  }
  double worst = 0.0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    double t = 0.0, e = 0.0;
    col = 0;
    for (std::string cell; std::getline(row, cell, ','); ++col) {
      if (col == t_col) t = std::stod(cell);
      if (col == e_col) e = std::stod(cell);
    }
    if (t >= begin_s && t <= end_s) worst = std::max(worst, e);
  }
  return worst;
}

class Vehicle : public testing::TestWithParam<std::string> {};

TEST_P(Vehicle, FliesCaseACircleWithTheDefaults) {
  const std::string name = GetParam();
  const Scenario scenario = load_scenario(kVehicles / (name + "_circle.yaml"));
  const auto on = test_support::fresh_dir("vehicles", name + "_on");
  const auto off = test_support::fresh_dir("vehicles", name + "_off");
  RunOptions options;
  options.out_dir = on;
  const RunOutcome compensated = run_scenario(scenario, options);
  options.out_dir = off;
  options.compensation = false;
  const RunOutcome uncompensated = run_scenario(scenario, options);

  ASSERT_EQ(compensated.status.status, "ok") << compensated.status.reason;
  ASSERT_EQ(uncompensated.status.status, "ok") << uncompensated.status.reason;
  EXPECT_LE(compensated.metrics.mean_position_error_m, 0.02);
  EXPECT_LT(compensated.metrics.mean_position_error_m, uncompensated.metrics.mean_position_error_m);
  const auto& settle = scenario.trajectory.segments()[*scenario.trajectory.find_segment("settle")];
  const double mid = 0.5 * (settle.t_begin_s + settle.t_end_s);
  EXPECT_LE(max_error_m(on / "log.csv", mid, settle.t_end_s), 0.02);
  const nlohmann::json summary =
      nlohmann::json::parse(test_support::read_text(on / "summary.json"));
  EXPECT_GT(summary["gain_time_scale"].get<double>(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Vehicle, testing::Values("small_quad", "x_quad_arm", "hexa_arm"));

}  // namespace
}  // namespace aerowrench::experiment
