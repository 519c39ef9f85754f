// When the base is in a fan's jet (experiment/fan_passes.hpp): rows along straight lines across
// the default jet, the boundary rows checked against the jet model's own mean speed
// (sim::round_jet_mean_speed_mps: U(x, r) >= U(x, 0) / 2 just inside, < just outside), in the
// potential core and beyond it; case C's run reports its passes in summary.json.

#include "experiment/fan_passes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "experiment/runner.hpp"
#include "experiment/scenario.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

// Rows every 1 mm along z at x_m in front of the default fan (exit centre at z = 1.1 m, axis
// +x), from z = 0.5 m up to 1.7 m, one row per 1 ms.
std::vector<runtime::LogRow> vertical_line(double x_m) {
  std::vector<runtime::LogRow> rows;
  for (int k = 0; k <= 1200; ++k) {
    runtime::LogRow row;
    row.t_s = 1e-3 * k;
    row.p_W_m = Eigen::Vector3d(x_m, 0.0, 0.5 + 1e-3 * k);
    rows.push_back(row);
  }
  return rows;
}

double relative_speed(const sim::FanJetParams& fan, const Eigen::Vector3d& p_W_m) {
  const double x = p_W_m.x(), r = std::hypot(p_W_m.y(), p_W_m.z() - fan.exit_centre_W_m.z());
  return sim::round_jet_mean_speed_mps(fan, x, r) / sim::round_jet_mean_speed_mps(fan, x, 0.0);
}

void expect_boundary_at_half_speed(double x_m) {
  const sim::FanJetParams fan;
  const std::vector<runtime::LogRow> rows = vertical_line(x_m);
  const std::vector<FanPass> passes = fan_passes(rows, {fan});
  ASSERT_EQ(passes.size(), 1u) << "x = " << x_m;
  const auto row_at = [&](double t_s) { return static_cast<std::size_t>(std::lround(t_s * 1e3)); };
  const std::size_t first = row_at(passes[0].t_begin_s), last = row_at(passes[0].t_end_s);
  ASSERT_GT(first, 0u);
  ASSERT_LT(last, rows.size() - 1);
  EXPECT_GE(relative_speed(fan, rows[first].p_W_m), 0.5);
  EXPECT_LT(relative_speed(fan, rows[first - 1].p_W_m), 0.5);
  EXPECT_GE(relative_speed(fan, rows[last].p_W_m), 0.5);
  EXPECT_LT(relative_speed(fan, rows[last + 1].p_W_m), 0.5);
  // Symmetric about the axis, within a row.
  EXPECT_NEAR(rows[first].p_W_m.z() + rows[last].p_W_m.z(), 2 * 1.1, 2.1e-3);
}

TEST(FanPasses, TheBoundaryIsWhereTheSpeedIsHalfTheAxisSpeed) {
  expect_boundary_at_half_speed(0.5);  // in the potential core (x_c = B d = 2.32 m)
  expect_boundary_at_half_speed(4.0);  // far field, r_½ = S x = 0.376 m
}

TEST(FanPasses, NothingUpstreamOfTheExitPlaneAndAPassStillOnEndsAtTheLastRow) {
  const sim::FanJetParams fan;
  EXPECT_TRUE(fan_passes(vertical_line(-0.05), {fan}).empty());
  std::vector<runtime::LogRow> rows = vertical_line(0.5);
  rows.resize(601);  // up to z = 1.1 m, on the axis
  const std::vector<FanPass> passes = fan_passes(rows, {fan, fan});
  ASSERT_EQ(passes.size(), 2u);  // one per fan
  EXPECT_EQ(passes[1].fan, 1);
  EXPECT_DOUBLE_EQ(passes[0].t_end_s, rows.back().t_s);
}

TEST(FanPasses, CaseCReportsItsPassesThroughTheJet) {
  const auto dir = test_support::fresh_dir("fan_passes", "case_c");
  RunOptions options;
  options.out_dir = dir;
  const Scenario scenario = load_scenario(
      std::filesystem::path(AEROWRENCH_SOURCE_DIR) / "experiments/paper/case_c_fan.yaml",
      {"duration_s=12"});
  run_scenario(scenario, options);
  std::ifstream in(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  // Settle at 0.6 m, below the jet (1.1 m ± 0.25 m where the vehicle is), "up" to 1.8 m,
  // "down" to 0.6 m, "to_fan" up to 1.1 m and hold there: one pass within each of the three
  // moves (the base lags its reference, so a pass may end in the next segment), the last one
  // lasting to the end of the run.
  const auto segment = [&](const char* label) {
    return scenario.trajectory.segments()[*scenario.trajectory.find_segment(label)];
  };
  const nlohmann::json& passes = summary.at("fan_passes");
  ASSERT_EQ(passes.size(), 3u) << passes.dump();
  const char* const moves[] = {"up", "down", "to_fan"};
  for (int i = 0; i < 3; ++i) {
    const SegmentInfo& move = segment(moves[i]);
    const double begin = passes[i].at("t_begin_s").get<double>();
    const double end = passes[i].at("t_end_s").get<double>();
    EXPECT_GT(begin, move.t_begin_s) << moves[i];
    EXPECT_LT(begin, move.t_end_s) << moves[i];
    EXPECT_GT(end, begin + 0.3) << moves[i];  // 0.5 m of jet at 0.5 m/s: about 1 s
  }
  EXPECT_GT(passes[2].at("t_end_s").get<double>(), 11.98);
}

}  // namespace
}  // namespace aerowrench::experiment
