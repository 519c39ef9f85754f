#include "experiment/summary_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "experiment/runner.hpp"

namespace aerowrench::experiment {
namespace {

// open_metrics_window with its end closed at the begin when the window is empty.
std::pair<double, double> accumulated_window(const Scenario& scenario) {
  const auto [begin, end] = open_metrics_window(scenario);
  return {begin, std::max(begin, end)};
}

std::vector<sim::FanJetParams> fans_of(const Scenario& scenario) {
  std::vector<sim::FanJetParams> fans;
  for (std::size_t i = 0; i < scenario.disturbances.count("fan"); ++i) {
    fans.push_back(scenario.disturbances.params<sim::FanJetParams>("fan", i));
  }
  return fans;
}

}  // namespace

void WindowMean::add(double t_s, const Eigen::Vector3d& value) {
  if (!in_window(t_s, a_s_, b_s_)) return;
  sum_ += value;
  ++count_;
}

Eigen::Vector3d WindowMean::mean() const {
  if (count_ == 0) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return sum_ / static_cast<double>(count_);
}

SummaryAccumulator::SummaryAccumulator(const Scenario& scenario)
    : SummaryAccumulator(scenario, accumulated_window(scenario)) {}

SummaryAccumulator::SummaryAccumulator(const Scenario& scenario, std::pair<double, double> window)
    : metrics_(window.first, window.second, scenario.sim.controller.estimator,
               scenario.sim.controller.period_s),
      passivity_(window.first, window.second, scenario.sim.controller.period_s),
      keeps_task_columns_(!scenario.sim.tasks.empty()) {
  if (scenario.sim.physical_wrench) physical_.emplace(window.first, window.second);
  if (scenario.disturbances.count("fan") > 0) fans_.emplace(fans_of(scenario));
  if (scenario.hold) {
    const Trajectory& trajectory = scenario.trajectory;
    const auto& segment = trajectory.segments()[*trajectory.find_segment(scenario.hold->segment)];
    const double a = segment.t_begin_s + scenario.hold->skip_s, b = segment.t_end_s;
    hold_.emplace(Hold{a, b, WindowMean(a, b), WindowMean(a, b)});
  }
}

void SummaryAccumulator::add(const runtime::LogRow& row) {
  metrics_.add(row);
  passivity_.add(row);
  if (physical_) physical_->add(row);
  if (fans_) fans_->add(row);
  if (hold_) {
    hold_->f_hat.add(row.t_s, row.f_hat_W_N);
    hold_->f_true.add(row.t_s, row.f_true_W_N);
  }
  if (keeps_task_columns_) {
    task_columns_.push_back(
        {row.t_s, row.e_p_norm_m, row.f_hat_W_N, row.f_true_W_N, row.p_W_m - row.p_d_W_m});
  }
}

std::optional<PhysicalWrenchMetrics> SummaryAccumulator::physical_wrench() const {
  if (!physical_) return std::nullopt;
  return physical_->result();
}

std::vector<FanPass> SummaryAccumulator::fan_passes() const {
  return fans_ ? fans_->passes() : std::vector<FanPass>{};
}

std::optional<SummaryAccumulator::HoldMeans> SummaryAccumulator::hold_means() const {
  if (!hold_) return std::nullopt;
  return HoldMeans{hold_->a_s, hold_->b_s, hold_->f_hat.mean(), hold_->f_true.mean()};
}

}  // namespace aerowrench::experiment
