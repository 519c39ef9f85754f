#pragma once
// Runs one scenario: checks the gains, builds the co-simulation, flies the trajectory, writes
// DIR/log.csv (one row per control period, runtime/csv_log_writer.hpp; log.bin with log.format:
// binary, runtime/binary_log_writer.hpp) and DIR/summary.json.
//
// summary.json keys: status ("ok" or the failure kind: nan, diverged, crashed, saturated),
// reason, sim_time_s, wall_time_s, real_time_factor, the metrics of metrics.hpp over the
// scenario's window, hold means when the scenario has a hold window, seed, scenario,
// scenario_sha256, compensation, version. Both files are written to a temporary name and
// renamed, so a run killed mid-way leaves log.csv.part and no summary.

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "experiment/metrics.hpp"
#include "experiment/passivity_metrics.hpp"
#include "experiment/physical_wrench_metrics.hpp"
#include "experiment/scenario.hpp"
#include "runtime/co_simulation.hpp"
#include "runtime/log_writer.hpp"
#include "runtime/pose_log_writer.hpp"

namespace aerowrench::experiment {

class SummaryAccumulator;

struct RunOptions {
  std::filesystem::path out_dir;     // "" : write nothing
  std::optional<bool> compensation;  // overrides controller.compensation
  int cpus = 0;  // CPUs the run may count on (a batch's share); 0: the process's affinity mask
  // ScenarioRun::rows() keeps every log row (the Python module). Without it a run keeps none:
  // the summary's numbers are summed as the rows come (summary_accumulator.hpp).
  bool keep_rows = false;
};

struct RunOutcome {
  runtime::RunStatus status;
  RunMetrics metrics;
  PassivityMetrics passivity;  // the energy balance over the metrics window (docs/passivity.md)
  // The physical wrench split over the metrics window (with metrics.physical_wrench).
  std::optional<PhysicalWrenchMetrics> physical_wrench;
  double wall_time_s = 0.0;
  double metrics_begin_s = 0.0, metrics_end_s = 0.0;   // the window used [s]
  std::optional<Eigen::Vector3d> hold_mean_f_hat_W_N;  // over the hold window, if any
  std::optional<Eigen::Vector3d> hold_mean_f_true_W_N;
  nlohmann::json summary;
};

// Throws ScenarioError when the gain set fails the stability check (unless the scenario allows
// it) and sim/runtime errors for bad models; a run that goes wrong is not an exception but a
// status in the outcome.
RunOutcome run_scenario(const Scenario& scenario, const RunOptions& options);

// run_scenario in three parts, for a caller that drives the co-simulation itself (step by step,
// the Python module): the constructor checks the gains and builds the co-simulation and the log
// (throwing as run_scenario), the caller runs co_simulation() with duration_s(), reference()
// and sink() (which adds each row to the summary's sums), then finish() completes the metrics and
// the summary (and writes DIR/summary.json).
class ScenarioRun {
 public:
  ScenarioRun(const Scenario& scenario, const RunOptions& options);
  ~ScenarioRun();
  ScenarioRun(const ScenarioRun&) = delete;
  ScenarioRun& operator=(const ScenarioRun&) = delete;

  runtime::CoSimulation& co_simulation() { return *co_simulation_; }
  // The scenario as flown (compensation, seeds and CPUs of the options applied).
  const Scenario& scenario() const { return scenario_; }
  double duration_s() const { return duration_s_; }
  runtime::ReferenceFunction reference() const;
  // Writes DIR/log.csv (with an out_dir), adds the row to the summary's sums, and keeps it in
  // rows() with RunOptions::keep_rows.
  runtime::CoSimulation::RowSink sink();
  const std::vector<runtime::LogRow>& rows() const { return rows_; }  // empty without keep_rows
  // wall_time_s [s]: the time the run took, for summary.json.
  RunOutcome finish(const runtime::RunStatus& status, double wall_time_s);

 private:
  Scenario scenario_;
  RunOptions options_;
  control::GainCheckInput gain_input_;
  control::GainCheckReport gains_;
  std::unique_ptr<runtime::CoSimulation> co_simulation_;
  std::unique_ptr<runtime::LogWriter> log_;        // log.csv or log.bin (log.format)
  std::unique_ptr<runtime::PoseLogWriter> poses_;  // poses.bin (experiment/pose_log.hpp)
  std::unique_ptr<SummaryAccumulator> summary_;
  std::vector<runtime::LogRow> rows_;  // with keep_rows
  double duration_s_ = 0.0;
};

// The time window [begin, end] [s] of the scenario's metrics.
std::pair<double, double> metrics_window(const Scenario& scenario, double sim_time_s);
// The same before the run's end is known: end is +∞ without metrics.to_segment, and may lie before
// begin; metrics_window() closes it at the run's end.
std::pair<double, double> open_metrics_window(const Scenario& scenario);

// Writes text to path atomically (path.tmp, then rename).
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace aerowrench::experiment
