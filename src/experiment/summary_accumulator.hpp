#pragma once
// What summary.json needs of a run's log rows, gathered as the rows come (ScenarioRun::sink), so
// that a run keeps no rows: the metrics of metrics.hpp, passivity_metrics.hpp and
// physical_wrench_metrics.hpp over the metrics window, the fan passes, the hold means and, for a
// scenario with tasks, the five columns of TaskColumns (whose windows are known only once the
// tasks have run). Every number equals the one computed from all rows at the end, bit for bit:
// the sums run in the same order, and the window, open at its end until the run is over, differs
// from metrics_window() (runner.hpp) only past the last row.

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "experiment/fan_passes.hpp"
#include "experiment/metrics.hpp"
#include "experiment/passivity_metrics.hpp"
#include "experiment/physical_wrench_metrics.hpp"
#include "experiment/scenario.hpp"
#include "runtime/log_row.hpp"

namespace aerowrench::experiment {

// The columns of a row a task's means use (runner.cpp add_task_means).
struct TaskColumns {
  double t_s = 0.0;
  double e_p_norm_m = 0.0;
  Eigen::Vector3d f_hat_W_N, f_true_W_N;
  Eigen::Vector3d p_offset_W_m;  // p − p_d
};

// mean_vector (metrics.hpp) of one column over [a_s, b_s], one row at a time.
class WindowMean {
 public:
  WindowMean(double a_s, double b_s) : a_s_(a_s), b_s_(b_s) {}
  void add(double t_s, const Eigen::Vector3d& value);
  Eigen::Vector3d mean() const;  // all NaN when no row was in the window

 private:
  double a_s_, b_s_;
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero();
  std::size_t count_ = 0;
};

class SummaryAccumulator {
 public:
  // scenario: as flown (ScenarioRun::scenario()).
  explicit SummaryAccumulator(const Scenario& scenario);
  void add(const runtime::LogRow& row);

  // t_begin_s, t_end_s: the window the rows were summed over, open at its end (+∞ without
  // metrics.to_segment); metrics_window() gives the one to report.
  RunMetrics metrics() const { return metrics_.result(); }
  PassivityMetrics passivity() const { return passivity_.result(); }
  std::optional<PhysicalWrenchMetrics> physical_wrench() const;  // with metrics.physical_wrench
  std::vector<FanPass> fan_passes() const;                       // empty without fans
  struct HoldMeans {
    double a_s, b_s;  // the hold window [s]
    Eigen::Vector3d f_hat_W_N, f_true_W_N;
  };
  std::optional<HoldMeans> hold_means() const;  // with a hold window
  const std::vector<TaskColumns>& task_columns() const { return task_columns_; }  // with tasks

 private:
  // window: the one the rows are summed over, [begin, max(begin, end)] of open_metrics_window().
  SummaryAccumulator(const Scenario& scenario, std::pair<double, double> window);

  RunMetricsAccumulator metrics_;
  PassivityMetricsAccumulator passivity_;
  std::optional<PhysicalWrenchMetricsAccumulator> physical_;
  std::optional<FanPassTracker> fans_;
  struct Hold {
    double a_s, b_s;
    WindowMean f_hat, f_true;
  };
  std::optional<Hold> hold_;
  bool keeps_task_columns_;
  std::vector<TaskColumns> task_columns_;
};

}  // namespace aerowrench::experiment
