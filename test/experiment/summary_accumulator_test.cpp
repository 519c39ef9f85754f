// The summary's numbers summed as the rows come (summary_accumulator.hpp, what a run does since
// it keeps no rows), with the window open at its end, against the same numbers computed from all
// the rows at the end with the closed window (metrics.hpp, passivity_metrics.hpp,
// physical_wrench_metrics.hpp, fan_passes.hpp, mean_vector), bit for bit, on shipped scenarios
// that exercise each part: case B (the physical wrench split), case C (fan passes, a hold
// window), pick_and_place (task means), and two failed runs, one before and one inside the
// metrics window (a window closed by the failure). The vector forms run on the same accumulators;
// a few numbers are also recomputed here by plain loops over the rows, independently of both.

#include "experiment/summary_accumulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "experiment/runner.hpp"
#include "support/temp_files.hpp"

namespace aerowrench::experiment {
namespace {

namespace fs = std::filesystem;
using runtime::LogRow;

const fs::path kExperiments = fs::path(AEROWRENCH_SOURCE_DIR) / "experiments";

// a == b bit for bit, or both NaN.
void expect_same(double a, double b, const std::string& what) {
  if (std::isnan(b)) {
    EXPECT_TRUE(std::isnan(a)) << what << ": " << a << ", expected NaN";
  } else {
    EXPECT_EQ(a, b) << what;
  }
}

void expect_same(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  for (int i = 0; i < 3; ++i) expect_same(a[i], b[i], what + "[" + std::to_string(i) + "]");
}

struct Flown {
  RunOutcome outcome;
  std::vector<LogRow> rows;
  Scenario scenario;
};

Flown fly(const Scenario& scenario) {
  RunOptions options;
  options.keep_rows = true;
  ScenarioRun run(scenario, options);
  const runtime::RunStatus status =
      run.co_simulation().run(run.duration_s(), run.reference(), run.sink());
  Flown flown{run.finish(status, 1.0), run.rows(), run.scenario()};
  EXPECT_EQ(flown.rows.size(), static_cast<std::size_t>(status.periods));
  return flown;
}

Flown fly(const std::string& file, const std::vector<std::string>& overrides = {}) {
  return fly(load_scenario(kExperiments / file, overrides));
}

void expect_metrics_from_all_rows(const Flown& f) {
  const auto [begin, end] = metrics_window(f.scenario, f.outcome.status.sim_time_s);
  const control::EstimatorParams& estimator = f.scenario.sim.controller.estimator;
  const double T = f.scenario.sim.controller.period_s;
  const RunMetrics m = compute_run_metrics(f.rows, begin, end, estimator, T);
  const RunMetrics& got = f.outcome.metrics;
  EXPECT_EQ(got.rows_in_window, m.rows_in_window);
  expect_same(got.t_begin_s, m.t_begin_s, "t_begin_s");
  expect_same(got.t_end_s, m.t_end_s, "t_end_s");
  expect_same(got.mean_position_error_m, m.mean_position_error_m, "mean_position_error_m");
  expect_same(got.rms_position_error_m, m.rms_position_error_m, "rms_position_error_m");
  expect_same(got.max_position_error_m, m.max_position_error_m, "max_position_error_m");
  expect_same(got.mean_attitude_error_deg, m.mean_attitude_error_deg, "mean_attitude_error_deg");
  expect_same(got.max_attitude_error_deg, m.max_attitude_error_deg, "max_attitude_error_deg");
  expect_same(got.estimator_force_rms_error_N, m.estimator_force_rms_error_N, "force error");
  expect_same(got.estimator_moment_rms_error_Nm, m.estimator_moment_rms_error_Nm, "moment error");
  expect_same(got.estimator_fidelity_rms, m.estimator_fidelity_rms, "fidelity");
  expect_same(got.estimator_fidelity_rel_rms, m.estimator_fidelity_rel_rms, "fidelity rel");
  expect_same(got.saturation_fraction, m.saturation_fraction, "saturation_fraction");

  const PassivityMetrics p = compute_passivity_metrics(f.rows, begin, end, T);
  const PassivityMetrics& gp = f.outcome.passivity;
  EXPECT_EQ(gp.intervals, p.intervals);
  expect_same(gp.port_energy_J, p.port_energy_J, "port_energy_J");
  expect_same(gp.wrench_energy_J, p.wrench_energy_J, "wrench_energy_J");
  expect_same(gp.dissipated_energy_J, p.dissipated_energy_J, "dissipated_energy_J");
  expect_same(gp.residual_energy_J, p.residual_energy_J, "residual_energy_J");
  expect_same(gp.residual_rms_W, p.residual_rms_W, "residual_rms_W");
  expect_same(gp.residual_worst_W, p.residual_worst_W, "residual_worst_W");
  expect_same(gp.residual_worst_t_s, p.residual_worst_t_s, "residual_worst_t_s");
  expect_same(gp.residual_ratio, p.residual_ratio, "residual_ratio");

  ASSERT_EQ(f.outcome.physical_wrench.has_value(), f.scenario.sim.physical_wrench);
  if (f.outcome.physical_wrench) {
    const PhysicalWrenchMetrics w = compute_physical_wrench_metrics(f.rows, begin, end);
    const PhysicalWrenchMetrics& gw = *f.outcome.physical_wrench;
    for (std::size_t i = 0; i < runtime::kWrenchSourceCount; ++i) {
      const std::string source(runtime::kWrenchSourceNames[i]);
      expect_same(gw.sources[i].force_rms_N, w.sources[i].force_rms_N, source + " force");
      expect_same(gw.sources[i].moment_rms_Nm, w.sources[i].moment_rms_Nm, source + " moment");
    }
    expect_same(gw.external.force_rms_N, w.external.force_rms_N, "external force");
    expect_same(gw.external.moment_rms_Nm, w.external.moment_rms_Nm, "external moment");
    expect_same(gw.balance_force_max_N, w.balance_force_max_N, "balance_force_max_N");
    expect_same(gw.balance_moment_max_Nm, w.balance_moment_max_Nm, "balance_moment_max_Nm");
    expect_same(gw.balance_force_rms_N, w.balance_force_rms_N, "balance_force_rms_N");
    expect_same(gw.balance_moment_rms_Nm, w.balance_moment_rms_Nm, "balance_moment_rms_Nm");
    expect_same(gw.estimator_force_rms_error_vs_external_N,
                w.estimator_force_rms_error_vs_external_N, "force error vs external");
    expect_same(gw.estimator_moment_rms_error_vs_external_Nm,
                w.estimator_moment_rms_error_vs_external_Nm, "moment error vs external");
  }

  // Plain loops over the rows in the window.
  std::size_t n = 0;
  double sum_e_p = 0.0, max_e_p = 0.0, balance_max = 0.0;
  for (const LogRow& r : f.rows) {
    if (r.t_s < begin - 1e-9 || r.t_s > end + 1e-9) continue;
    ++n;
    sum_e_p += r.e_p_norm_m;
    max_e_p = std::max(max_e_p, r.e_p_norm_m);
    Eigen::Vector3d parts = Eigen::Vector3d::Zero();
    for (const LogRow::SourceWrench& part : r.physical_W) parts += part.f_W_N;
    balance_max = std::max(balance_max, (r.f_true_W_N - parts).norm());
  }
  EXPECT_EQ(got.rows_in_window, n);
  if (n > 0) {
    expect_same(got.mean_position_error_m, sum_e_p / static_cast<double>(n), "plain mean e_p");
    expect_same(got.max_position_error_m, max_e_p, "plain max e_p");
    if (f.outcome.physical_wrench) {
      expect_same(f.outcome.physical_wrench->balance_force_max_N, balance_max, "plain balance");
    }
  }
}

TEST(SummaryAccumulator, CaseBWithItsSplitEqualsTheMetricsOfAllRows) {
  const Flown f = fly("paper/case_b_pendulum.yaml");
  ASSERT_EQ(f.outcome.status.status, "ok");
  ASSERT_GT(f.outcome.metrics.rows_in_window, 1000u);
  expect_metrics_from_all_rows(f);
}

TEST(SummaryAccumulator, CaseCFanPassesAndHoldMeansEqualThoseOfAllRows) {
  const Flown f = fly("paper/case_c_fan.yaml");
  ASSERT_EQ(f.outcome.status.status, "ok");
  expect_metrics_from_all_rows(f);
  std::vector<sim::FanJetParams> fans;
  for (std::size_t i = 0; i < f.scenario.disturbances.count("fan"); ++i) {
    fans.push_back(f.scenario.disturbances.params<sim::FanJetParams>("fan", i));
  }
  const std::vector<FanPass> expected = fan_passes(f.rows, fans);
  const nlohmann::json& passes = f.outcome.summary["fan_passes"];
  ASSERT_GE(expected.size(), 2u);
  ASSERT_EQ(passes.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(passes[i]["fan"].get<int>(), expected[i].fan);
    EXPECT_EQ(passes[i]["t_begin_s"].get<double>(), expected[i].t_begin_s);
    EXPECT_EQ(passes[i]["t_end_s"].get<double>(), expected[i].t_end_s);
  }
  const std::vector<double> window = f.outcome.summary["hold_window_s"].get<std::vector<double>>();
  ASSERT_EQ(window.size(), 2u);
  ASSERT_TRUE(f.outcome.hold_mean_f_hat_W_N && f.outcome.hold_mean_f_true_W_N);
  expect_same(
      *f.outcome.hold_mean_f_hat_W_N,
      mean_vector(f.rows, window[0], window[1], [](const LogRow& r) { return r.f_hat_W_N; }),
      "hold f_hat");
  expect_same(
      *f.outcome.hold_mean_f_true_W_N,
      mean_vector(f.rows, window[0], window[1], [](const LogRow& r) { return r.f_true_W_N; }),
      "hold f_true");
  EXPECT_GT(f.outcome.hold_mean_f_true_W_N->norm(), 0.1);  // the fan pushes while held
}

TEST(SummaryAccumulator, PickAndPlaceTaskMeansEqualThoseOfAllRows) {
  const Flown f = fly("manipulation/pick_and_place.yaml");
  ASSERT_EQ(f.outcome.status.status, "ok");
  expect_metrics_from_all_rows(f);
  const nlohmann::json& tasks = f.outcome.summary["tasks"];
  ASSERT_EQ(tasks.size(), f.outcome.status.tasks.size());
  int with_means = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const runtime::TaskRecord& task = f.outcome.status.tasks[i];
    SCOPED_TRACE(task.name);
    if (!std::isfinite(task.start_s) || !std::isfinite(task.end_s)) continue;
    ++with_means;
    const double mid = 0.5 * (task.start_s + task.end_s);
    const auto json_vector = [&](const char* key) {
      const std::vector<double> v = tasks[i][key].get<std::vector<double>>();
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    expect_same(json_vector("mean_f_hat_W_N"),
                mean_vector(f.rows, mid, task.end_s, [](const LogRow& r) { return r.f_hat_W_N; }),
                "mean_f_hat_W_N");
    expect_same(json_vector("mean_f_true_W_N"),
                mean_vector(f.rows, mid, task.end_s, [](const LogRow& r) { return r.f_true_W_N; }),
                "mean_f_true_W_N");
    expect_same(json_vector("mean_position_offset_W_m"),
                mean_vector(f.rows, mid, task.end_s,
                            [](const LogRow& r) { return Eigen::Vector3d(r.p_W_m - r.p_d_W_m); }),
                "mean_position_offset_W_m");
    double max_e = 0.0;
    for (const LogRow& r : f.rows) {
      if (r.t_s >= task.start_s && r.t_s <= task.end_s) max_e = std::max(max_e, r.e_p_norm_m);
    }
    expect_same(tasks[i]["max_position_error_m"].get<double>(), max_e, "max_position_error_m");
  }
  EXPECT_GE(with_means, 3);
}

// A push the rotors cannot hold crashes the vehicle: before the window (case A: every metric
// NaN, none made up from rows past the end) and inside it (case B: the window ends at the crash).
TEST(SummaryAccumulator, FailedRunsEqualTheMetricsOfTheirRows) {
  for (const auto& [file, start_s] : {std::pair<std::string, double>{"case_a_circle.yaml", 1.0},
                                      {"case_b_pendulum.yaml", 20.0}}) {
    SCOPED_TRACE(file);
    const fs::path path = kExperiments / "paper" / file;
    const Scenario s = parse_scenario(test_support::read_text(path) +
                                          "disturbances:\n  - {type: step, force_N: [0, 0, -60], "
                                          "start_s: " +
                                          std::to_string(start_s) + "}\n",
                                      path);
    const Flown f = fly(s);
    ASSERT_EQ(f.outcome.status.status, "crashed");
    expect_metrics_from_all_rows(f);
    if (start_s > 10.0) {  // inside the circle: the window ends at the crash
      EXPECT_GT(f.outcome.metrics.rows_in_window, 100u);
      EXPECT_LT(f.outcome.metrics_end_s, start_s + 1.0);
    } else {
      EXPECT_EQ(f.outcome.metrics.rows_in_window, 0u);
    }
  }
}

// The window open at its end takes every row from its begin; a closed one stops at its end.
TEST(SummaryAccumulator, AnOpenWindowTakesEveryRowFromItsBegin) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<LogRow> rows(50);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].t_s = 0.01 * static_cast<double>(k);
    rows[k].e_p_norm_m = 0.001 * static_cast<double>(k);
  }
  RunMetricsAccumulator open(0.2, kInfinity, control::EstimatorParams{}, 0.01);
  for (const LogRow& row : rows) open.add(row);
  EXPECT_EQ(open.result().rows_in_window, 30u);
  EXPECT_NEAR(open.result().max_position_error_m, 0.049, 1e-15);
  EXPECT_THROW(compute_run_metrics(rows, 0.2, kInfinity, control::EstimatorParams{}, 0.01),
               std::invalid_argument);
  EXPECT_THROW(RunMetricsAccumulator(0.2, std::numeric_limits<double>::quiet_NaN(),
                                     control::EstimatorParams{}, 0.01),
               std::invalid_argument);
}

}  // namespace
}  // namespace aerowrench::experiment
